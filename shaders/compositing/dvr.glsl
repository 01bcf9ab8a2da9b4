// Compositing: direct volume rendering, front to back, emission-absorption.
// Opacity is given per in_unitDistance (ParaView's ScalarOpacityUnitDistance) and
// corrected for the step: alpha' = 1 - (1 - alpha)^(stepWorld / unitDistance).
// The ray ends once the accumulated opacity reaches in_earlyRayTermination.
uniform float in_unitDistance;
uniform float in_earlyRayTermination;

void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(0.0);
}

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  vec4 c = rs_classify(value, t);
  float alpha = 1.0 - pow(1.0 - clamp(c.a, 0.0, 1.0), ray.stepWorld / in_unitDistance);
  vec3 color = rs_shade(c.rgb, t, ray);
  acc.rgb += (1.0 - acc.a) * alpha * color;
  acc.a += (1.0 - acc.a) * alpha;
  return acc.a < in_earlyRayTermination;
}

vec4 rs_compositeEnd(vec4 acc, rs_Ray ray)
{
  return acc;
}
