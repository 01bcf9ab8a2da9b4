// Output (DVR and ISO on several ranks): the pieces' images composited front to
// back in float by the ranks (in_combined, one texel per pixel of the viewport,
// premultiplied), transparent where another rank draws the pixel; with the
// "everywhere" entry/exit, so every pixel this rank owns is drawn.
uniform sampler2D in_combined;

vec4 rs_output(rs_Ray ray)
{
  return texelFetch(in_combined, ivec2(texCoord * in_viewportSize), 0);
}
