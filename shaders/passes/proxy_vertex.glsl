//VTK::System::Dec
// Proxy geometry pass (entry and exit points, stage capture): each corner is
// drawn at its position and carries its texture coordinate. The position is
// given in the volume's texture space (the texture coordinate the undeformed
// volume has there: vtkRaystageProxyGeometry::GetTriangleCorners), so
// in_textureToClip takes it to clip space; for the box of the volume, cut or
// not, position and texture coordinate are the same numbers. A proxy whose
// points were moved draws its texture coordinates elsewhere: the volume is
// drawn moved (translated, scaled, bent), its texture coordinates interpolated
// across each triangle (perspective-correct). Working in texture space keeps the
// ray set-up independent of world coordinates.
in vec3 positionIn;
in vec3 textureCoordIn;
uniform mat4 in_textureToClip;
out vec3 textureCoordVS;

void main()
{
  textureCoordVS = textureCoordIn;
  gl_Position = in_textureToClip * vec4(positionIn, 1.0);
}
