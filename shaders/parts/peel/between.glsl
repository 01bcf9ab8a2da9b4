// What the pixel writes: a volume pass of VTK's dual depth peeling between two
// peels (its Peeling stage). This peel's layers lie at depths -outer.x (near)
// and outer.y (far), the next peel's at -inner.x and inner.y (x = -1: there is
// none). The ray from this peel's near layer to the next one's goes under the
// front colour so far (output 1, premultiplied, alpha = opacity: MAX blending
// keeps it), the ray from the next peel's far layer to this one's into the back
// colour (output 0), which the pass blends "over" the back layers.
//RAYSTAGE::Include(parts/peel/segment)
out vec4 fragOutput1;
uniform sampler2D outerDepthTex;
uniform sampler2D innerDepthTex;
uniform sampler2D lastFrontColorTex;

void rs_writeOutputs(rs_Ray ray, ivec2 pixel)
{
  vec2 outer = texelFetch(outerDepthTex, pixel, 0).xy;
  vec2 inner = texelFetch(innerDepthTex, pixel, 0).xy;
  vec4 before = texelFetch(lastFrontColorTex, pixel, 0);
  if (outer.x == -1.0 || before.a >= rs_peelOpaque)
  {
    discard; // peeled out, or hidden by what is in front: nothing changes here
  }
  bool last = inner.x == -1.0;
  vec4 front = rs_peelColor(ray, vec2(-outer.x, last ? outer.y : -inner.x));
  float transmittance = 1.0 - before.a;
  fragOutput0 = last || before.a + transmittance * front.a >= rs_peelOpaque
    ? vec4(0.0)
    : rs_peelColor(ray, vec2(inner.y, outer.y));
  fragOutput1 = vec4(before.rgb + transmittance * front.rgb,
    1.0 - transmittance * (1.0 - front.a));
}
