//VTK::System::Dec
//VTK::Output::Dec
// Raystage ray traversal: the skeleton.
//
// One full-screen pass. Each pixel gets its ray's entry and exit points,
// marches between them and composites. The skeleton only walks the ray;
// everything a technique decides is a slot, filled at program-build time with
// exactly one file of shaders/<slot>/ (or the user's override text for that
// slot), as the module records of vtkRaystageModules choose. Slots are filled in
// the order they appear below, and a module may use what the skeleton and the
// modules before it define. A module may include a shared part with
// //RAYSTAGE::Include(<file below shaders/>); each part is included once.
//
//   //RAYSTAGE::Statistics      shaders/statistics/*.glsl
//       must define  void rs_countSample(vec3 t);        (a sample taken)
//                    void rs_countTextureSample();       (a volume texture read)
//       "count" keeps rs_raySamples, rs_occupiedSamples and rs_textureSamples
//       for the statistics pass and the sample-count view; "none" counts nothing.
//
//   //RAYSTAGE::RayStart        shaders/raystart/*.glsl
//       must define  float rs_rayStartOffset();
//           the first sample's offset in [0,1) steps (midpoint: 0.5; jitter: random).
//
//   //RAYSTAGE::Gradient        shaders/gradient/*.glsl
//       must define  vec3 rs_gradient(vec3 t);
//           the gradient of the scalar at texture position t, in world space and
//           data units per world length (what RaystageGradient stores).
//       "none" defines nothing. It is chosen whenever no module needs a gradient,
//       so a gradient is compiled in only for shading, 2D classification and the
//       first-hit normal.
//       may read     rs_sampleVolume, in_volumeDimensions, in_gradientToWorld.
//
//   //RAYSTAGE::Classification  shaders/classification/*.glsl
//       must define  vec4 rs_classify(float value, vec3 t);
//           colour (not premultiplied) and opacity per unit distance of one sample.
//                    vec4 rs_classifyStep(float previous, float value, vec3 t, rs_Ray ray);
//           colour (not premultiplied) and opacity of the step of world length
//           ray.stepWorld that ends at sample t (value) and starts at the sample
//           before it (previous; < 0 for the ray's first sample, whose step
//           starts at the entry point): rs_stepOpacity(rs_classify(...).a, ray)
//           for per-sample classification, the pre-integrated segment otherwise.
//                    vec4 rs_classifyTail(float last, vec3 t, rs_Ray ray);
//           the same for the rest of the ray, from its last sample t to the exit
//           point: vec4(0.0) where each sample stands for a whole step. DVR
//           calls it also when the ray ended early (rs_endedEarly), so a
//           module whose steps end at their samples can add the half step
//           after the last one that a per-sample step would have covered.
//       may read     rs_gradient (when one is compiled in), rs_stepOpacity.
//                    rs_gradientOpacity (the property's gradient opacity factor of a step;
//                    1 without one: parts/gradient_opacity).
//
//   //RAYSTAGE::Shading         shaders/shading/*.glsl
//       must define  vec3 rs_shade(vec3 color, vec3 t, rs_Ray ray);
//           the lit colour of a sample. Lights: in_numLights directional lights
//           in_lightDirection[i] (world, towards the light), in_lightColor[i];
//           material in_ambient, in_diffuse, in_specular, in_specularPower.
//       "none" returns the colour; it is chosen whenever the compositing does not shade.
//       "stock" (VTK's stock lighting, chosen for the property's Shade where the
//       compositing's record says LitByPropertyShade) has uniforms of its own
//       (in_stock*, see the file) and reads its own gradient with rs_sampleVolume.
//
//   //RAYSTAGE::Compositing     shaders/compositing/*.glsl
//       must define  void rs_compositeBegin(inout vec4 acc);
//                    bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray);
//                         (false ends the ray: early termination lives here, and
//                         only in the modules that allow it)
//                    vec4 rs_compositeEnd(vec4 acc, rs_Ray ray);
//                         (premultiplied RGBA, blended over the framebuffer)
//       may read     rs_classify, rs_classifyStep, rs_classifyTail, rs_shade, rs_gradient (when
//                    compiled in), in_unitDistance, in_earlyRayTermination.
//
//   //RAYSTAGE::Skipping        shaders/skipping/*.glsl
//       must define  int rs_emptySteps(vec3 t, rs_Ray ray);
//           how many steps from sample t on are known to be invisible (0: sample t).
//       "none" samples every step; "empty_blocks" jumps over empty blocks.
//
//   //RAYSTAGE::Output          shaders/output/*.glsl
//       must define  vec4 rs_output(rs_Ray ray);
//       "final" returns rs_march(ray); the debug views show a stage's image.
//       "partial" returns rs_accumulate(ray) and "resolve" rs_compositeEnd of the
//       ranks' combined accumulators (pieces of a dataset on several ranks).
//
//   Depth (not a slot: the composer includes parts/depth/none, or parts/depth/write when
//   vtkRaystageShaderConfiguration::WritesDepth) defines
//                    void rs_depthAt(vec3 t);   (the compositing marks its hit)
//                    void rs_depthAtOpacity(float alpha, vec3 t); (... if alpha passes)
//                    void rs_depthStep(float before, float after, vec3 t, rs_Ray ray);
//                    void rs_writeDepth(ivec2 pixel);
//       compositing modules whose record says HasDepth may call rs_depthAt*.
//
//   //RAYSTAGE::EntryExit       shaders/entryexit/*.glsl
//       must define  bool rs_entryExit(ivec2 pixel, out vec3 entry, out vec3 exit);
//           the texture coordinates where the pixel's ray enters and leaves the
//           volume (false: no ray). "textures" reads the rasterised entry/exit
//           points of a proxy geometry; "box" intersects the plain box;
//           "everywhere" gives every pixel a ray (the resolve pass).
//
// The sample lattice belongs to the whole box: samples sit at
// origin + (i + rs_rayStartOffset()) * step, with origin and step from the ray's
// intersection with the box, and the ray takes those with firstStep <= i <=
// lastStep that lie between its entry and exit point (with an error target, those
// of them parts/step/adaptive says, see there). A proxy geometry (clipped,
// cropped or tight) only moves entry and exit; it never shifts the samples.
// So does a proxy whose points were moved (translated, scaled, bent: drawn at
// its points, carrying its texture coordinates): the ray runs straight from
// entry to exit in texture space, its samples counted in voxels of that segment
// and its opacity corrected for the segment's length in the unmoved volume's
// world units (in_textureToWorldLinear, ray.stepWorld). Optical depth belongs to
// the material, not to the screen: a stretched proxy spreads the same opacity
// over more pixels, as stock draws a vtkVolume with a user transform or scale.
// Values are the scalars normalised to [0,1] over the data range.
// Each module is preceded by a #line directive: compile errors name the module
// by source-string number n (its number in vtkRaystageSlot, 1 RayStart ...
// 9 EntryExit; included parts get numbers after those) and count lines from its
// start, numbered from n * 100000 (a driver may report source 0 for errors it
// finds after parsing; the line number still says the module).
//
// The //RAYSTAGE::Trace* lines are comments in every program but the ray trace
// variant (vtkRaystageShaderConfiguration::Trace, shaders/output/trace.glsl),
// where they become calls recording one pixel's ray sample by sample.

