// Output (debug): the ray length in texture space, 0 (black) to the cube's
// diagonal sqrt(3) (white).
vec4 rs_output(rs_Ray ray)
{
  float len = length(ray.exit - ray.entry) / sqrt(3.0);
  return vec4(vec3(len), 1.0);
}
