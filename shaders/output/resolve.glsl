// Output (pieces on several ranks): rs_compositeEnd of the accumulator all
// ranks combined for this pixel (in_combined, one texel per pixel of the
// viewport), neutral where another rank draws the pixel; with the
// "everywhere" entry/exit, so every pixel this rank owns is drawn.
uniform sampler2D in_combined;

vec4 rs_output(rs_Ray ray)
{
  return rs_compositeEnd(texelFetch(in_combined, ivec2(texCoord * in_viewportSize), 0), ray);
}
