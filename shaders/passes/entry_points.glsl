//VTK::System::Dec
//VTK::Output::Dec
// Entry points: the nearest proxy fragment of each pixel (depth test LESS).
// - a front face: its texture coordinate, unless opaque scene geometry hides it
//   (then the pixel has no ray: alpha 0);
// - a back face: the camera is inside the (convex) proxy, so the ray starts on
//   the near plane: the near-plane cap. Where the near-plane point is outside
//   the box (a back face rasterised at a silhouette pixel that no front face
//   covers), there is no ray.
// The near-plane point is found in position space (rs_unproject) and taken to
// its texture coordinate by in_positionToTexture: the identity for an undeformed
// proxy, the exact inverse of a moved one that is affine (translated, scaled,
// rotated), and for a bent one the least-squares affine fit of its corners (an
// approximation: there the cap is only as right as that fit).
// Output: rgb = texture coordinate, a = 1 where a ray starts.
in vec3 textureCoordVS;
uniform sampler2D in_sceneDepth;
uniform vec2 in_viewportSize;
uniform mat4 in_positionToTexture;

//RAYSTAGE::Include(parts/unproject)

void main()
{
  float sceneDepth = texelFetch(in_sceneDepth, ivec2(gl_FragCoord.xy), 0).r;
  if (gl_FrontFacing)
  {
    gl_FragData[0] = gl_FragCoord.z <= sceneDepth ? vec4(textureCoordVS, 1.0) : vec4(0.0);
  }
  else
  {
    vec3 nearPoint = (in_positionToTexture * vec4(rs_unproject(gl_FragCoord.xy, 0.0), 1.0)).xyz;
    const float slack = 1e-4; // texture-space tolerance for rounding of the near plane
    bool inside = all(greaterThanEqual(nearPoint, vec3(-slack))) &&
      all(lessThanEqual(nearPoint, vec3(1.0 + slack)));
    gl_FragData[0] = inside ? vec4(clamp(nearPoint, 0.0, 1.0), 1.0) : vec4(0.0);
  }
}