in vec2 texCoord; // from shaders/passes/quad_vertex.glsl: [0,1] across the viewport

uniform vec2 in_viewportSize;
uniform sampler3D in_volume;          // the scalars in their own precision (R8, R16, R32F)
uniform float in_volumeScale;         // texel * scale + shift: normalised to [0,1] over the data range
uniform float in_volumeShift;
uniform vec3 in_volumeDimensions;     // points per axis
uniform float in_samplingRate;        // samples per voxel along the ray
uniform mat3 in_textureToWorldLinear; // texture-space direction -> world-space vector
uniform mat3 in_gradientToWorld;      // d(value)/d(texture) -> d(scalar)/d(world)
uniform int in_maxSteps;
uniform float in_unitDistance;        // world length the opacities are given for
uniform float in_sampleCountScale;    // samples shown white by the sample-count view
// The whole dataset's box in this image's texture space: [0,1]^3 unless the
// image is one piece of a larger one (several ranks). The sample lattice is
// laid over it, so pieces take exactly the samples the whole would.
uniform vec3 in_latticeMin;
uniform vec3 in_latticeMax;
// The piece's own box in texture space: [0,1]^3 unless the image carries ghost
// layers of its neighbours (read by gradients, never ray cast).
uniform vec3 in_ownedMin;
uniform vec3 in_ownedMax;
// 1 where that face of the owned box (low x, y, z / high x, y, z) is shared
// with another piece rather than being the whole dataset's boundary.
uniform vec3 in_internalFacesLow;
uniform vec3 in_internalFacesHigh;

