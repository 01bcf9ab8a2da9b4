// Compositing: isosurfaces. Between consecutive samples, each of the
// in_numIsoValues values (normalised like the volume) that the ray crosses is
// located by bisection, then shaded there and composited front to back with the
// transfer function's colour and opacity at that value.
uniform float in_isoValues[8];
uniform int in_numIsoValues;
uniform float in_earlyRayTermination;
float rs_previousValue;
vec3 rs_previousPosition;

void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(0.0);
  rs_previousValue = -1.0;
}

// Where between a (value fa) and b the value iso is met: bisection on the data.
vec3 rs_refineCrossing(vec3 a, float fa, vec3 b, float iso)
{
  for (int k = 0; k < 8; ++k)
  {
    vec3 m = 0.5 * (a + b);
    float fm = rs_sampleVolume(m);
    if ((fm - iso) * (fa - iso) <= 0.0)
    {
      b = m;
    }
    else
    {
      a = m;
      fa = fm;
    }
  }
  return 0.5 * (a + b);
}

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  float previous = rs_previousValue;
  vec3 previousPosition = rs_previousPosition;
  rs_previousValue = value;
  rs_previousPosition = t;
  if (previous < 0.0)
  {
    return true;
  }
  for (int i = 0; i < in_numIsoValues; ++i)
  {
    float iso = in_isoValues[i];
    if ((previous - iso) * (value - iso) > 0.0 || previous == value)
    {
      continue;
    }
    vec3 hit = rs_refineCrossing(previousPosition, previous, t, iso);
    vec4 c = rs_classify(iso, hit);
    float alpha = clamp(c.a, 0.0, 1.0);
    vec3 color = rs_shade(c.rgb, hit, ray);
    acc.rgb += (1.0 - acc.a) * alpha * color;
    acc.a += (1.0 - acc.a) * alpha;
  }
  return acc.a < in_earlyRayTermination;
}

vec4 rs_compositeEnd(vec4 acc, rs_Ray ray)
{
  return acc;
}
