// Compositing: minimum intensity projection. The smallest value along the ray,
// classified once. No early termination (any sample can lower the minimum).
void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(2.0); // x: the minimum so far (values are in [0,1])
}

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  acc.x = min(acc.x, value);
  return true;
}

vec4 rs_compositeEnd(vec4 acc, rs_Ray ray)
{
  if (acc.x > 1.5)
  {
    return vec4(0.0);
  }
  vec4 c = rs_classify(acc.x, ray.entry);
  float alpha = clamp(c.a, 0.0, 1.0);
  return vec4(c.rgb * alpha, alpha);
}
