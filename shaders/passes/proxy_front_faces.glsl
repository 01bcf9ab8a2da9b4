//VTK::System::Dec
//VTK::Output::Dec
// Stage capture (vtkRaystageMapper::CaptureStages, the proxy geometry stage):
// the proxy's nearest front face of each pixel (depth test LESS, back faces
// dropped), before the entry pass's near-plane cap and the scene-depth test.
// Output: rgb = texture coordinate, a = 1 where a front face covers the pixel.
in vec3 textureCoordVS;

void main()
{
  if (!gl_FrontFacing)
  {
    discard;
  }
  gl_FragData[0] = vec4(textureCoordVS, 1.0);
}
