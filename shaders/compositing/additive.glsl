// Compositing: additive (emission only, no absorption). Each sample adds its
// premultiplied colour weighted by the step's length in opacity unit
// distances; the sum is clamped to [0,1] at the end. No early termination:
// nothing occludes.
void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(0.0);
}

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  vec4 c = rs_classify(value, t);
  acc += vec4(c.rgb * c.a, c.a) * (ray.stepWorld * rs_stepWeight / in_unitDistance);
  return true;
}

vec4 rs_compositeEnd(vec4 acc, rs_Ray ray)
{
  vec4 sum = clamp(acc, 0.0, 1.0);
  return vec4(min(sum.rgb, vec3(sum.a)), sum.a); // keep it a valid premultiplied colour
}
