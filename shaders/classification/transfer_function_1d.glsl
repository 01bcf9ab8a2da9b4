// Classification: 1D transfer function (colour and scalar opacity of the value).
// The table holds in_tableSize RGBA entries spanning the transfer function's range;
// u = value * in_valueToTable.x + in_valueToTable.y maps a normalised volume
// value to [0,1] over that range (values outside take the end entries).
uniform sampler2D in_transferFunction1D;
uniform vec2 in_valueToTable;
uniform float in_tableSize;

vec4 rs_classify(float value, vec3 t)
{
  float u = clamp(value * in_valueToTable.x + in_valueToTable.y, 0.0, 1.0);
  return texture(in_transferFunction1D, vec2((u * (in_tableSize - 1.0) + 0.5) / in_tableSize, 0.5));
}

vec4 rs_classifyStep(float previous, float value, vec3 t, rs_Ray ray)
{
  vec4 c = rs_classify(value, t);
  return rs_maskStep(vec4(c.rgb, min(1.0, rs_stepOpacity(c.a, ray) * rs_gradientOpacity(t))), value, t);
}

vec4 rs_classifyTail(float last, vec3 t, rs_Ray ray)
{
  return vec4(0.0); // the last sample stands for its whole step
}
