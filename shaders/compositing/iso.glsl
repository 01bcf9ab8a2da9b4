// Compositing: isosurfaces. in_isoValues holds in_numIsoValues isosurface
// values, normalised like the volume and sorted ascending, one texel each.
// The values the ray crosses between consecutive samples are those whose rank
// in that list lies between the two samples' ranks (rs_isoRank: a binary
// search, so a step costs O(log n) however many values there are). Each
// crossing is located by bisection on the data, shaded there and composited
// front to back, in ray order, with the transfer function's colour and
// opacity at its value.
uniform sampler1D in_isoValues;
uniform int in_numIsoValues;
uniform float in_earlyRayTermination;
float rs_previousValue;
vec3 rs_previousPosition;
int rs_previousRank;

float rs_isoValue(int i)
{
  return texelFetch(in_isoValues, i, 0).r;
}

// How many isovalues are <= value. A step from value p to value v crosses the
// values iso with min(p, v) < iso <= max(p, v): ranks rs_isoRank(min) to
// rs_isoRank(max) - 1.
int rs_isoRank(float value)
{
  int lo = 0;
  int hi = in_numIsoValues;
  while (lo < hi)
  {
    int mid = (lo + hi) / 2;
    if (rs_isoValue(mid) <= value)
    {
      lo = mid + 1;
    }
    else
    {
      hi = mid;
    }
  }
  return lo;
}

void rs_compositeBegin(inout vec4 acc)
{
  acc = vec4(0.0);
  rs_previousValue = -1.0;
  rs_previousRank = 0;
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

// The isosurface of value iso, crossed between a (value fa) and b, over acc.
void rs_compositeCrossing(inout vec4 acc, vec3 a, float fa, vec3 b, float iso, rs_Ray ray)
{
  vec3 hit = rs_refineCrossing(a, fa, b, iso);
  vec4 c = rs_classify(iso, hit);
  float alpha = clamp(c.a, 0.0, 1.0);
  vec3 color = rs_shade(c.rgb, hit, ray);
  acc.rgb += (1.0 - acc.a) * alpha * color;
  acc.a += (1.0 - acc.a) * alpha;
  rs_depthAtOpacity(acc.a, hit); // the depth: the first surface that makes it opaque enough
}

// The isosurfaces crossed on the way from a (value fa, rank ra) to b (rank rb),
// composited over acc in ray order.
void rs_compositeCrossings(inout vec4 acc, vec3 a, float fa, int ra, vec3 b, int rb, rs_Ray ray)
{
  // Rising: ranks ra up to rb - 1; falling: ra - 1 down to rb.
  int direction = rb > ra ? 1 : -1;
  int first = rb > ra ? ra : ra - 1;
  int crossings = abs(rb - ra);
  for (int k = 0; k < crossings && acc.a < in_earlyRayTermination; ++k)
  {
    rs_compositeCrossing(acc, a, fa, b, rs_isoValue(first + direction * k), ray);
  }
}

bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray)
{
  float previous = rs_previousValue;
  vec3 previousPosition = rs_previousPosition;
  int previousRank = rs_previousRank;
  if (previous < 0.0 && rs_onInternalFace(ray.entry))
  {
    // The ray comes from another piece: the part of the step in this piece
    // starts at the shared face (the other piece ends its part there).
    previousPosition = ray.entry;
    previous = rs_sampleVolume(ray.entry);
    previousRank = rs_isoRank(previous);
  }
  int rank = rs_isoRank(value);
  rs_previousValue = value;
  rs_previousPosition = t;
  rs_previousRank = rank;
  if (previous >= 0.0 && rank != previousRank)
  {
    rs_compositeCrossings(acc, previousPosition, previous, previousRank, t, rank, ray);
  }
  return acc.a < in_earlyRayTermination;
}

vec4 rs_compositeEnd(vec4 acc, rs_Ray ray)
{
  if (rs_previousValue >= 0.0 && acc.a < in_earlyRayTermination && rs_onInternalFace(ray.exit))
  {
    // The ray goes on in another piece: this piece's part of the step ends at the face.
    int rank = rs_isoRank(rs_sampleVolume(ray.exit));
    if (rank != rs_previousRank)
    {
      rs_compositeCrossings(acc, rs_previousPosition, rs_previousValue, rs_previousRank,
        ray.exit, rank, ray);
    }
  }
  return acc;
}
