// Compositing: additive as VTK's stock GPU ray caster draws it (BlendMode ADDITIVE_BLEND):
// the sum over the ray's samples of each sample's opacity times its normalised value,
// the opacity scaled linearly by the step over the unit distance (as the stock opacity
// table is for this mode), clamped to 1 and shown as an opaque grey level (the colour
// function is not read). An invisible sample adds nothing.
void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(0.0); // x: the sum
}

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  float a = clamp(rs_classify(value, t).a, 0.0, 1.0);
  acc.x += a * value * ray.stepWorld * rs_stepWeight / in_unitDistance;
  return true;
}

vec4 rs_compositeEnd(vec4 acc, rs_Ray ray)
{
  return vec4(vec3(clamp(acc.x, 0.0, 1.0)), 1.0);
}
