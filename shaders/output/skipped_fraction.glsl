// Output (stage capture): the fraction of the ray's lattice steps
// (firstStep..lastStep) the skipping module jumped over as empty, walked as
// rs_accumulate walks them (the steps after the compositing ended the ray
// count as not skipped). r = g = b = the fraction, a = 1.
vec4 rs_output(rs_Ray ray)
{
  vec4 acc;
  rs_compositeBegin(acc);
  float offset = rs_rayStartOffset();
  int skipped = 0;
  for (int i = ray.firstStep; i <= ray.lastStep; ++i)
  {
    vec3 t = ray.origin + (float(i) + offset) * ray.step;
    int skip = rs_emptySteps(t, ray);
    if (skip > 0)
    {
      skipped += min(skip, ray.lastStep - i + 1);
      i += skip - 1;
      rs_resumed = true;
      continue;
    }
    float value = rs_sampleVolume(t);
    if (!rs_compositeSample(acc, value, t, ray))
    {
      break;
    }
    rs_resumed = false;
  }
  float steps = float(max(ray.lastStep - ray.firstStep + 1, 1));
  return vec4(vec3(float(skipped) / steps), 1.0);
}
