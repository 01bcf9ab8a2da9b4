// Volume: bricks in an atlas (vtkRaystageVolumeTexture with more than one
// brick, raystage::BrickLayout). Brick b along an axis holds the points
// [b * S, min((b + 1) * S, n - 1)]: neighbours share one point layer, so the
// eight points a trilinear sample at voxel position p interpolates all lie in
// the brick min(floor(p / S), bricks - 1), and the value equals the one
// texture's. The page table has one texel per brick: the brick's texel offset
// in the atlas (w < 0), or, for a brick that is not resident (no visible block
// within two points of it), the constant it reads as (w >= 0; a value of its
// own range, invisible under the classification it was left out for).
// Only where values are read from changes: the ray's samples stay where they are.
uniform sampler3D in_pageTable;        // RGBA32F, one texel per brick, read with texelFetch
uniform vec3 in_brickGridDimensions;   // bricks per axis
uniform vec3 in_brickSize;             // cells per brick and axis (S)
uniform vec3 in_atlasDimensions;       // texels per axis of the atlas (in_volume)

float rs_sampleVolume(vec3 t)
{
  rs_countTextureSample();
  vec3 p = clamp(t, 0.0, 1.0) * (in_volumeDimensions - 1.0);
  ivec3 brick = min(ivec3(floor(p / in_brickSize)), ivec3(in_brickGridDimensions) - 1);
  vec4 page = texelFetch(in_pageTable, brick, 0);
  if (page.w >= 0.0)
  {
    return page.w; // already normalised
  }
  vec3 local = p - vec3(brick) * in_brickSize;
  float texel = texture(in_volume, (page.xyz + local + 0.5) / in_atlasDimensions).r;
  return texel * in_volumeScale + in_volumeShift;
}
