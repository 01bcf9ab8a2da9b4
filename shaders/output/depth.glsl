// Output (stage capture): the window depth parts/depth/write writes for this pixel
// (compiled with it, whether WriteDepth is on or not): where the accumulated
// opacity first reaches in_depthThreshold, or the compositing's hit, never
// behind the incoming scene depth. r = g = b = that depth, a = 1; where
// parts/depth/write would put back the incoming depth (no crossing), all 0.
vec4 rs_output(rs_Ray ray)
{
  rs_march(ray);
  if (!rs_depthFound)
  {
    return vec4(0.0);
  }
  vec4 clip = in_textureToClip * vec4(rs_depthPosition, 1.0);
  if (!(clip.w > 0.0))
  {
    return vec4(0.0);
  }
  float incoming = texelFetch(in_depthIncoming, ivec2(texCoord * in_viewportSize), 0).r;
  float depth = clamp(min(0.5 * clip.z / clip.w + 0.5, incoming), 0.0, 1.0);
  return vec4(vec3(depth), 1.0);
}
