// Output: the composited image.
vec4 rs_output(rs_Ray ray)
{
  return rs_march(ray);
}
