// Gradient: backward differences, one voxel along each axis:
// df/dt_i = (f(t) - f(t - h e_i)) / h, h = one voxel in texture space.
vec3 rs_gradient(vec3 t)
{
  vec3 h = 1.0 / (in_volumeDimensions - 1.0);
  float f = rs_sampleVolume(t);
  vec3 g = vec3(f - rs_sampleVolume(t - vec3(h.x, 0.0, 0.0)),
                f - rs_sampleVolume(t - vec3(0.0, h.y, 0.0)),
                f - rs_sampleVolume(t - vec3(0.0, 0.0, h.z))) / h;
  return in_gradientToWorld * g;
}
