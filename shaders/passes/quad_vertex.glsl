//VTK::System::Dec
// The ray-traversal pass: one quad over the viewport. texCoord runs over
// [0,1]^2 across it; the fragment shader turns it into the pixel.
in vec2 vertexNDC;
out vec2 texCoord;

void main()
{
  texCoord = vertexNDC * 0.5 + 0.5;
  gl_Position = vec4(vertexNDC, 0.0, 1.0);
}
