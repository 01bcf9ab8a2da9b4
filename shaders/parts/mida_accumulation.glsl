// The part of MIDA compositing that mida.glsl and mida_resumed.glsl share:
// the per-sample accumulation and the end of the ray (see mida.glsl).
uniform float in_earlyRayTermination;
float rs_midaMaximum;
float rs_previousValue;

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  if (acc.a >= in_earlyRayTermination)
  {
    return false; // the pieces in front ended the ray
  }
  float delta = max(value - rs_midaMaximum, 0.0);
  rs_midaMaximum = max(rs_midaMaximum, value);
  float beta = 1.0 - delta;
  float previous = rs_previousValue; // < 0 for the first sample
  rs_previousValue = value;
  vec4 c = rs_classifyStep(previous, value, t, ray);
  vec3 color = c.a > 0.0 ? rs_shade(c.rgb, t, ray) : vec3(0.0);
  float front = 1.0 - beta * acc.a; // what the weighted-down front lets through
  acc.rgb = beta * acc.rgb + front * c.a * color;
  acc.a = beta * acc.a + front * c.a;
  return acc.a < in_earlyRayTermination;
}

vec4 rs_compositeEnd(vec4 acc, rs_Ray ray)
{
  return acc;
}
