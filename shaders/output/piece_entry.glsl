// Output (DVR and ISO on several ranks, first pass): r = the index of the ray's
// first sample in this piece on the whole dataset's lattice (it orders the
// pieces along the ray), b = 1 (this piece has a ray here). No volume is read.
// vtkRaystagePieceCompositor::CombineOver composites the pieces' images in
// that order in float.
vec4 rs_output(rs_Ray ray)
{
  return vec4(float(ray.firstStep), 0.0, 1.0, 0.0);
}
