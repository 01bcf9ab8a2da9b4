// Output (MIDA on several ranks, first pass): r = the index of the ray's first
// sample in this piece on the whole dataset's lattice (it orders the pieces
// along the ray), g = the largest value of the piece's samples (-1: none),
// b = 1 (this piece has a ray here). vtkRaystagePieceCompositor orders the
// ranks per pixel and gives each the maximum of the pieces in front of it.
vec4 rs_output(rs_Ray ray)
{
  float maximum = -1.0;
  float offset = rs_rayStartOffset();
  for (int i = ray.firstStep; i <= ray.lastStep; ++i)
  {
    maximum = max(maximum, rs_sampleVolume(ray.origin + (float(i) + offset) * ray.step));
  }
  return vec4(float(ray.firstStep), maximum, 1.0, 0.0);
}
