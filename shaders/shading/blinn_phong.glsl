// Shading: Blinn-Phong (specular of the half vector between light and viewer).
//RAYSTAGE::Include(parts/lighting)
float rs_specularTerm(vec3 n, vec3 toLight, vec3 toViewer)
{
  return pow(max(dot(n, normalize(toLight + toViewer)), 0.0), in_specularPower);
}
