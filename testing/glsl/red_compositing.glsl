// Test override of the Compositing slot: red wherever a ray runs.
void rs_compositeBegin(inout vec4 acc) { acc = vec4(0.0); }
bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray) { return false; }
vec4 rs_compositeEnd(vec4 acc, rs_Ray ray) { return vec4(1.0, 0.0, 0.0, 1.0); }
