//VTK::System::Dec
//VTK::Output::Dec
// Exit points: the farthest proxy fragment of each pixel (depth test GREATER).
// Opaque scene geometry in front of it shortens the ray: the exit becomes the
// texture-space point of the scene depth, so the volume mixes with surfaces
// (the scene point's position through in_positionToTexture, as the entry pass's
// near-plane cap: exact for undeformed and affine proxies, the affine fit for bent ones).
// Output: rgb = texture coordinate, a = 1.
in vec3 textureCoordVS;
uniform sampler2D in_sceneDepth;
uniform vec2 in_viewportSize;
uniform mat4 in_positionToTexture;

//RAYSTAGE::Include(parts/unproject)

void main()
{
  float sceneDepth = texelFetch(in_sceneDepth, ivec2(gl_FragCoord.xy), 0).r;
  vec3 exitPoint = textureCoordVS;
  if (gl_FragCoord.z > sceneDepth)
  {
    vec3 scenePoint = rs_unproject(gl_FragCoord.xy, sceneDepth);
    exitPoint = clamp((in_positionToTexture * vec4(scenePoint, 1.0)).xyz, 0.0, 1.0);
  }
  gl_FragData[0] = vec4(exitPoint, 1.0);
}
