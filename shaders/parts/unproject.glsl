// Included by the entry and exit passes and by entryexit/box: the texture-space
// point seen at a pixel at a given window depth (0 = near plane, 1 = far plane).
// The including program declares in_viewportSize.
uniform mat4 in_clipToTexture;

vec3 rs_unproject(vec2 pixel, float windowDepth)
{
  vec4 ndc = vec4(pixel / in_viewportSize * 2.0 - 1.0, windowDepth * 2.0 - 1.0, 1.0);
  vec4 t = in_clipToTexture * ndc;
  return t.xyz / t.w;
}
