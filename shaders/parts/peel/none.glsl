// What the pixel writes: no depth peeling (the default). Its one colour is its
// whole ray's. vtkOpenGLShaderProperty replacements of the skeleton's first line
// below (the output of the whole ray) keep working, NaN checked after them.
void rs_writeOutputs(rs_Ray ray, ivec2 pixel)
{
  fragOutput0 = rs_output(ray);
  fragOutput0 = rs_finite(fragOutput0);
}
