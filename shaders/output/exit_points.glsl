// Output (debug): the exit points, texture coordinate as RGB.
vec4 rs_output(rs_Ray ray)
{
  return vec4(ray.exit, 1.0);
}
