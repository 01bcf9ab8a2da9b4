// Gradient opacity: the volume property's gradient opacity functions
// (vtkVolumeProperty::GetGradientOpacity, vtkRaystageGradientOpacityTable), as
// VTK's stock GPU ray caster reads them (vtkVolumeShaderComposer.h,
// ComputeGradientDeclaration and ComputeLightingDeclaration): a step's opacity,
// already corrected for the step length, is multiplied by the function at the
// gradient magnitude. That magnitude is stock's: central differences one stock
// cell step either side (n / (n - 1) voxels, in_gradientOpacityCellStep, in t),
// in data units, each axis divided by twice its spacing over the mean spacing;
// the function is read over [0, a quarter of the data range], magnitudes past it
// at its end. Over the normalised value n (data range 1) that is the table
// coordinate u = |(n(t + s) - n(t - s)) * in_gradientOpacityAxes| clamped to [0, 1]
// (in_gradientOpacityAxes = 2 * mean spacing / spacing per axis).
// Row i of in_gradientOpacity holds component i's function over
// [0, a quarter of component i's range] (row 0 for one component and for dependent ones).
const bool rs_hasGradientOpacity = true;
uniform sampler2D in_gradientOpacity;
uniform float in_gradientOpacitySize;
uniform vec3 in_gradientOpacityCellStep;
uniform vec3 in_gradientOpacityAxes;

float rs_gradientOpacityRow(int row, float u)
{
  float s = (clamp(u, 0.0, 1.0) * (in_gradientOpacitySize - 1.0) + 0.5) / in_gradientOpacitySize;
  return texture(in_gradientOpacity, vec2(s, (float(row) + 0.5) / 4.0)).r;
}

// The table coordinate of the differences d (normalised values) along the three axes.
float rs_gradientOpacityCoordinate(vec3 d)
{
  return clamp(rs_length(d * in_gradientOpacityAxes), 0.0, 1.0);
}

float rs_gradientOpacity(vec3 t)
{
  vec3 dx = vec3(in_gradientOpacityCellStep.x, 0.0, 0.0);
  vec3 dy = vec3(0.0, in_gradientOpacityCellStep.y, 0.0);
  vec3 dz = vec3(0.0, 0.0, in_gradientOpacityCellStep.z);
  vec3 d = vec3(rs_sampleVolume(t + dx) - rs_sampleVolume(t - dx),
                rs_sampleVolume(t + dy) - rs_sampleVolume(t - dy),
                rs_sampleVolume(t + dz) - rs_sampleVolume(t - dz));
  return rs_gradientOpacityRow(0, rs_gradientOpacityCoordinate(d));
}
