// Shading: Lambert (ambient + diffuse, no highlight).
//RAYSTAGE::Include(parts/lighting)
float rs_specularTerm(vec3 n, vec3 toLight, vec3 toViewer)
{
  return 0.0;
}
