// Classification: pre-integrated 1D transfer function (Engel et al. 2001). The
// table in_preIntegration holds, for each (front, back) pair of table
// coordinates, the premultiplied RGBA of a segment of world length
// in_preIntegrationStep (half the nominal ray step) along which the value varies
// linearly: the same emission-absorption model as transfer_function_1d,
// integrated exactly along the segment, so thin features of the transfer
// function between samples are not missed.
//
// The segment model. Each step is split at its middle and the two halves are
// looked up. A straight value ramp from one sample to the next would have, on a
// smooth transfer function, about twice the error of transfer_function_1d's
// per-sample steps (both O(h^2), same sign), and where a step spans more than
// a voxel it cuts every peak of the value between samples: pre-integration
// then sees less than is there (biased low), where transfer_function_1d's point
// samples err either way.
// - Steps of half a voxel or less (in_samplingRate >= 1.5): the middle is
//   estimated from the samples, no extra read. It is the straight one minus k
//   times the second difference of the step's two samples and the one before
//   them: k = 1/6 makes the two straight halves hold the area of the quadratic
//   through the three samples; where the three samples rise or fall steadily
//   with one much larger step (a kink of the trilinear field: an edge starting
//   or ending), k grows towards 1/3, the expected middle of a ramp that starts
//   or ends at a uniformly placed point of the step.
// (The rate is rs_stepRate(): in_samplingRate, or with an error target that of
// the step from the sample before, whose older sample is not used where the
// spacing changed.)
// - Longer steps (in_samplingRate < 1.5): the middle is read from the volume,
//   one more texture read per step. The estimate fails there: on
//   Marschner-Lobb 128^3 at rate 0.25 it gave 0.865/255 against the converged
//   reference where transfer_function_1d gives 0.584 (the read middle: 0.48);
//   on neghip at rate 1, 0.57 against 0.56 (read: 0.34).
// The partial segments at both ends of the ray are split the same way (their
// middle read, or straight); the step after a skip is constant (empty space).
// The estimated middle may leave the two samples' range (by k times the second
// difference); skipping empty blocks left the images unchanged in
// TestRaystagePreIntegrationAccuracy and TestRaystageEmptySpaceSkipping.
// Single samples (rs_classify) read the plain 1D table.
uniform sampler2D in_transferFunction1D;
uniform sampler2D in_preIntegration;
uniform vec2 in_valueToTable;
uniform float in_tableSize;
uniform float in_preIntegrationSize;
uniform float in_preIntegrationStep;

// Steps up to this many samples per voxel read their middle from the volume.
const float rs_readMiddleBelowRate = 1.5;

// The sample before `previous` at the regular spacing; < 0 when there is none.
float rs_preIntegratedOlder = -1.0;

float rs_tableCoordinate(float value)
{
  return clamp(value * in_valueToTable.x + in_valueToTable.y, 0.0, 1.0);
}

vec4 rs_classify(float value, vec3 t)
{
  float u = rs_tableCoordinate(value);
  return texture(in_transferFunction1D, vec2((u * (in_tableSize - 1.0) + 0.5) / in_tableSize, 0.5));
}

// Premultiplied RGBA of a straight segment from value `front` to `back` of
// world length `len`. The table is made for in_preIntegrationStep; the optical
// depth of a straight segment is proportional to its length (exact), its mean
// colour is kept.
vec4 rs_preIntegratedPiece(float front, float back, float len)
{
  vec2 uv = vec2(rs_tableCoordinate(front), rs_tableCoordinate(back));
  vec4 segment = texture(in_preIntegration,
    (uv * (in_preIntegrationSize - 1.0) + 0.5) / in_preIntegrationSize);
  float alpha = clamp(segment.a, 0.0, 1.0);
  if (alpha <= 1e-7)
  {
    return vec4(0.0);
  }
  float stepAlpha = 1.0 - pow(1.0 - min(alpha, 0.9999999), len / in_preIntegrationStep);
  return vec4(segment.rgb * (stepAlpha / alpha), stepAlpha);
}

