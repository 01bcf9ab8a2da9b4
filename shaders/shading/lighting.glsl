// Lighting shared by the shading modules (included, not a choice of its own).
// Directional lights in world space; two-sided: the normal is turned towards
// the viewer, since a volume's gradient has no inside or outside.
uniform int in_numLights;
uniform vec3 in_lightDirection[8]; // world, unit, towards the light
uniform vec3 in_lightColor[8];     // diffuse colour times intensity
uniform float in_ambient;
uniform float in_diffuse;
uniform float in_specular;
uniform float in_specularPower;

// The unit normal facing the viewer, or false where the gradient vanishes
// (homogeneous regions have no surface to light: they stay unshaded).
bool rs_viewerNormal(vec3 t, rs_Ray ray, out vec3 normal)
{
  vec3 g = rs_gradient(t);
  float magnitude = length(g);
  if (magnitude < 1e-8)
  {
    return false;
  }
  // The gradient points to higher values; the surface normal faces the viewer.
  normal = g / magnitude;
  if (dot(normal, ray.viewDirWorld) > 0.0)
  {
    normal = -normal;
  }
  return true;
}
