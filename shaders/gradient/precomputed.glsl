// Gradient: precomputed by the RaystageGradient stage (a 3-component point
// array, world space, data units per world length), read with trilinear
// interpolation. in_precomputedToWorld takes the data-space vector through the
// volume prop's own transform (identity for an untransformed volume).
uniform sampler3D in_gradientVolume;
uniform mat3 in_precomputedToWorld;

vec3 rs_gradient(vec3 t)
{
  vec3 coord = (t * (in_volumeDimensions - 1.0) + 0.5) / in_volumeDimensions;
  return in_precomputedToWorld * texture(in_gradientVolume, coord).xyz;
}
