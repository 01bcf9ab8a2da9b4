// Depth: written (vtkRaystageMapper::WriteDepth). The pixel's depth becomes the
// window depth of the first ray position where the accumulated opacity reaches
// in_depthThreshold: within the step it crosses, for DVR (the skeleton's
// rs_depthStep), or at the hit that the compositing marks (rs_depthAt: first-hit
// point and normal; rs_depthAtOpacity: the ISO surface where the opacity
// passes). Where it never does, the incoming scene depth is written back, so
// the depth buffer keeps what it held (the pass draws with GL_ALWAYS; a pixel
// without a ray is discarded and keeps it too).
uniform float in_depthThreshold;     // accumulated opacity that counts as a surface
uniform mat4 in_textureToClip;       // texture coordinates -> clip coordinates
uniform sampler2D in_depthIncoming;  // the depth buffer before the volume
// Where a step ends, in steps after its sample: 0.5 for per-sample classification
// (a sample stands for the step centred on it), 0 for pre-integration (the step
// from the sample before to this one).
uniform float in_depthStepEnd;
bool rs_depthFound = false;
vec3 rs_depthPosition = vec3(0.0);

// Marks texture position t as the depth of the pixel, unless one is marked already.
void rs_depthAt(vec3 t)
{
  if (!rs_depthFound)
  {
    rs_depthFound = true;
    rs_depthPosition = t;
  }
}

// Marks t if the accumulated opacity alpha reached there passes the threshold.
void rs_depthAtOpacity(float alpha, vec3 t)
{
  if (alpha >= in_depthThreshold)
  {
    rs_depthAt(t);
  }
}

// After sample t the accumulated opacity went from before to after. If that
// passes the threshold, the crossing lies in t's step (ending in_depthStepEnd
// steps after t): where the step's opacity 1 - (1 - a)^f, for the fraction f
// of it, reaches the threshold.
void rs_depthStep(float before, float after, vec3 t, rs_Ray ray)
{
  if (rs_depthFound || after < in_depthThreshold)
  {
    return;
  }
  float f = 1.0;
  if (before < in_depthThreshold && after < 1.0)
  {
    float need = log((1.0 - in_depthThreshold) / (1.0 - before));
    float step = log((1.0 - after) / (1.0 - before));
    f = step < 0.0 ? clamp(need / step, 0.0, 1.0) : 1.0;
  }
  else if (before < in_depthThreshold)
  {
    f = 0.0; // the step is opaque: its start
  }
  vec3 position = t + (in_depthStepEnd - (1.0 - f)) * ray.step;
  // The first step of a ray starts at its entry point, not a whole step before t.
  rs_depthAt(dot(position - ray.entry, ray.step) < 0.0 ? ray.entry : position);
}

void rs_writeDepth(ivec2 pixel)
{
  float incoming = texelFetch(in_depthIncoming, pixel, 0).r;
  float depth = incoming;
  if (rs_depthFound)
  {
    vec4 clip = in_textureToClip * vec4(rs_depthPosition, 1.0);
    float windowDepth = 0.5 * clip.z / clip.w + 0.5;
    // Never behind the scene it was cut by, never outside the depth range.
    depth = clip.w > 0.0 ? clamp(min(windowDepth, incoming), 0.0, 1.0) : incoming;
  }
  gl_FragDepth = depth;
}
