// Gradient: central differences, one voxel either side along each axis:
// df/dt_i = (f(t + h e_i) - f(t - h e_i)) / 2h, h = one voxel in texture space.
vec3 rs_gradient(vec3 t)
{
  vec3 h = 1.0 / (in_volumeDimensions - 1.0);
  vec3 dx = vec3(h.x, 0.0, 0.0);
  vec3 dy = vec3(0.0, h.y, 0.0);
  vec3 dz = vec3(0.0, 0.0, h.z);
  vec3 g = vec3(rs_sampleVolume(t + dx) - rs_sampleVolume(t - dx),
                rs_sampleVolume(t + dy) - rs_sampleVolume(t - dy),
                rs_sampleVolume(t + dz) - rs_sampleVolume(t - dz)) / (2.0 * h);
  return in_gradientToWorld * g;
}
