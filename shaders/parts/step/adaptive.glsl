// Steps: error-targeted (vtkRaystageMapper::ErrorTarget > 0; the composer puts
// this file in place of parts/step/fixed). The lattice is the fixed one at the
// finest rate (vtkRaystageStepLengths::FinestRate); each block has a longest
// step in voxel lengths (in_stepLength, raystage::ChooseStepLengths) and so a
// stride, the largest power of two of lattice steps within it.
//
// The lattice rule: lattice step i (counted from the whole box's entry, as for
// the fixed rate) starts a segment when it is a multiple of its block's stride
// (the block of lattice sample i), or the first of the ray's steps in that
// block (after its entry, a skip, or the block before). A segment runs to the
// next multiple of the stride, the block's exit or the ray's last step,
// whichever is first (rs_stepsCovered), so every step of the ray is covered
// once and no segment reaches past its block. Its sample is read at the same
// fraction of it as a lattice sample of its step (rs_rayStartOffset: the middle,
// or the pixel's jitter), so one step long it is the fixed lattice's sample.
// Strides nest (powers of two of one lattice), so jittering shifts every
// sample alike, skipping is unchanged (empty blocks are still leapt over whole,
// tested at lattice samples), bricks only change where values are read, and
// early termination still stops at the sample that reaches it. Per-sample
// classification weighs a sample by the steps it covers; the pre-integrated one
// integrates from the sample before (rs_sampleRay's step and stepWorld: the
// distance between the two).
//RAYSTAGE::Include(parts/block_grid)
uniform sampler3D in_stepLength;

float rs_lastPosition = -1.0; // lattice position of the sample before, < 0: none
float rs_stepsBack = 1.0;     // lattice steps from the sample before to this one
bool rs_backChanged = false;

int rs_stepsCovered(int i, vec3 t, rs_Ray ray)
{
  ivec3 block = rs_blockOf(t);
  vec3 perStep = ray.step * (in_volumeDimensions - 1.0);
  float fine = max(length(perStep), 1e-12);
  float longest = texelFetch(in_stepLength, block, 0).r;
  int stride = longest >= 2.0 * fine ? 1 << clamp(int(floor(log2(longest / fine))), 0, 14) : 1;
  vec3 voxel = t * (in_volumeDimensions - 1.0);
  vec3 lo = vec3(block) * in_blockSize;
  vec3 ahead = mix(voxel - lo, lo + in_blockSize - voxel, step(0.0, perStep));
  vec3 steps = ahead / max(abs(perStep), vec3(1e-12));
  int toExit = max(1, int(ceil(min(steps.x, min(steps.y, steps.z)))));
  int end = min(min((i / stride + 1) * stride, i + toExit), ray.lastStep + 1);
  return max(1, end - i);
}

vec3 rs_samplePosition(rs_Ray ray, int i, int covered, float offset, vec3 t)
{
  float position = float(i) + offset * float(covered);
  float back = (rs_lastPosition < 0.0 || rs_resumed) ? 1.0 : position - rs_lastPosition;
  rs_backChanged = abs(back - rs_stepsBack) > 1e-3;
  rs_stepsBack = max(back, 1e-3);
  rs_lastPosition = position;
  return ray.origin + position * ray.step;
}

// The steps covered, in units of the step from the sample before (rs_sampleRay's).
float rs_sampleWeight(int i, int covered, float offset)
{
  float w = float(covered) + (i == 0 ? offset - 0.5 : 0.0) +
    (i + covered == rs_latticeSteps ? 0.5 - offset : 0.0);
  return w / rs_stepsBack;
}

rs_Ray rs_sampleRay(rs_Ray ray)
{
  rs_Ray r = ray;
  r.step = ray.step * rs_stepsBack;
  r.stepWorld = ray.stepWorld * rs_stepsBack;
  return r;
}

float rs_stepRate()
{
  return in_samplingRate / rs_stepsBack;
}

bool rs_spacingChanged()
{
  return rs_backChanged;
}
