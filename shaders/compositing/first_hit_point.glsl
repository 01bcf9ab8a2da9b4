// Compositing: first-hit point. The texture coordinate (as RGB) of the first
// sample whose opacity is not zero, in the whole dataset's texture space (the
// same colours on one rank and on several); the ray ends there.
void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(0.0);
}

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  if (rs_classify(value, t).a > 0.0)
  {
    acc = vec4(rs_wholeTexture(t), 1.0);
    rs_depthAt(t); // the depth is the hit's
    return false;
  }
  return true;
}

vec4 rs_compositeEnd(vec4 acc, rs_Ray ray)
{
  return acc;
}
