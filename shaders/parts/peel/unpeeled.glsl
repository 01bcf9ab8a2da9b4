// What the pixel writes: the first volume pass of VTK's dual depth peeling for a
// configuration whose rays cannot be cut into segments (their colours do not
// composite "over": MIP, Average...; a debug view). The whole ray goes into the
// back colour (output 0), behind every translucent layer, and nothing into the
// front colour; the later volume passes draw nothing.
out vec4 fragOutput1;

void rs_writeOutputs(rs_Ray ray, ivec2 pixel)
{
  fragOutput0 = rs_finite(rs_output(ray));
  fragOutput1 = vec4(0.0);
}
