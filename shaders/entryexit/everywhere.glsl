// Entry/exit: a ray for every pixel, through the centre of the box. The resolve
// pass of pieces on several ranks uses it: it reads the ranks' combined
// accumulators and marches nothing, so every pixel must be drawn.
bool rs_entryExit(ivec2 pixel, out vec3 entry, out vec3 exit)
{
  entry = vec3(0.5);
  exit = vec3(0.5);
  return true;
}
