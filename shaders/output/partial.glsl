// Output (pieces on several ranks): the ray's accumulator before
// rs_compositeEnd, unclamped in a float target. vtkRaystagePieceCompositor
// combines the ranks' accumulators (maximum, minimum or sum, as the compositing
// module's record says) and the resolve output finishes them.
vec4 rs_output(rs_Ray ray)
{
  return rs_accumulate(ray);
}
