// Shading: none (emission only).
vec3 rs_shade(vec3 color, vec3 t, rs_Ray ray)
{
  return color;
}
