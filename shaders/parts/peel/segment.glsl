// Included by the depth-peeling parts (parts/peel/*): the share of a pixel's ray
// between two window depths, as VTK's dual depth peeling (vtkDualDepthPeelingPass)
// asks its volume pass for it between the depths of the translucent layers
// peeled so far. A segment takes the whole ray's lattice samples that lie in
// [zStart, zEnd), and its first and last steps reach its ends (the entry and
// exit of rs_Ray): the segments of a pixel together take each sample and step
// of the unpeeled ray once, composited "over" by the peeling pass.
uniform mat4 in_peelTextureToClip; // texture coordinates -> clip coordinates

// A front colour this opaque hides what lies behind it in the peeling's 8-bit
// targets (less than half a level): the segments behind it are not marched.
const float rs_peelOpaque = 1.0 - 0.5 / 255.0;

// Where along the ray (0: entry, 1: exit) window depth z lies.
float rs_peelDepthToRay(rs_Ray ray, float z)
{
  vec4 c0 = in_peelTextureToClip * vec4(ray.entry, 1.0);
  vec4 c1 = in_peelTextureToClip * vec4(ray.exit, 1.0) - c0;
  // NDC depth along the ray: (c0.z + s c1.z) / (c0.w + s c1.w).
  float ndc = 2.0 * z - 1.0;
  float denominator = c1.z - ndc * c1.w;
  if (abs(denominator) < 1e-30)
  {
    return ndc * c0.w >= c0.z ? 2.0 : -1.0; // a ray of one depth: after it, or before
  }
  return (ndc * c0.w - c0.z) / denominator;
}

// The ray cut to window depths [zStart, zEnd); false when nothing of it lies there.
bool rs_peelSegment(inout rs_Ray ray, float zStart, float zEnd)
{
  float s0 = zStart <= 0.0 ? 0.0 : max(0.0, rs_peelDepthToRay(ray, zStart));
  float s1 = zEnd >= 1.0 ? 1.0 : min(1.0, rs_peelDepthToRay(ray, zEnd));
  if (!(s0 < s1))
  {
    return false;
  }
  vec3 entry = ray.entry;
  vec3 span = ray.exit - ray.entry;
  float offset = rs_rayStartOffset();
  float stepSquared = max(dot(ray.step, ray.step), 1e-30);
  if (s0 > 0.0)
  {
    ray.entry = entry + s0 * span;
    float u = dot(ray.entry - ray.origin, ray.step) / stepSquared;
    ray.firstStep = max(ray.firstStep, int(ceil(u - offset)));
  }
  if (s1 < 1.0)
  {
    ray.exit = entry + s1 * span;
    float u = dot(ray.exit - ray.origin, ray.step) / stepSquared;
    ray.lastStep = min(ray.lastStep, int(ceil(u - offset)) - 1);
  }
  return true;
}

// The premultiplied colour of the ray's segment over window depths range.x to
// range.y (none where range.x >= range.y).
vec4 rs_peelColor(rs_Ray ray, vec2 range)
{
  rs_Ray segment = ray;
  if (!(range.x < range.y) || !rs_peelSegment(segment, range.x, range.y))
  {
    return vec4(0.0);
  }
  rs_resumed = false;
  rs_endedEarly = false;
  return rs_finite(rs_output(segment));
}
