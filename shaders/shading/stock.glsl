// Shading: VTK's stock lighting model, as VTK 9.2's vtkOpenGLGPUVolumeRayCastMapper
// computes it (vtkVolumeShaderComposer.h: ComputeGradientDeclaration,
// ComputeLightingDeclaration, ComputeColorDeclaration; the uniforms of its
// SetLightingShaderParameters are set by vtkRaystageStockLighting). Chosen
// when the volume property's Shade is on and ShadingMode is None, for the
// compositing modes the stock mapper lights (composite and isosurface blends:
// DVR and ISO). It reads its own gradient, the stock one, not rs_gradient.
//
// Two cases, as the stock mapper's:
// - "default lighting" (in_stockDefaultLighting: the only light switched on is
//   a headlight of intensity 1): the gradient in data axes against the
//   direction from the ray's entry point to the camera, in data coordinates;
//   Ka * colour + Kd * (n.l) * diffuse * colour + Ks * (v.r)^p * specular.
// - every other set of lights (a light kit, added lights, positional lights):
//   view space, positional lights first (attenuation, spot cone and exponent),
//   then directional ones; Ka * sum(light ambient) + Kd * diffuse * colour +
//   Ks * specular (the ambient term is not multiplied by the colour).
// Two-sided lighting (the renderer's) takes |n.l|, and for positional lights
// also |r.v|. The lit colour is clamped to [0,1], as computeColor does.
uniform float in_ambient;
uniform float in_diffuse;
uniform float in_specular;
uniform float in_specularPower;
uniform bool in_stockDefaultLighting;
uniform bool in_twoSidedLighting;
uniform int in_stockNumLights;           // switched on, positional ones first
uniform int in_stockNumPositionalLights;
uniform vec3 in_stockLightAmbient[16];   // colours times intensity
uniform vec3 in_stockLightDiffuse[16];
uniform vec3 in_stockLightSpecular[16];
uniform vec3 in_stockLightDirection[16]; // view space, unit, focal point minus position
uniform vec3 in_stockLightPosition[16];  // view space (positional lights)
uniform vec3 in_stockLightAttenuation[16];
uniform float in_stockLightConeAngle[16]; // degrees; over 90: not a spot light
uniform float in_stockLightExponent[16];
uniform vec3 in_stockCellStep;    // the stock mapper's cell step (1 / (n - 1) of its texel coordinates), in t
uniform vec3 in_stockCellSpacing; // the image's spacing
// What the stock mapper applies to its gradient as in_textureToEye: the view
// rotation, then the box's extents along the view axes ((P T)^T V, linear
// part; see vtkRaystageStockLighting). Only for a cubic box is that the true
// normal's direction; stock is matched as it is.
uniform mat3 in_stockGradientToEye;
uniform mat4 in_stockSampleToEye;  // t -> the stock mapper's texel coordinate -> view (its g_fragWorldPos)
uniform mat4 in_stockTextureToData; // t -> data coordinates (the prop's matrix undone)
uniform vec3 in_stockCameraData;    // the camera position in data coordinates

// pow(x, p) where stock takes it, 0 for x <= 0 (pow(0, 0) has no value in GLSL).
float rs_stockPow(float x, float p)
{
  return x > 0.0 ? pow(x, p) : 0.0;
}

// computeGradient: central differences one stock cell step either side, over the spacing.
vec3 rs_stockGradient(vec3 t)
{
  vec3 dx = vec3(in_stockCellStep.x, 0.0, 0.0);
  vec3 dy = vec3(0.0, in_stockCellStep.y, 0.0);
  vec3 dz = vec3(0.0, 0.0, in_stockCellStep.z);
  vec3 g1 = vec3(rs_sampleVolume(t + dx), rs_sampleVolume(t + dy), rs_sampleVolume(t + dz));
  vec3 g2 = vec3(rs_sampleVolume(t - dx), rs_sampleVolume(t - dy), rs_sampleVolume(t - dz));
  return (g1 - g2) / in_stockCellSpacing;
}

