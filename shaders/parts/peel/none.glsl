// What the pixel writes: no depth peeling (the default). Its one colour is its
// whole ray's.
void rs_writeOutputs(rs_Ray ray, ivec2 pixel)
{
  fragOutput0 = rs_finite(rs_output(ray));
}
