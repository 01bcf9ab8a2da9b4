// Classification: four dependent components (vtkVolumeProperty
// IndependentComponents off), as VTK's stock GPU ray caster draws them: the
// colour is components 0-2 themselves and the opacity is the scalar opacity
// function (component 0's) of component 3, corrected with component 3's unit
// distance. No colour function is read. Like the stock mapper, the components
// are read as their texels (8/16-bit integers over the type's maximum, floats
// as they are: in_directScale/Shift), not over their ranges, and the opacity
// is looked up at that value in a table over component 3's data range.
//RAYSTAGE::Include(parts/volume/components)
//RAYSTAGE::Include(parts/component_tables)
uniform vec4 in_directScale;
uniform vec4 in_directShift;

vec4 rs_classify(float value, vec3 t)
{
  vec4 c = rs_sampleComponents(t) * in_directScale + in_directShift;
  return vec4(clamp(c.rgb, 0.0, 1.0), rs_componentTable(3, c.a).a);
}

vec4 rs_classifyStep(float previous, float value, vec3 t, rs_Ray ray)
{
  vec4 c = rs_classify(value, t);
  return vec4(c.rgb, min(1.0, rs_componentStepOpacity(c.a, 3, ray) * rs_gradientOpacity(t)));
}

vec4 rs_classifyTail(float last, vec3 t, rs_Ray ray)
{
  return vec4(0.0); // the last sample stands for its whole step
}