// The headlight alone. The gradient points inside, hence -l and -v.
vec3 rs_stockHeadlight(vec3 color, vec3 gradient, rs_Ray ray)
{
  vec3 normal = length(gradient) > 0.0 ? normalize(gradient) : vec3(0.0);
  vec3 vertex = (in_stockTextureToData * vec4(ray.entry, 1.0)).xyz;
  vec3 l = normalize(in_stockCameraData - vertex); // the headlight sits at the camera
  vec3 v = l;
  float nDotL = dot(normal, -l);
  vec3 r = normalize(2.0 * nDotL * normal + l);
  float vDotR = dot(r, -v);
  if (nDotL < 0.0 && in_twoSidedLighting)
  {
    nDotL = -nDotL;
  }
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  if (nDotL > 0.0)
  {
    diffuse = nDotL * in_diffuse * in_stockLightDiffuse[0] * color;
    specular = rs_stockPow(vDotR, in_specularPower) * in_specular * in_stockLightSpecular[0];
  }
  return in_ambient * color + diffuse + specular;
}

// One positional light at view-space point p with unit normal n (0: no normal).
void rs_stockPositionalLight(int i, vec3 p, vec3 n, vec3 viewDirection, inout vec3 diffuse,
  inout vec3 specular)
{
  vec3 toVertex = p - in_stockLightPosition[i];
  float distance = length(toVertex);
  toVertex = normalize(toVertex);
  vec3 k = in_stockLightAttenuation[i];
  float attenuation = 1.0 / (k.x + k.y * distance + k.z * distance * distance);
  if (in_stockLightConeAngle[i] <= 90.0) // a spot light
  {
    float coneDot = dot(toVertex, in_stockLightDirection[i]);
    attenuation = coneDot >= cos(radians(in_stockLightConeAngle[i]))
      ? attenuation * rs_stockPow(coneDot, in_stockLightExponent[i])
      : 0.0;
  }
  float nDotL = dot(n, toVertex);
  if (nDotL < 0.0 && in_twoSidedLighting)
  {
    nDotL = -nDotL;
  }
  if (nDotL > 0.0)
  {
    diffuse += max(0.0, attenuation * nDotL) * in_stockLightDiffuse[i];
    float rDotV = dot(-viewDirection, normalize(2.0 * nDotL * n - toVertex));
    if (rDotV < 0.0 && in_twoSidedLighting)
    {
      rDotV = -rDotV;
    }
    if (rDotV > 0.0)
    {
      specular += attenuation * pow(rDotV, in_specularPower) * in_stockLightSpecular[i];
    }
  }
}

// One directional light, unit normal n (0: no normal).
void rs_stockDirectionalLight(int i, vec3 n, vec3 viewDirection, inout vec3 diffuse,
  inout vec3 specular)
{
  vec3 l = in_stockLightDirection[i];
  float nDotL = dot(n, l);
  if (nDotL < 0.0 && in_twoSidedLighting)
  {
    nDotL = -nDotL;
  }
  if (nDotL > 0.0)
  {
    diffuse += nDotL * in_stockLightDiffuse[i];
    float rDotV = dot(-viewDirection, normalize(2.0 * nDotL * n - l));
    if (rDotV > 0.0)
    {
      specular += pow(rDotV, in_specularPower) * in_stockLightSpecular[i];
    }
  }
}

// Every other set of lights, in view space.
vec3 rs_stockLights(vec3 color, vec3 gradient, vec3 t)
{
  vec4 p = in_stockSampleToEye * vec4(t, 1.0);
  p = p.w != 0.0 ? p / p.w : p;
  vec3 viewDirection = normalize(-p.xyz);
  // Where the gradient vanishes the stock normal is not a number: no diffuse, no specular.
  vec3 eyeGradient = in_stockGradientToEye * gradient;
  vec3 n = length(eyeGradient) > 0.0 ? normalize(eyeGradient) : vec3(0.0);
  vec3 ambient = vec3(0.0);
  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  for (int i = 0; i < in_stockNumLights; ++i)
  {
    if (i < in_stockNumPositionalLights)
    {
      rs_stockPositionalLight(i, p.xyz, n, viewDirection, diffuse, specular);
    }
    else
    {
      rs_stockDirectionalLight(i, n, viewDirection, diffuse, specular);
    }
    ambient += in_stockLightAmbient[i];
  }
  return in_ambient * ambient + in_diffuse * diffuse * color + in_specular * specular;
}

vec3 rs_shade(vec3 color, vec3 t, rs_Ray ray)
{
  vec3 gradient = rs_stockGradient(t);
  vec3 lit = in_stockDefaultLighting ? rs_stockHeadlight(color, gradient, ray)
                                     : rs_stockLights(color, gradient, t);
  return clamp(lit, 0.0, 1.0);
}
