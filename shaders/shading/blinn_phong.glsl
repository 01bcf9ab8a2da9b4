// Shading: Blinn-Phong (specular of the half vector between light and viewer).
//RAYSTAGE::Include(shading/lighting)
vec3 rs_shade(vec3 color, vec3 t, rs_Ray ray)
{
  vec3 n;
  if (!rs_viewerNormal(t, ray, n))
  {
    return color;
  }
  vec3 toViewer = -ray.viewDirWorld;
  vec3 diffuse = vec3(in_ambient);
  vec3 specular = vec3(0.0);
  for (int i = 0; i < in_numLights; ++i)
  {
    vec3 l = in_lightDirection[i];
    float nDotL = dot(n, l);
    if (nDotL > 0.0)
    {
      diffuse += in_diffuse * nDotL * in_lightColor[i];
      vec3 h = normalize(l + toViewer);
      specular += in_specular * pow(max(dot(n, h), 0.0), in_specularPower) * in_lightColor[i];
    }
  }
  return color * diffuse + specular;
}
