// Ray start: a per-pixel random offset in [0,1) steps, which turns wood-grain
// banding into fine noise. The hash is stable from frame to frame.
float rs_rayStartOffset()
{
  vec2 p = floor(gl_FragCoord.xy);
  return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453);
}
