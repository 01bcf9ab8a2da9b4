// Output (debug): samples taken along each ray as a heat map, from black (none)
// through blue, green and yellow to white at in_sampleCountScale samples.
vec4 rs_output(rs_Ray ray)
{
  rs_march(ray);
  float x = clamp(float(rs_raySamples) / in_sampleCountScale, 0.0, 1.0);
  vec3 heat = clamp(vec3(3.0 * x - 1.5, 1.5 - abs(3.0 * x - 1.5), 1.0 - 2.0 * x), 0.0, 1.0);
  heat = x > 0.0 ? max(heat, vec3(0.1)) + vec3(max(0.0, 4.0 * x - 3.0)) : vec3(0.0);
  return vec4(clamp(heat, 0.0, 1.0), 1.0);
}
