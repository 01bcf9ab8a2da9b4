//VTK::System::Dec
//VTK::Output::Dec
// Raystage ray traversal: the skeleton.
//
// One full-screen pass. Each pixel reads its entry and exit points (texture
// coordinates written by the entry/exit stage), marches from entry to exit and
// composites. The skeleton only walks the ray; everything a technique decides is
// a slot, filled at program-build time with one file of shaders/<slot>/:
//
//   //RAYSTAGE::RayStart        shaders/raystart/*.glsl
//       must define  float rs_rayStartOffset();
//       the first sample's offset in [0,1) steps (midpoint: 0.5; jitter: random).
//   //RAYSTAGE::Gradient        shaders/gradient/*.glsl
//       may define   vec3 rs_gradient(vec3 t);  (gradient of the scalar, texture space)
//       "none" defines nothing: modules that need a gradient must not be chosen with it.
//   //RAYSTAGE::Classification  shaders/classification/*.glsl
//       must define  vec4 rs_classify(float value, vec3 t);
//       colour and opacity (not premultiplied) of a sample, opacity per unit distance.
//   //RAYSTAGE::Shading         shaders/shading/*.glsl
//       must define  vec3 rs_shade(vec3 color, vec3 t, rs_Ray ray);
//   //RAYSTAGE::Compositing     shaders/compositing/*.glsl
//       must define  void rs_compositeBegin(inout vec4 acc);
//                    bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray);
//                         (false ends the ray: early termination lives here)
//                    vec4 rs_compositeEnd(vec4 acc, rs_Ray ray);
//                         (premultiplied RGBA blended over the framebuffer)
//   //RAYSTAGE::Output          shaders/output/*.glsl
//       must define  vec4 rs_output(rs_Ray ray);
//       "final" returns rs_march(ray); the debug views show a stage's image.
//
// Every module may read: the uniforms below, rs_Ray, rs_sampleVolume(t), and
// what the modules before it define (slots are filled in the order above).
// Samples sit at entry + (i + rs_rayStartOffset()) * step, i = 0 .. numSteps-1.

in vec2 texCoord; // from vtkOpenGLQuadHelper: [0,1] across the viewport

uniform sampler2D in_entryPoints;
uniform sampler2D in_exitPoints;
uniform sampler3D in_volume;          // scalars normalised to [0,1] over the data range
uniform vec3 in_volumeDimensions;     // points per axis
uniform float in_samplingRate;        // samples per voxel along the ray
uniform mat3 in_textureToWorldLinear; // texture-space direction -> world-space vector
uniform int in_maxSteps;

//RAYSTAGE::Unproject

struct rs_Ray
{
  vec3 entry;      // texture coordinates
  vec3 exit;
  vec3 step;       // texture-space step between samples
  float stepWorld; // world-space length of one step
  int numSteps;
  vec3 viewDirWorld; // unit direction of the ray, world space
};

float rs_sampleVolume(vec3 t)
{
  // Texture coordinate 0 and 1 are the first and last point centres.
  return texture(in_volume, (t * (in_volumeDimensions - 1.0) + 0.5) / in_volumeDimensions).r;
}

//RAYSTAGE::RayStart

//RAYSTAGE::Gradient

//RAYSTAGE::Classification

//RAYSTAGE::Shading

//RAYSTAGE::Compositing

vec4 rs_march(rs_Ray ray)
{
  vec4 acc;
  rs_compositeBegin(acc);
  vec3 t = ray.entry + rs_rayStartOffset() * ray.step;
  for (int i = 0; i < ray.numSteps; ++i)
  {
    if (!rs_compositeSample(acc, rs_sampleVolume(t), t, ray))
    {
      break;
    }
    t += ray.step;
  }
  return rs_compositeEnd(acc, ray);
}

//RAYSTAGE::Output

void main()
{
  ivec2 pixel = ivec2(texCoord * in_viewportSize);
  vec4 entry = texelFetch(in_entryPoints, pixel, 0);
  vec4 exit = texelFetch(in_exitPoints, pixel, 0);
  if (entry.a < 0.5 || exit.a < 0.5)
  {
    discard; // no proxy here, or opaque geometry hides the volume
  }
  rs_Ray ray;
  ray.entry = entry.xyz;
  ray.exit = exit.xyz;
  vec3 span = exit.xyz - entry.xyz;
  float voxels = length(span * (in_volumeDimensions - 1.0));
  vec3 spanWorld = in_textureToWorldLinear * span;
  ray.numSteps = min(int(ceil(voxels * in_samplingRate)), in_maxSteps);
  ray.step = ray.numSteps > 0 ? span / float(ray.numSteps) : vec3(0.0);
  ray.stepWorld = ray.numSteps > 0 ? length(spanWorld) / float(ray.numSteps) : 0.0;
  ray.viewDirWorld = length(spanWorld) > 0.0 ? normalize(spanWorld) : vec3(0.0, 0.0, -1.0);
  gl_FragData[0] = rs_output(ray);
}
