// Classification: independent components (vtkVolumeProperty
// IndependentComponents on, 2 to 4 components, no vector mode), as VTK's
// stock GPU ray caster mixes them: component i gives colour c_i and step
// opacity a_i through its own functions and unit distance; the step's
// premultiplied colour is sum(c_i a_i w_i) and its opacity
// sum(a_i^2) / sum(a_i w_i) over the components of weight w_i > 0
// (in_componentWeight, the property's component weights).
//RAYSTAGE::Include(parts/volume/components)
//RAYSTAGE::Include(parts/component_tables)
//RAYSTAGE::Include(parts/gradient_opacity/components)

// The mix of the components' colours and opacities a (per step or per unit distance);
// per step, each component's opacity times its gradient opacity factor g.
vec4 rs_mixComponents(vec4 n, vec4 g, bool perStep, rs_Ray ray)
{
  vec3 premultiplied = vec3(0.0);
  float weighted = 0.0;
  float squares = 0.0;
  for (int i = 0; i < in_numberOfComponents; ++i)
  {
    vec4 e = rs_componentTable(i, n[i]);
    float a = perStep ? min(1.0, rs_componentStepOpacity(e.a, i, ray) * g[i]) : e.a;
    float w = in_componentWeight[i];
    weighted += a * w;
    if (w > 0.0)
    {
      premultiplied += e.rgb * a * w;
      squares += a * a;
    }
  }
  float alpha = weighted > 0.0 ? squares / weighted : 0.0;
  return alpha > 0.0 ? vec4(premultiplied / alpha, alpha) : vec4(0.0);
}

vec4 rs_classify(float value, vec3 t)
{
  rs_Ray none;
  return rs_mixComponents(rs_sampleComponents(t), vec4(1.0), false, none);
}

vec4 rs_classifyStep(float previous, float value, vec3 t, rs_Ray ray)
{
  return rs_mixComponents(rs_sampleComponents(t), rs_componentGradientOpacities(t), true, ray);
}

vec4 rs_classifyTail(float last, vec3 t, rs_Ray ray)
{
  return vec4(0.0); // the last sample stands for its whole step
}
