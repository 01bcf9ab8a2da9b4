// Classification: 2D transfer function over (value, gradient magnitude), the
// RGBA image of vtkVolumeProperty::GetTransferFunction2D() (ParaView's
// TransferFunction2D), looked up as vtkOpenGLGPUVolumeRayCastMapper does: the
// whole image (resampled to the stock texture size) spans [0, 1] on both axes,
// the value normalised over the data range and VTK's normalised gradient
// magnitude (|grad f| times the mean voxel size over a quarter of the data
// range); the image's origin and spacing are not read. |grad f| is stock's:
// its central difference spans n / (n - 1) voxels each way and is divided by
// two voxels, so along each index axis it reads n / (n - 1) times the
// one-voxel difference; in_gradientTo2DAxes applies that to rs_gradient
// (vtkRaystageModuleUniforms::StockLookupGradient). in_valueTo2D maps the
// normalised value and in_gradientTo2D the gradient magnitude (data units per
// world length) to texture coordinates.
uniform sampler2D in_transferFunction2D;
uniform vec2 in_valueTo2D;
uniform vec2 in_gradientTo2D;
uniform mat3 in_gradientTo2DAxes;

vec4 rs_classify(float value, vec3 t)
{
  float x = value * in_valueTo2D.x + in_valueTo2D.y;
  float y = rs_length(in_gradientTo2DAxes * rs_gradient(t)) * in_gradientTo2D.x + in_gradientTo2D.y;
  return texture(in_transferFunction2D, clamp(vec2(x, y), 0.0, 1.0));
}

vec4 rs_classifyStep(float previous, float value, vec3 t, rs_Ray ray)
{
  vec4 c = rs_classify(value, t);
  return vec4(c.rgb, rs_stepOpacity(c.a, ray));
}

vec4 rs_classifyTail(float last, vec3 t, rs_Ray ray)
{
  return vec4(0.0); // the last sample stands for its whole step
}