// The length of v and its direction, without squaring v itself: world-space
// vectors of volumes with spacings near 1e30 or 1e-30 (which the mapper
// composes in double) square past what float holds (Inf, or 0). For modules
// too: use them for world-space vectors (rs_gradient, in_textureToWorldLinear * d).
float rs_length(vec3 v)
{
  float m = max(abs(v.x), max(abs(v.y), abs(v.z)));
  return m > 0.0 ? m * length(v / m) : 0.0;
}

vec3 rs_direction(vec3 v)
{
  float m = max(abs(v.x), max(abs(v.y), abs(v.z)));
  return m > 0.0 ? normalize(v / m) : vec3(0.0);
}

// A module (a user's override) that computed no number: magenta rather than
// NaN or Inf in the framebuffer and everything blended after it.
vec4 rs_finite(vec4 color)
{
  return any(isnan(color)) || any(isinf(color)) ? vec4(1.0, 0.0, 1.0, 1.0) : color;
}

// True for the first sample after a skip: modules that pair a sample with the
// one before it (pre-integration) treat it as the first of the ray.
bool rs_resumed = false;

// True when rs_classifyTail is called for a ray that compositing ended early
// (opacity reached in_earlyRayTermination) rather than at its exit point.
bool rs_endedEarly = false;

// How many steps of the lattice the ray's line through the whole box takes, and the
// share of one step the current sample stands for (rs_stepOpacity): 1, except that a
// lattice shifted off the midpoints (jittering) covers the box exactly only if its
// first sample stands for offset + 0.5 steps and its last for 1.5 - offset. With the
// midpoint offset (0.5) it is exactly 1 for every sample.
int rs_latticeSteps = 0;
float rs_stepWeight = 1.0;

// The share of a step that lattice sample i stands for (rs_stepWeight).
float rs_latticeWeight(int i, float offset)
{
  return (i == 0 ? offset + 0.5 : 1.0) + (i == rs_latticeSteps - 1 ? 0.5 - offset : 0.0);
}

struct rs_Ray
{
  vec3 entry;      // texture coordinates
  vec3 exit;
  vec3 origin;     // where the ray enters the box: the sample lattice's origin
  vec3 step;       // texture-space step between samples
  float stepWorld; // world-space length of one step
  int firstStep;   // the samples taken: firstStep <= i <= lastStep
  int lastStep;
  vec3 viewDirWorld; // unit direction of the ray, world space
};

// Which lattice samples are taken and what each stands for: every one
// (parts/step/fixed), or per block as an error target allows (parts/step/adaptive,
// when vtkRaystageShaderConfiguration::AdaptiveSteps is set). Defines
//   int rs_stepsCovered(int i, vec3 t, rs_Ray ray)  steps sample i stands for (>= 1)
//   vec3 rs_samplePosition(rs_Ray ray, int i, int covered, float offset, vec3 t)
//       where the sample of those steps is read (t: lattice sample i)
//   float rs_sampleWeight(int i, int covered, float offset)  rs_stepWeight of sample i
//   rs_Ray rs_sampleRay(rs_Ray ray)  the ray as the sample's step sees it
//   float rs_stepRate()  samples per voxel of the step ending at the sample
//   bool rs_spacingChanged()  that step is not as long as the one before
//RAYSTAGE::Include(parts/step/fixed)

//RAYSTAGE::Statistics

// float rs_sampleVolume(vec3 t): the value at texture position t, where 0 and 1
// are the first and last point centres. One texture (parts/volume/single) or, for a
// volume cut into bricks (past GL_MAX_3D_TEXTURE_SIZE or the memory budget),
// an atlas and a page table (parts/volume/bricked: the composer puts that file here
// when vtkRaystageShaderConfiguration::Bricked is set).
//RAYSTAGE::Include(parts/volume/single)

// The pixel's depth: where the accumulated opacity first reaches a threshold,
// or the compositing's hit (parts/depth/write), or nothing (parts/depth/none).
//RAYSTAGE::Include(parts/depth/none)

