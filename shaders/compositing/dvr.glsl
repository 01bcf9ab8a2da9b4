// Compositing: direct volume rendering, front to back, emission-absorption.
// rs_classifyStep gives each step's colour and opacity (opacity corrected for
// the step length, or pre-integrated); the ray ends once the accumulated
// opacity reaches in_earlyRayTermination.
uniform float in_earlyRayTermination;
float rs_previousValue;

void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(0.0);
  rs_previousValue = -1.0; // none yet
}

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  float previous = rs_previousValue < 0.0 || rs_resumed ? value : rs_previousValue;
  rs_previousValue = value;
  vec4 c = rs_classifyStep(previous, value, t, ray);
  if (c.a <= 0.0)
  {
    return true; // nothing to add, and no shading to pay for
  }
  vec3 color = rs_shade(c.rgb, t, ray);
  acc.rgb += (1.0 - acc.a) * c.a * color;
  acc.a += (1.0 - acc.a) * c.a;
  return acc.a < in_earlyRayTermination;
}

vec4 rs_compositeEnd(vec4 acc, rs_Ray ray)
{
  return acc;
}
