// The colour and opacity functions of a multi-component volume, one RGBA row
// per component (vtkRaystageComponentTables): row i is component i's pair
// with independent components, component 0's pair in every row otherwise.
// A normalised component value n reads row i at
// u = n * in_componentToTable[i].x + in_componentToTable[i].y.
uniform sampler2D in_componentTables;
uniform vec2 in_componentToTable[4];
uniform float in_componentTableSize;
uniform vec4 in_componentUnitDistance; // the property's per component (stock corrects by it)
uniform vec4 in_componentWeight;
uniform int in_numberOfComponents;

// Colour and opacity per unit distance of row i at normalised value n.
vec4 rs_componentTable(int i, float n)
{
  // The stock mapper's tables span the component's data range: values past it take its ends.
  float u = clamp(clamp(n, 0.0, 1.0) * in_componentToTable[i].x + in_componentToTable[i].y, 0.0, 1.0);
  float s = (u * (in_componentTableSize - 1.0) + 0.5) / in_componentTableSize;
  return texture(in_componentTables, vec2(s, (float(i) + 0.5) / 4.0));
}

// The opacity of one step for component i's opacity a per its unit distance.
float rs_componentStepOpacity(float a, int i, rs_Ray ray)
{
  return 1.0 - pow(1.0 - clamp(a, 0.0, 1.0), ray.stepWorld * rs_stepWeight / in_componentUnitDistance[i]);
}
