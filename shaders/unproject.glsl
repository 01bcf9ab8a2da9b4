// Shared by the entry, exit and ray-traversal passes: the texture-space point
// seen at a pixel at a given window depth (0 = near plane, 1 = far plane).
uniform mat4 in_clipToTexture;
uniform vec2 in_viewportSize;

vec3 rs_unproject(vec2 pixel, float windowDepth)
{
  vec4 ndc = vec4(pixel / in_viewportSize * 2.0 - 1.0, windowDepth * 2.0 - 1.0, 1.0);
  vec4 t = in_clipToTexture * ndc;
  return t.xyz / t.w;
}
