// Compositing: direct volume rendering, front to back, emission-absorption.
// rs_classifyStep gives each step's colour and opacity (opacity corrected for
// the step length, or pre-integrated); the ray ends once the accumulated
// opacity reaches in_earlyRayTermination.
uniform float in_earlyRayTermination;
float rs_previousValue;
vec3 rs_previousPosition;

void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(0.0);
  rs_previousValue = -1.0; // none yet
}

void rs_blend(inout vec4 acc, vec4 c, vec3 t, rs_Ray ray)
{
  vec3 color = rs_shade(c.rgb, t, ray);
  acc.rgb += (1.0 - acc.a) * c.a * color;
  acc.a += (1.0 - acc.a) * c.a;
}

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  // After a skip the step before this sample lay in empty space: it counts as
  // constant at this sample's value (which is invisible there too).
  float previous = rs_resumed ? value : rs_previousValue;
  rs_previousValue = value;
  rs_previousPosition = t;
  vec4 c = rs_classifyStep(previous, value, t, ray);
  if (c.a > 0.0) // nothing to add, and no shading to pay for, otherwise
  {
    rs_blend(acc, c, t, ray);
  }
  return acc.a < in_earlyRayTermination;
}

vec4 rs_compositeEnd(vec4 acc, rs_Ray ray)
{
  if (rs_previousValue >= 0.0)
  {
    rs_endedEarly = acc.a >= in_earlyRayTermination;
    vec4 c = rs_classifyTail(rs_previousValue, rs_previousPosition, ray);
    if (c.a > 0.0)
    {
      rs_blend(acc, c, rs_previousPosition, ray);
    }
  }
  return acc;
}
