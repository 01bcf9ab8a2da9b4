// Entry/exit: computed, for the plain box of the volume (vtkRaystageBoxEntryExit).
// The pixel's line of sight from the near to the far plane, in texture space,
// is cut by the box [0,1]^3 (slab test). A camera inside the box starts the ray
// on the near plane; opaque scene geometry (in_sceneDepth, the depth buffer
// before the volume) shortens the ray or hides it. No extra render passes.
//RAYSTAGE::Include(unproject)
uniform sampler2D in_sceneDepth;

bool rs_entryExit(ivec2 pixel, out vec3 entry, out vec3 exit)
{
  vec2 centre = vec2(pixel) + 0.5;
  vec3 nearPoint = rs_unproject(centre, 0.0);
  vec3 span = rs_unproject(centre, 1.0) - nearPoint;
  vec3 safeSpan = mix(span, vec3(1e-20), lessThan(abs(span), vec3(1e-20)));
  vec3 s0 = (vec3(0.0) - nearPoint) / safeSpan;
  vec3 s1 = (vec3(1.0) - nearPoint) / safeSpan;
  vec3 sNear = min(s0, s1), sFar = max(s0, s1);
  float sIn = max(0.0, max(sNear.x, max(sNear.y, sNear.z)));
  float sOut = min(1.0, min(sFar.x, min(sFar.y, sFar.z)));
  float sceneDepth = texelFetch(in_sceneDepth, pixel, 0).r;
  if (sceneDepth < 1.0)
  {
    vec3 scenePoint = rs_unproject(centre, sceneDepth);
    sOut = min(sOut, dot(scenePoint - nearPoint, span) / max(dot(span, span), 1e-30));
  }
  entry = clamp(nearPoint + sIn * span, 0.0, 1.0);
  exit = clamp(nearPoint + sOut * span, 0.0, 1.0);
  return sOut > sIn;
}