// True where texture position t lies on a face shared with another piece: a
// ray that enters or leaves there continues in that piece.
bool rs_onInternalFace(vec3 t)
{
  const float eps = 1e-4;
  bvec3 low = lessThan(t, in_ownedMin + eps);
  bvec3 high = greaterThan(t, in_ownedMax - eps);
  return any(bvec3(low.x && in_internalFacesLow.x > 0.5, low.y && in_internalFacesLow.y > 0.5,
           low.z && in_internalFacesLow.z > 0.5)) ||
    any(bvec3(high.x && in_internalFacesHigh.x > 0.5, high.y && in_internalFacesHigh.y > 0.5,
      high.z && in_internalFacesHigh.z > 0.5));
}

// Cuts the segment entry -> exit to the piece's own box (the image's box
// [0,1]^3 without ghost layers): a proxy geometry whose texture coordinates
// reach past the volume adds no samples there, and a piece casts rays only
// through what it owns. False when nothing of it is inside (or not finite).
bool rs_clipToOwnedBox(inout vec3 entry, inout vec3 exit)
{
  vec3 span = exit - entry;
  vec3 safeSpan = mix(span, vec3(1e-20), lessThan(abs(span), vec3(1e-20)));
  vec3 s0 = (in_ownedMin - entry) / safeSpan;
  vec3 s1 = (in_ownedMax - entry) / safeSpan;
  vec3 sNear = min(s0, s1), sFar = max(s0, s1);
  // Axes the segment does not move along keep it only if it lies within the box.
  bvec3 still = lessThan(abs(span), vec3(1e-20));
  bvec3 above = greaterThanEqual(entry, in_ownedMin - 1e-6);
  bvec3 below = lessThanEqual(entry, in_ownedMax + 1e-6);
  bvec3 within = bvec3(above.x && below.x, above.y && below.y, above.z && below.z);
  sNear = mix(sNear, vec3(-1e30), still);
  sFar = mix(sFar, vec3(1e30), still);
  float sIn = max(0.0, max(sNear.x, max(sNear.y, sNear.z)));
  float sOut = min(1.0, min(sFar.x, min(sFar.y, sFar.z)));
  bvec3 outside = bvec3(still.x && !within.x, still.y && !within.y, still.z && !within.z);
  if (!(sIn <= sOut) || any(outside))
  {
    return false;
  }
  vec3 start = entry;
  entry = start + sIn * span;
  exit = start + sOut * span;
  return true;
}

// Texture position t in the whole dataset's texture space (equal to t for a
// whole image).
vec3 rs_wholeTexture(vec3 t)
{
  return (t - in_latticeMin) / (in_latticeMax - in_latticeMin);
}

// Opacity of one step for an opacity a given per in_unitDistance:
// 1 - (1 - a)^(stepWorld / unitDistance).
float rs_stepOpacity(float a, rs_Ray ray)
{
  return 1.0 - pow(1.0 - clamp(a, 0.0, 1.0), ray.stepWorld * rs_stepWeight / in_unitDistance);
}


//RAYSTAGE::RayStart

//RAYSTAGE::Gradient

// The volume property's gradient opacity, which the classifications multiply their
// step opacities by: float rs_gradientOpacity(vec3 t) (component 0's factor),
// float rs_gradientOpacityRow(int row, float u) and const bool rs_hasGradientOpacity.
// parts/gradient_opacity/none (factors of 1), or parts/gradient_opacity/table when
// vtkRaystageShaderConfiguration::GradientOpacity is set.
//RAYSTAGE::Include(parts/gradient_opacity/none)

// The mapper's mask input: bool rs_masked(vec3 t) (a sample the binary mask leaves out)
// and vec4 rs_maskStep(vec4 c, float value, vec3 t) (a step after the label map; the
// 1D classification applies it). parts/mask/none, binary or label_map
// (vtkRaystageShaderConfiguration::Mask).
//RAYSTAGE::Include(parts/mask/none)

//RAYSTAGE::Classification

//RAYSTAGE::Shading

//RAYSTAGE::Compositing

//RAYSTAGE::Skipping

