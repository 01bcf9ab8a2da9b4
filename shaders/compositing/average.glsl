// Compositing: average intensity. The mean value along the ray, classified
// once. Every sample counts, so there is no early termination.
void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(0.0); // x: sum of values, y: number of samples
}

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  acc.xy += vec2(value, 1.0);
  return true;
}

vec4 rs_compositeEnd(vec4 acc, rs_Ray ray)
{
  if (acc.y < 1.0)
  {
    return vec4(0.0);
  }
  vec4 c = rs_classify(acc.x / acc.y, ray.entry);
  float alpha = clamp(c.a, 0.0, 1.0);
  return vec4(c.rgb * alpha, alpha);
}
