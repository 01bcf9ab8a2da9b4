// Gradient opacity: none (the volume property has no gradient opacity function,
// or every one it has is disabled). The classifications multiply their step
// opacities by these factors; here they are 1 and compile away. The uniforms
// are declared (unused) so that parts/gradient_opacity/components compiles
// with either file.
const bool rs_hasGradientOpacity = false;
uniform vec3 in_gradientOpacityCellStep;
uniform vec3 in_gradientOpacityAxes;

// Row `row`'s gradient opacity at table coordinate u in [0, 1].
float rs_gradientOpacityRow(int row, float u)
{
  return 1.0;
}

// The gradient opacity factor of component 0 at texture position t.
float rs_gradientOpacity(vec3 t)
{
  return 1.0;
}
