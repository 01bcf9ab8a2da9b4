// Output (statistics pass): the counts of this pixel's ray, read back and
// summed by the mapper (vtkRaystageMapper::GetLastFrameStatistics):
// r = ray samples, g = ray samples in blocks that can be visible,
// b = texture samples (gradients included), a = 1 (a ray was cast).
vec4 rs_output(rs_Ray ray)
{
  rs_march(ray);
  return vec4(float(rs_raySamples), float(rs_occupiedSamples), float(rs_textureSamples), 1.0);
}
