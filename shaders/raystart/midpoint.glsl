// Ray start: samples at the middle of each step (midpoint rule).
float rs_rayStartOffset()
{
  return 0.5;
}
