// Shading: Phong (ambient + diffuse + specular of the reflected light direction).
//RAYSTAGE::Include(parts/lighting)
float rs_specularTerm(vec3 n, vec3 toLight, vec3 toViewer)
{
  return pow(max(dot(reflect(-toLight, n), toViewer), 0.0), in_specularPower);
}
