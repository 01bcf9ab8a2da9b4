// Compositing: average intensity as VTK's stock GPU ray caster draws it (BlendMode
// AVERAGE_INTENSITY_BLEND): the mean over the ray's samples of each sample's opacity
// (the opacity function's value, not corrected for the step) times its normalised
// value, shown as an opaque grey level (the colour function is not read). Every
// sample counts, so there is no early termination.
void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(0.0); // x: sum of opacity * value, y: number of samples
}

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  acc.xy += vec2(clamp(rs_classify(value, t).a, 0.0, 1.0) * value, 1.0);
  return true;
}

vec4 rs_compositeEnd(vec4 acc, rs_Ray ray)
{
  if (acc.y < 1.0)
  {
    return vec4(0.0);
  }
  return vec4(vec3(clamp(acc.x / acc.y, 0.0, 1.0)), 1.0);
}
