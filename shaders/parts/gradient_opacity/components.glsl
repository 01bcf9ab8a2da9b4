// Gradient opacity of independent components (included after parts/volume/components),
// as VTK's stock GPU ray caster applies it (ComputeLightingDeclaration): component i's
// step opacity is multiplied by every component's gradient opacity function j at
// component i's gradient magnitude (the product over j of row j at u_i; its component
// weights are not multiplied in, see vtkRaystageGradientOpacityTable). Without a
// gradient opacity (parts/gradient_opacity/none) every factor is 1 and nothing is read.
vec4 rs_componentGradientOpacities(vec3 t)
{
  if (!rs_hasGradientOpacity)
  {
    return vec4(1.0);
  }
  vec3 s = in_gradientOpacityCellStep;
  vec4 dx = rs_sampleComponents(t + vec3(s.x, 0.0, 0.0)) - rs_sampleComponents(t - vec3(s.x, 0.0, 0.0));
  vec4 dy = rs_sampleComponents(t + vec3(0.0, s.y, 0.0)) - rs_sampleComponents(t - vec3(0.0, s.y, 0.0));
  vec4 dz = rs_sampleComponents(t + vec3(0.0, 0.0, s.z)) - rs_sampleComponents(t - vec3(0.0, 0.0, s.z));
  vec4 factors = vec4(1.0);
  for (int i = 0; i < in_numberOfComponents; ++i)
  {
    float u = clamp(rs_length(vec3(dx[i], dy[i], dz[i]) * in_gradientOpacityAxes), 0.0, 1.0);
    for (int j = 0; j < in_numberOfComponents; ++j)
    {
      factors[i] *= rs_gradientOpacityRow(j, u);
    }
  }
  return factors;
}
