// Mask: binary (vtkGPUVolumeRayCastMapper::SetMaskInput, SetMaskTypeToBinary), as
// VTK's stock GPU ray caster reads it: the mask image's point scalars on the
// volume's lattice (same texture coordinates), nearest point; a sample whose mask
// value is 0 or less is not composited (vtkRaystageMaskTextures).
uniform sampler3D in_mask;
uniform vec3 in_maskDimensions;

float rs_maskValue(vec3 t)
{
  return texture(in_mask, (t * (in_maskDimensions - 1.0) + 0.5) / in_maskDimensions).r;
}

bool rs_masked(vec3 t)
{
  return rs_maskValue(t) <= 0.0;
}

vec4 rs_maskStep(vec4 c, float value, vec3 t)
{
  return c;
}
