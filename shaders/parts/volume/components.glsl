// Volume, every component: a multi-component volume (2 to 4 components drawn
// together: dependent RGBA, luminance-alpha, independent components) is one
// RG / RGB / RGBA texture (vtkRaystageVolumeUpload::ALL_COMPONENTS), and each
// channel is normalised over its component's own finite range:
// texel * in_componentsScale + in_componentsShift. rs_sampleVolume
// (parts/volume/single) reads channel 0: the value gradients are taken of, as the
// stock mapper lights dependent components by component 0. Not bricked.
uniform vec4 in_componentsScale;
uniform vec4 in_componentsShift;

vec4 rs_sampleComponents(vec3 t)
{
  rs_countTextureSample();
  vec4 texel = texture(in_volume, (t * (in_volumeDimensions - 1.0) + 0.5) / in_volumeDimensions);
  return texel * in_componentsScale + in_componentsShift;
}
