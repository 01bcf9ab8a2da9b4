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

vec4 rs_classifyStep(float previous, float value, vec3 t, rs_Ray ray)
{
  vec2 uv = vec2(rs_tableCoordinate(previous), rs_tableCoordinate(value));
  vec4 segment = texture(in_preIntegration,
    (uv * (in_preIntegrationSize - 1.0) + 0.5) / in_preIntegrationSize);
  // The ray's step differs slightly from the table's: rescale the opacity
  // (exact for a constant segment) and keep the segment's mean colour.
  float alpha = clamp(segment.a, 0.0, 1.0);
  float stepAlpha = 1.0 - pow(1.0 - min(alpha, 0.9999999), ray.stepWorld / in_preIntegrationStep);
  vec3 color = alpha > 1e-6 ? segment.rgb / alpha : vec3(0.0);
  return vec4(color, stepAlpha);
}
