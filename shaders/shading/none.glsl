// Shading: none (emission only). Also chosen when the compositing does not shade.
vec3 rs_shade(vec3 color, vec3 t, rs_Ray ray)
{
  return color;
}
