// Lighting shared by the shading modules (included, not a choice of its own).
// Directional lights in world space; two-sided: the normal is turned towards
// the viewer, since a volume's gradient has no inside or outside. rs_shade adds
// ambient, diffuse and the specular term that the including module defines.
uniform int in_numLights;
uniform vec3 in_lightDirection[8]; // world, unit, towards the light
uniform vec3 in_lightColor[8];     // diffuse colour times intensity
uniform float in_ambient;
uniform float in_diffuse;
uniform float in_specular;
uniform float in_specularPower;

// Defined by the including module: the highlight of one light (0 for none).
float rs_specularTerm(vec3 n, vec3 toLight, vec3 toViewer);

// The unit normal facing the viewer, or false where the gradient vanishes
// (homogeneous regions have no surface to light: they stay unshaded):
// below 1e-8 of in_gradientToWorld's scale (about the data range over the
// volume's size), so that spacings of 1e30 or 1e-30 light as spacing 1 does.
bool rs_viewerNormal(vec3 t, rs_Ray ray, out vec3 normal)
{
  vec3 g = rs_gradient(t);
  float magnitude = rs_length(g);
  float scale = rs_length(in_gradientToWorld[0]) + rs_length(in_gradientToWorld[1]) +
    rs_length(in_gradientToWorld[2]);
  if (!(magnitude >= 1e-8 * scale) || magnitude == 0.0)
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
      specular += in_specular * rs_specularTerm(n, l, toViewer) * in_lightColor[i];
    }
  }
  return color * diffuse + specular;
}
