// Classification: pre-integrated 1D transfer function (Engel et al. 2001). The
// table in_preIntegration holds, for each (front, back) pair of table
// coordinates, the premultiplied RGBA of a segment of world length
// in_preIntegrationStep along which the value varies linearly: the same
// emission-absorption model as transfer_function_1d, integrated exactly between
// samples, so thin features of the transfer function are not missed.
// Single samples (rs_classify) read the plain 1D table.
uniform sampler2D in_transferFunction1D;
uniform sampler2D in_preIntegration;
uniform vec2 in_valueToTable;
uniform float in_tableSize;
uniform float in_preIntegrationSize;
uniform float in_preIntegrationStep;

float rs_tableCoordinate(float value)
{
  return clamp(value * in_valueToTable.x + in_valueToTable.y, 0.0, 1.0);
}

vec4 rs_classify(float value, vec3 t)
{
  float u = rs_tableCoordinate(value);
  return texture(in_transferFunction1D, vec2((u * (in_tableSize - 1.0) + 0.5) / in_tableSize, 0.5));
}

// The segment from value `front` to `back` over `steps` ray steps.
vec4 rs_preIntegratedSegment(float front, float back, float steps, rs_Ray ray)
{
  vec2 uv = vec2(rs_tableCoordinate(front), rs_tableCoordinate(back));
  vec4 segment = texture(in_preIntegration,
    (uv * (in_preIntegrationSize - 1.0) + 0.5) / in_preIntegrationSize);
  // The segment's length differs from the table's: rescale the opacity
  // (exact for a constant segment) and keep the segment's mean colour.
  float alpha = clamp(segment.a, 0.0, 1.0);
  float length = steps * ray.stepWorld;
  float stepAlpha = 1.0 - pow(1.0 - min(alpha, 0.9999999), length / in_preIntegrationStep);
  vec3 color = alpha > 1e-6 ? segment.rgb / alpha : vec3(0.0);
  return vec4(color, stepAlpha);
}

// The fraction of a step between two points of the ray.
float rs_stepsBetween(vec3 a, vec3 b, rs_Ray ray)
{
  return length(b - a) / max(length(ray.step), 1e-20);
}

vec4 rs_classifyStep(float previous, float value, vec3 t, rs_Ray ray)
{
  if (previous < 0.0)
  {
    // The first segment runs from the entry point to the first sample.
    return rs_preIntegratedSegment(
      rs_sampleVolume(ray.entry), value, rs_stepsBetween(ray.entry, t, ray), ray);
  }
  return rs_preIntegratedSegment(previous, value, 1.0, ray);
}

vec4 rs_classifyTail(float last, vec3 t, rs_Ray ray)
{
  return rs_preIntegratedSegment(last, rs_sampleVolume(ray.exit), rs_stepsBetween(t, ray.exit, ray), ray);
}
