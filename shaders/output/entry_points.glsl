// Output (debug): the entry points, texture coordinate as RGB.
vec4 rs_output(rs_Ray ray)
{
  return vec4(ray.entry, 1.0);
}
