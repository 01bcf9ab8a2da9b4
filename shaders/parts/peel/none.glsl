// What the pixel writes: no depth peeling (the default). Its one colour is its
// whole ray's. (The line below is the one vtkOpenGLShaderProperty replacements of
// "fragOutput0 = rs_output(ray);" change.)
void rs_writeOutputs(rs_Ray ray, ivec2 pixel)
{
  fragOutput0 = rs_output(ray);
  fragOutput0 = rs_finite(fragOutput0);
}