// The ray's accumulator after its last sample, before rs_compositeEnd: what
// pieces of a dataset on several ranks combine (vtkRaystagePieceCompositor).
//RAYSTAGE::TraceDec
vec4 rs_accumulate(rs_Ray ray)
{
  vec4 acc;
  rs_compositeBegin(acc);
  float offset = rs_rayStartOffset();
  for (int i = ray.firstStep; i <= ray.lastStep; ++i)
  {
    // From the origin each time: no drift over thousands of steps.
    vec3 t = ray.origin + (float(i) + offset) * ray.step;
    int skip = rs_emptySteps(t, ray);
    if (skip > 0)
    {
      //RAYSTAGE::TraceSkip
      i += skip - 1;
      rs_resumed = true;
      continue;
    }
    int covered = rs_stepsCovered(i, t, ray);
    t = rs_samplePosition(ray, i, covered, offset, t);
    if (rs_masked(t))
    {
      rs_resumed = true; // the next step starts anew, as after a skip
      i += covered - 1;
      continue;
    }
    rs_countSample(t);
    rs_stepWeight = rs_sampleWeight(i, covered, offset);
    float value = rs_sampleVolume(t);
    float before = acc.a;
    bool goesOn = rs_compositeSample(acc, value, t, rs_sampleRay(ray));
    rs_depthStep(before, acc.a, t, ray);
    //RAYSTAGE::TraceSample
    if (!goesOn)
    {
      //RAYSTAGE::TraceStop
      break;
    }
    rs_resumed = false;
    i += covered - 1;
  }
  return acc;
}

vec4 rs_march(rs_Ray ray)
{
  vec4 result = rs_compositeEnd(rs_accumulate(ray), ray);
  //RAYSTAGE::TraceEnd
  return result;
}

//RAYSTAGE::Output

// What the pixel writes (not a slot: the composer includes parts/peel/none, or
// under VTK's dual depth peeling the part of the peel's stage, see
// vtkRaystageShaderConfiguration::Peel) defines
//                    void rs_writeOutputs(rs_Ray ray, ivec2 pixel);
// parts/peel/none writes rs_output(ray); the peeling parts write the colours of
// the ray's segments between the translucent layers' depths.
//RAYSTAGE::Include(parts/peel/none)

//RAYSTAGE::EntryExit

void main()
{
  rs_Ray ray;
  if (!rs_entryExit(ivec2(texCoord * in_viewportSize), ray.entry, ray.exit))
  {
    discard; // no proxy here, or opaque geometry hides the volume
  }
  if (!rs_clipToOwnedBox(ray.entry, ray.exit))
  {
    discard; // the proxy reaches past the volume here, or gave no number
  }
  vec3 span = ray.exit - ray.entry;
  // The ray's line through the whole dataset's box (slab test): s in [sIn, sOut],
  // point = entry + s * span; the sample lattice is laid over that segment.
  vec3 safeSpan = mix(span, vec3(1e-20), lessThan(abs(span), vec3(1e-20)));
  vec3 s0 = (in_latticeMin - ray.entry) / safeSpan;
  vec3 s1 = (in_latticeMax - ray.entry) / safeSpan;
  vec3 sNear = min(s0, s1), sFar = max(s0, s1);
  float sIn = min(0.0, max(sNear.x, max(sNear.y, sNear.z)));
  float sOut = max(1.0, min(sFar.x, min(sFar.y, sFar.z)));
  vec3 boxSpan = (sOut - sIn) * span;
  float voxels = length(boxSpan * (in_volumeDimensions - 1.0));
  int numSteps = min(int(ceil(voxels * in_samplingRate)), in_maxSteps);
  float stepsPerS = float(numSteps) / max(sOut - sIn, 1e-20);
  float offset = rs_rayStartOffset();
  rs_latticeSteps = numSteps;
  ray.origin = ray.entry + sIn * span;
  ray.step = numSteps > 0 ? boxSpan / float(numSteps) : vec3(0.0);
  ray.stepWorld = numSteps > 0 ? rs_length(in_textureToWorldLinear * boxSpan) / float(numSteps) : 0.0;
  // The lattice samples between entry (s = 0) and exit (s = 1).
  ray.firstStep = max(0, int(ceil((0.0 - sIn) * stepsPerS - offset)));
  ray.lastStep = min(numSteps - 1, int(floor((1.0 - sIn) * stepsPerS - offset)));
  vec3 spanWorld = in_textureToWorldLinear * span;
  ray.viewDirWorld = rs_length(spanWorld) > 0.0 ? rs_direction(spanWorld) : vec3(0.0, 0.0, -1.0);
  //RAYSTAGE::TraceRay
  rs_writeOutputs(ray, ivec2(texCoord * in_viewportSize));
  rs_writeDepth(ivec2(texCoord * in_viewportSize));
}
