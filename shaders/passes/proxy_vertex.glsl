//VTK::System::Dec
// Proxy geometry pass (entry and exit points): the vertex position *is* the
// texture coordinate of the volume; in_textureToClip takes it to clip space.
// Working in texture space keeps the ray set-up independent of world coordinates.
in vec3 textureCoordIn;
uniform mat4 in_textureToClip;
out vec3 textureCoordVS;

void main()
{
  textureCoordVS = textureCoordIn;
  gl_Position = in_textureToClip * vec4(textureCoordIn, 1.0);
}
