// Entry/exit: computed, for a convex cut of the volume's box (vtkRaystageBoxEntryExit).
// The pixel's line of sight from the near to the far plane, in texture space,
// is cut by the box [in_boxMin, in_boxMax] (slab test; [0,1]^3 or the cropping
// sub-volume) and by in_cutPlaneCount half-spaces dot(n, p) + d >= 0 (the tight
// hull of the visible blocks). A camera inside starts the ray on the near
// plane; opaque scene geometry (in_sceneDepth, the depth buffer before the
// volume) shortens the ray or hides it. No extra render passes.
//RAYSTAGE::Include(parts/unproject)
uniform sampler2D in_sceneDepth;
uniform vec3 in_boxMin;
uniform vec3 in_boxMax;
uniform int in_cutPlaneCount;
uniform vec4 in_cutPlanes[32]; // vtkRaystageBoxEntryExit::MaximumCutPlanes

// Narrows [sIn, sOut] of nearPoint + s * span to the half-spaces.
void rs_cutByPlanes(vec3 nearPoint, vec3 span, inout float sIn, inout float sOut)
{
  for (int i = 0; i < in_cutPlaneCount; ++i)
  {
    float inside = dot(in_cutPlanes[i].xyz, nearPoint) + in_cutPlanes[i].w;
    float rate = dot(in_cutPlanes[i].xyz, span);
    if (rate > 0.0)
    {
      sIn = max(sIn, -inside / rate);
    }
    else if (rate < 0.0)
    {
      sOut = min(sOut, -inside / rate);
    }
    else if (inside < 0.0)
    {
      sOut = -1.0; // parallel and outside
    }
  }
}

bool rs_entryExit(ivec2 pixel, out vec3 entry, out vec3 exit)
{
  vec2 centre = vec2(pixel) + 0.5;
  vec3 nearPoint = rs_unproject(centre, 0.0);
  vec3 span = rs_unproject(centre, 1.0) - nearPoint;
  vec3 safeSpan = mix(span, vec3(1e-20), lessThan(abs(span), vec3(1e-20)));
  vec3 s0 = (in_boxMin - nearPoint) / safeSpan;
  vec3 s1 = (in_boxMax - nearPoint) / safeSpan;
  vec3 sNear = min(s0, s1), sFar = max(s0, s1);
  float sIn = max(0.0, max(sNear.x, max(sNear.y, sNear.z)));
  float sOut = min(1.0, min(sFar.x, min(sFar.y, sFar.z)));
  rs_cutByPlanes(nearPoint, span, sIn, sOut);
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
