// Entry/exit: a ray for every pixel, at the centre of the piece's own box. The resolve
// pass of pieces on several ranks uses it: it reads the ranks' combined
// accumulators and marches nothing, so every pixel must be drawn.
bool rs_entryExit(ivec2 pixel, out vec3 entry, out vec3 exit)
{
  entry = 0.5 * (in_ownedMin + in_ownedMax);
  exit = entry;
  return true;
}
