// Depth: none (the default). The volume leaves the depth buffer as it found it;
// the marks the skeleton and the compositing modules make cost nothing.
void rs_depthAt(vec3 t) {}
void rs_depthAtOpacity(float alpha, vec3 t) {}
void rs_depthStep(float before, float after, vec3 t, rs_Ray ray) {}
void rs_writeDepth(ivec2 pixel) {}
