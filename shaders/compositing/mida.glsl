// Compositing: maximum intensity difference accumulation (Bruckner and Groeller,
// "Instant Volume Visualization using Maximum Intensity Difference
// Accumulation", 2009). Like DVR, but where a sample exceeds the maximum so far
// by delta, what was accumulated in front is weighted down by beta = 1 - delta,
// so high values show through as in MIP while the structure keeps DVR's depth
// cues. Values are normalised to [0,1], so delta is in [0,1].
uniform float in_earlyRayTermination;
float rs_midaMaximum;
float rs_previousValue;

void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(0.0);
  rs_midaMaximum = 0.0;
  rs_previousValue = -1.0;
}

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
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
