// Entry/exit: read from the textures the rasterising stage drew from the proxy
// geometry (vtkRaystageEntryExitPoints): rgb = texture coordinate, a = 1 where
// the pixel has a ray.
uniform sampler2D in_entryPoints;
uniform sampler2D in_exitPoints;

bool rs_entryExit(ivec2 pixel, out vec3 entry, out vec3 exit)
{
  vec4 e = texelFetch(in_entryPoints, pixel, 0);
  vec4 x = texelFetch(in_exitPoints, pixel, 0);
  entry = e.xyz;
  exit = x.xyz;
  return e.a >= 0.5 && x.a >= 0.5;
}
