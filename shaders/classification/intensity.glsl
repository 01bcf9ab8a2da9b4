// Classification: intensity, no transfer function. The normalised value is the
// grey level and the opacity (per unit distance): an X-ray-like default view.
vec4 rs_classify(float value, vec3 t)
{
  return vec4(vec3(value), value);
}

vec4 rs_classifyStep(float previous, float value, vec3 t, rs_Ray ray)
{
  return vec4(vec3(value), min(1.0, rs_stepOpacity(value, ray) * rs_gradientOpacity(t)));
}

vec4 rs_classifyTail(float last, vec3 t, rs_Ray ray)
{
  return vec4(0.0); // the last sample stands for its whole step
}
