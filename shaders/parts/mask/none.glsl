// Mask: none (the mapper has no mask input). Every sample is kept and classified
// as its classification module says.
bool rs_masked(vec3 t)
{
  return false;
}

// The classified step c of value `value` at t after the mask's label map.
vec4 rs_maskStep(vec4 c, float value, vec3 t)
{
  return c;
}
