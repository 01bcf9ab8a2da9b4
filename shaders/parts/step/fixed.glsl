// Steps: the fixed rate (vtkRaystageMapper::ErrorTarget 0). Every step of the
// lattice is a sample and stands for one step (rs_latticeWeight); the skeleton
// and the modules see the ray as it is.
int rs_stepsCovered(int i, vec3 t, rs_Ray ray)
{
  return 1;
}

vec3 rs_samplePosition(rs_Ray ray, int i, int covered, float offset, vec3 t)
{
  return t;
}

float rs_sampleWeight(int i, int covered, float offset)
{
  return rs_latticeWeight(i, offset);
}

rs_Ray rs_sampleRay(rs_Ray ray)
{
  return ray;
}

// Samples per voxel of the step that ends at the current sample.
float rs_stepRate()
{
  return in_samplingRate;
}

// True when the step ending at the current sample is not as long as the one before.
bool rs_spacingChanged()
{
  return false;
}
