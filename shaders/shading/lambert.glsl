// Shading: Lambert (ambient + diffuse).
//RAYSTAGE::Include(shading/lighting)
vec3 rs_shade(vec3 color, vec3 t, rs_Ray ray)
{
  vec3 n;
  if (!rs_viewerNormal(t, ray, n))
  {
    return color;
  }
  vec3 lit = vec3(in_ambient);
  for (int i = 0; i < in_numLights; ++i)
  {
    lit += in_diffuse * max(dot(n, in_lightDirection[i]), 0.0) * in_lightColor[i];
  }
  return color * lit;
}
