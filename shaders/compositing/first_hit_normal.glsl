// Compositing: first-hit normal. The unit gradient (world space, mapped from
// [-1,1] to [0,1] as RGB) at the first sample whose opacity is not zero; the
// ray ends there.
void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(0.0);
}

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  if (rs_classify(value, t).a > 0.0)
  {
    vec3 g = rs_gradient(t);
    vec3 n = rs_direction(g);
    acc = vec4(0.5 * n + 0.5, 1.0);
    rs_depthAt(t); // the depth is the hit's
    return false;
  }
  return true;
}

vec4 rs_compositeEnd(vec4 acc, rs_Ray ray)
{
  return acc;
}