// Colour (not premultiplied) and opacity of a segment from `front` through
// `middle` (at its half-way point) to `back`, of world length `len`.
vec4 rs_preIntegratedSegment(float front, float middle, float back, float len)
{
  vec4 near = rs_preIntegratedPiece(front, middle, 0.5 * len);
  vec4 far = rs_preIntegratedPiece(middle, back, 0.5 * len);
  vec4 sum = near + (1.0 - near.a) * far;
  return sum.a > 0.0 ? vec4(sum.rgb / sum.a, sum.a) : vec4(0.0);
}

// The middle of the step from `previous` to `value` (older: the sample before
// previous, equally spaced; < 0 when there is none). See the top of the file.
float rs_preIntegratedMiddle(float older, float previous, float value)
{
  float straight = 0.5 * (previous + value);
  if (older < 0.0)
  {
    return straight;
  }
  float d0 = previous - older, d1 = value - previous;
  float corner = d0 * d1 > 0.0 ? abs(abs(d1) - abs(d0)) / (abs(d1) + abs(d0)) : 0.0;
  float k = mix(1.0 / 6.0, 1.0 / 3.0, corner);
  return straight - k * (d1 - d0);
}

// The middle of the segment from texture position a (value `front`) to b
// (value `back`): read from the volume for long steps, else straight.
float rs_preIntegratedPartialMiddle(vec3 a, float front, vec3 b, float back)
{
  return rs_stepRate() < rs_readMiddleBelowRate ? rs_sampleVolume(0.5 * (a + b))
                                                 : 0.5 * (front + back);
}

// The fraction of a step between two points of the ray.
float rs_stepsBetween(vec3 a, vec3 b, rs_Ray ray)
{
  return length(b - a) / max(length(ray.step), 1e-20);
}

vec4 rs_preIntegratedStep(float previous, float value, vec3 t, rs_Ray ray)
{
  float older = rs_preIntegratedOlder;
  // After this step, `previous` is the regular sample before the next one's,
  // unless this step started at the entry point or after a skip.
  rs_preIntegratedOlder = (previous < 0.0 || rs_resumed) ? -1.0 : previous;
  if (previous < 0.0)
  {
    // The first segment runs from the entry point to the first sample.
    float entry = rs_sampleVolume(ray.entry);
    float len = rs_stepsBetween(ray.entry, t, ray) * ray.stepWorld;
    float middle = rs_preIntegratedPartialMiddle(ray.entry, entry, t, value);
    return rs_preIntegratedSegment(entry, middle, value, len);
  }
  float middle = rs_resumed ? value
    : rs_stepRate() < rs_readMiddleBelowRate ? rs_sampleVolume(t - 0.5 * ray.step)
                                               : rs_preIntegratedMiddle(rs_spacingChanged() ? -1.0 : older, previous, value);
  return rs_preIntegratedSegment(previous, middle, value, ray.stepWorld);
}

vec4 rs_preIntegratedTail(float last, vec3 t, rs_Ray ray)
{
  if (rs_endedEarly)
  {
    // The ray stopped at this sample: cover the half step after it as
    // transfer_function_1d's last sample does (constant), not the rest of the ray.
    vec4 piece = rs_preIntegratedPiece(last, last, 0.5 * ray.stepWorld);
    return piece.a > 0.0 ? vec4(piece.rgb / piece.a, piece.a) : vec4(0.0);
  }
  float exitValue = rs_sampleVolume(ray.exit);
  float len = rs_stepsBetween(t, ray.exit, ray) * ray.stepWorld;
  float middle = rs_preIntegratedPartialMiddle(t, last, ray.exit, exitValue);
  return rs_preIntegratedSegment(last, middle, exitValue, len);
}

// The volume property's gradient opacity (parts/gradient_opacity) scales each
// segment's opacity by its value at the sample the segment ends (or, for the
// tail, starts) at, as stock scales a step's.
vec4 rs_classifyStep(float previous, float value, vec3 t, rs_Ray ray)
{
  vec4 c = rs_preIntegratedStep(previous, value, t, ray);
  return vec4(c.rgb, c.a * rs_gradientOpacity(t));
}

vec4 rs_classifyTail(float last, vec3 t, rs_Ray ray)
{
  vec4 c = rs_preIntegratedTail(last, t, ray);
  return vec4(c.rgb, c.a * rs_gradientOpacity(t));
}
