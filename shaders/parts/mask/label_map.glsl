// Mask: label map (SetMaskTypeToLabelMap), as VTK's stock GPU ray caster reads it:
// where the mask's label (its value at the nearest point, rounded) is 0, or the
// mask blend factor is 0, the step is classified as without a mask; elsewhere
// label l's functions (vtkVolumeProperty::SetLabelColor / SetLabelScalarOpacity,
// component 0's where a label has none; labels past the largest one the property
// names take its row) give the colour and the opacity of the step, the opacity as
// it is (per sample, not corrected for the step length: stock's), mixed with the
// unmasked step as (1 - b) * unmasked + b * label for the blend factor b < 1.
// in_labelTable: a row per label 0..in_labelRows - 1 over the data range
// (vtkRaystageMaskTextures).
uniform sampler3D in_mask;
uniform vec3 in_maskDimensions;
uniform sampler2D in_labelTable;
uniform float in_labelRows;
uniform float in_labelTableSize;
uniform float in_maskBlendFactor;

float rs_maskValue(vec3 t)
{
  return texture(in_mask, (t * (in_maskDimensions - 1.0) + 0.5) / in_maskDimensions).r;
}

bool rs_masked(vec3 t)
{
  return false;
}

vec4 rs_maskStep(vec4 c, float value, vec3 t)
{
  float label = floor(rs_maskValue(t) + 0.5);
  if (in_maskBlendFactor == 0.0 || label <= 0.0)
  {
    return c;
  }
  float row = min(label, in_labelRows - 1.0);
  float s = (clamp(value, 0.0, 1.0) * (in_labelTableSize - 1.0) + 0.5) / in_labelTableSize;
  vec4 l = texture(in_labelTable, vec2(s, (row + 0.5) / in_labelRows));
  return in_maskBlendFactor < 1.0 ? mix(c, l, in_maskBlendFactor) : l;
}
