// Classification: two dependent components (vtkVolumeProperty
// IndependentComponents off; VTK's "luminance-alpha"), as VTK's stock GPU ray
// caster draws them: the colour function of component 0 and the scalar
// opacity function of component 1 (both the property's component-0
// functions), the opacity corrected with component 1's unit distance.
//RAYSTAGE::Include(parts/volume/components)
//RAYSTAGE::Include(parts/component_tables)

vec4 rs_classify(float value, vec3 t)
{
  vec4 c = rs_sampleComponents(t);
  return vec4(rs_componentTable(0, c.r).rgb, rs_componentTable(1, c.g).a);
}

vec4 rs_classifyStep(float previous, float value, vec3 t, rs_Ray ray)
{
  vec4 c = rs_classify(value, t);
  return vec4(c.rgb, min(1.0, rs_componentStepOpacity(c.a, 1, ray) * rs_gradientOpacity(t)));
}

vec4 rs_classifyTail(float last, vec3 t, rs_Ray ray)
{
  return vec4(0.0); // the last sample stands for its whole step
}
