// What the pixel writes: the first volume pass of VTK's dual depth peeling
// (its InitializingDepth stage). Into the back colour (output 0) the ray behind
// the farthest translucent layer, into the front colour (output 1) the ray in
// front of the nearest; the whole ray into the back colour where there is no
// translucent layer. The ray already ends at the opaque scene's depth.
//RAYSTAGE::Include(parts/peel/segment)
out vec4 fragOutput1;
uniform sampler2D innerDepthTex; // (-nearest, farthest) translucent depth; x = -1: none

void rs_writeOutputs(rs_Ray ray, ivec2 pixel)
{
  vec2 inner = texelFetch(innerDepthTex, pixel, 0).xy;
  bool translucent = inner.x != -1.0;
  fragOutput1 = translucent ? rs_peelColor(ray, vec2(0.0, -inner.x)) : vec4(0.0);
  fragOutput0 = fragOutput1.a >= rs_peelOpaque
    ? vec4(0.0)
    : rs_peelColor(ray, translucent ? vec2(inner.y, 1.0) : vec2(0.0, 1.0));
}
