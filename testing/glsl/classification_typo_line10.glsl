// A user's classification: the 1D transfer function, with a typo on line 10.
uniform sampler2D in_transferFunction1D;
uniform vec2 in_valueToTable;
uniform float in_tableSize;

vec4 rs_classify(float value, vec3 t)
{
  float u = clamp(value * in_valueToTable.x + in_valueToTable.y, 0.0, 1.0);
  float s = (u * (in_tableSize - 1.0) + 0.5) / in_tableSize;
  return textur(in_transferFunction1D, vec2(s, 0.5));
}

vec4 rs_classifyStep(float previous, float value, vec3 t, rs_Ray ray)
{
  vec4 c = rs_classify(value, t);
  return vec4(c.rgb, rs_stepOpacity(c.a, ray));
}

vec4 rs_classifyTail(float last, vec3 t, rs_Ray ray)
{
  return vec4(0.0);
}
