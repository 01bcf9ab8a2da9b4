// Ray trace: one pixel's ray, sample by sample, into a shader storage buffer.
// Only the trace variant of a program (vtkRaystageShaderConfiguration::Trace)
// includes this part; the composer then turns the skeleton's //RAYSTAGE::Trace*
// comment lines into the calls below. It is drawn over a single pixel (a 1x1
// scissor), so one invocation writes and no atomics are needed.
//
// The composer enables GL_ARB_shader_storage_buffer_object after #version.
//
// rs_trace[] (vtkRaystageRayTrace reads it):
//   [0] samples recorded, steps skipped, why the ray ended, lattice steps
//   [1] firstStep, lastStep, samples seen (also those past the capacity), gradient compiled
//   [2] rs_compositeEnd's result (what the pixel gets)
//   [3] ray origin xyz (texture), stepWorld      [4] ray step xyz (texture), start offset
//   [5] entry xyz, 0                             [6] exit xyz, 0      [7] unused
//   then RS_TRACE_RECORD vec4 per sample, from rs_trace[8]:
//   (lattice index, parameter s of entry->exit, world distance from entry, value)
//   (texture xyz, steps skipped just before it), (gradient xyz, 0),
//   classified RGBA (rs_classify), accumulated RGBA after the sample.
// Why the ray ended: 0 no ray (the pixel was discarded), 1 exit reached,
// 2 the compositing ended it (early termination, a hit), 3 the step limit.
//RAYSTAGE::TraceGradient
#define RS_TRACE_HEADER 8
#define RS_TRACE_RECORD 5
layout(std430, binding = 0) buffer rs_TraceBuffer
{
  vec4 rs_trace[];
};
uniform int in_traceCapacity; // samples the buffer holds
uniform int in_maxStepsTrace; // the skeleton's in_maxSteps, for the step-limit reason
int rs_traceSamples = 0;
int rs_traceSkipped = 0;
int rs_traceSkippedBefore = 0;
int rs_traceReason = 1;
int rs_traceNumSteps = 0;

void rs_traceRay(rs_Ray ray, int numSteps)
{
  rs_traceNumSteps = numSteps;
  rs_trace[1] = vec4(float(ray.firstStep), float(ray.lastStep), 0.0, 0.0);
  rs_trace[3] = vec4(ray.origin, ray.stepWorld);
  rs_trace[4] = vec4(ray.step, rs_rayStartOffset());
  rs_trace[5] = vec4(ray.entry, 0.0);
  rs_trace[6] = vec4(ray.exit, 0.0);
}

void rs_traceSkip(int skip)
{
  rs_traceSkipped += skip;
  rs_traceSkippedBefore += skip;
}

void rs_traceSample(int i, vec3 t, float value, vec4 acc, rs_Ray ray)
{
  int k = rs_traceSamples++;
  if (k >= in_traceCapacity)
  {
    return;
  }
  vec3 span = ray.exit - ray.entry;
  float s = dot(t - ray.entry, span) / max(dot(span, span), 1e-30);
  float world = rs_length(in_textureToWorldLinear * (t - ray.entry));
  int at = RS_TRACE_HEADER + RS_TRACE_RECORD * k;
  rs_trace[at] = vec4(float(i), s, world, value);
  rs_trace[at + 1] = vec4(t, float(rs_traceSkippedBefore));
#ifdef RS_TRACE_GRADIENT
  rs_trace[at + 2] = vec4(rs_gradient(t), 1.0);
#else
  rs_trace[at + 2] = vec4(0.0);
#endif
  rs_trace[at + 3] = rs_classify(value, t);
  rs_trace[at + 4] = acc;
  rs_traceSkippedBefore = 0;
}

void rs_traceStop()
{
  rs_traceReason = 2;
}

void rs_traceEnd(vec4 result, rs_Ray ray)
{
  if (rs_traceReason == 1 && rs_traceNumSteps >= in_maxStepsTrace &&
    ray.lastStep == rs_traceNumSteps - 1)
  {
    rs_traceReason = 3;
  }
  rs_trace[0] = vec4(float(min(rs_traceSamples, in_traceCapacity)), float(rs_traceSkipped),
    float(rs_traceReason), float(rs_traceNumSteps));
  rs_trace[1].z = float(rs_traceSamples);
#ifdef RS_TRACE_GRADIENT
  rs_trace[1].w = 1.0;
#endif
  rs_trace[2] = result;
}
