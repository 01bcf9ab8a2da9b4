#include "ReferenceRayTrace.h"

#include <algorithm>
#include <cmath>

namespace raystage
{
RayTrace TraceReferenceRay(const ReferenceVolume& volume,
  const ReferenceTransferFunction& transferFunction, const RayLattice& lattice)
{
  RayTrace trace;
  if (!volume.IsValid() || !transferFunction.IsValid())
  {
    trace.Error = "TraceReferenceRay: no volume or no transfer function";
    return trace;
  }
  const double span = lattice.DataRange[1] - lattice.DataRange[0];
  glm::dvec4 acc(0.0);
  for (int i = lattice.FirstStep; i <= lattice.LastStep; ++i)
  {
    RayTraceSample sample;
    sample.Index = i;
    sample.Texture = lattice.Origin + (static_cast<double>(i) + lattice.Offset) * lattice.Step;
    sample.DataValue = volume.SampleTexture(sample.Texture);
    sample.Value = span > 0.0 ? (sample.DataValue - lattice.DataRange[0]) / span : 0.0;
    const glm::dvec4 c = transferFunction.ColorAndExtinction(sample.DataValue);
    const double weight = (i == 0 ? lattice.Offset + 0.5 : 1.0) +
      (i == lattice.Steps - 1 ? 0.5 - lattice.Offset : 0.0);
    const double alpha = 1.0 - std::exp(-c.a * weight * lattice.StepWorld);
    sample.Classified = glm::dvec4(glm::dvec3(c), alpha);
    acc += glm::dvec4((1.0 - acc.a) * alpha * glm::dvec3(c), (1.0 - acc.a) * alpha);
    sample.Accumulated = acc;
    trace.Samples.push_back(sample);
    if (acc.a >= lattice.EarlyRayTermination)
    {
      trace.EndedEarly = true;
      break;
    }
  }
  return trace;
}

int FirstDifferingSample(const std::vector<glm::dvec4>& a, const std::vector<glm::dvec4>& b,
  double tolerance, double* largest)
{
  const std::size_t common = std::min(a.size(), b.size());
  int first = -1;
  double worst = 0.0;
  for (std::size_t k = 0; k < common; ++k)
  {
    double d = 0.0;
    for (int c = 0; c < 4; ++c)
    {
      d = std::max(d, std::abs(a[k][c] - b[k][c]));
    }
    worst = std::max(worst, d);
    if (first < 0 && !(d <= tolerance))
    {
      first = static_cast<int>(k);
    }
  }
  if (first < 0 && a.size() != b.size())
  {
    first = static_cast<int>(common);
  }
  if (largest)
  {
    *largest = worst;
  }
  return first;
}
} // namespace raystage
