// What the pixel writes: the last volume pass of VTK's dual depth peeling (its
// AlphaBlending stage), when the peels ran out before the layers did: the ray
// over the depths no peel reached, (-range.x, range.y), blended "over" the back
// colour.
//RAYSTAGE::Include(parts/peel/segment)
uniform sampler2D depthRangeTex;

void rs_writeOutputs(rs_Ray ray, ivec2 pixel)
{
  vec2 range = texelFetch(depthRangeTex, pixel, 0).xy;
  if (range.x == -1.0)
  {
    discard; // every layer here was peeled
  }
  fragOutput0 = rs_peelColor(ray, vec2(-range.x, range.y));
}
