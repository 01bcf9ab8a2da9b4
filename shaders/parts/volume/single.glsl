// Volume: one 3D texture holds the whole volume (vtkRaystageVolumeTexture,
// when every axis fits GL_MAX_3D_TEXTURE_SIZE and the volume fits the
// mapper's MaximumTextureMemory). Texture coordinate 0 and 1 are the first
// and last point centres; clamp-to-edge holds positions outside [0,1].
float rs_sampleVolume(vec3 t)
{
  rs_countTextureSample();
  float texel =
    texture(in_volume, (t * (in_volumeDimensions - 1.0) + 0.5) / in_volumeDimensions).r;
  return texel * in_volumeScale + in_volumeShift;
}
