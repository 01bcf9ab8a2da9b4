// Compositing: MIDA (mida.glsl) continuing a ray from the pieces in front of
// this one, on several ranks (vtkRaystagePieceCompositor, rule Ordered). Each
// ray starts from their accumulator and maximum, one texel per pixel
// (in_incomingAccumulator, in_incomingMaximum), and pixels whose turn it is
// not (maximum < 0) are left alone. Built only for those rounds: its samplers
// are bound then.
//RAYSTAGE::Include(parts/mida_accumulation)
uniform sampler2D in_incomingAccumulator;
uniform sampler2D in_incomingMaximum;

void rs_compositeBegin(inout vec4 acc)
{
  ivec2 pixel = ivec2(texCoord * in_viewportSize);
  rs_midaMaximum = texelFetch(in_incomingMaximum, pixel, 0).r;
  if (rs_midaMaximum < 0.0)
  {
    discard; // another rank continues this pixel's ray in this round
  }
  acc = texelFetch(in_incomingAccumulator, pixel, 0);
  rs_previousValue = -1.0;
}
