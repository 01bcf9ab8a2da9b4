// The reference ray trace without VTK or GL (libraries/Core/ReferenceRayTrace.h):
// in a constant volume with a constant transfer function the accumulated opacity
// after n samples is 1 - (1 - a_step)^n with a_step = 1 - (1 - a)^(h / u), the
// colour premultiplied by it; early termination stops at the first sample past
// the threshold; FirstDifferingSample marks the first departure.
#include "RaystageChecks.h"
#include "ReferenceRayTrace.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
using namespace raystage;

using raystage_checks::Check;

RayLattice StraightRay(int samples, double stepWorld)
{
  RayLattice lattice;
  lattice.Origin = glm::dvec3(0.0, 0.5, 0.5);
  lattice.Step = glm::dvec3(1.0 / samples, 0.0, 0.0);
  lattice.StepWorld = stepWorld;
  lattice.FirstStep = 0;
  lattice.LastStep = samples - 1;
  lattice.DataRange[0] = 0.0;
  lattice.DataRange[1] = 10.0;
  return lattice;
}

int ConstantRay()
{
  const ReferenceVolume volume(glm::ivec3(4, 4, 4), std::vector<double>(64, 5.0));
  const double a = 0.3, unit = 2.0, h = 0.25;
  const auto tf = ReferenceTransferFunction::Constant(glm::dvec3(0.2, 0.4, 0.8), a, unit);
  const RayTrace trace = TraceReferenceRay(volume, tf, StraightRay(20, h));
  int failures = Check(trace.Error.empty() && trace.Samples.size() == 20, "20 samples",
    static_cast<double>(trace.Samples.size()), 20.0);
  const double step = 1.0 - std::pow(1.0 - a, h / unit);
  const double expected = 1.0 - std::pow(1.0 - step, 20);
  const glm::dvec4 last = trace.Samples.empty() ? glm::dvec4(0.0) : trace.Samples.back().Accumulated;
  failures += Check(std::abs(last.a - expected) < 1e-9, "accumulated opacity", last.a, expected);
  failures += Check(std::abs(last.b - 0.8 * expected) < 1e-9, "premultiplied blue", last.b,
    0.8 * expected);
  const double value = trace.Samples.empty() ? -1.0 : trace.Samples[3].Value;
  failures += Check(std::abs(value - 0.5) < 1e-12, "normalised value", value, 0.5);
  return failures;
}

int EarlyTermination()
{
  const ReferenceVolume volume(glm::ivec3(2, 2, 2), std::vector<double>(8, 1.0));
  const auto tf = ReferenceTransferFunction::Constant(glm::dvec3(1.0), 0.5, 1.0);
  RayLattice lattice = StraightRay(100, 1.0); // each step adds half the remaining opacity
  lattice.EarlyRayTermination = 0.9;
  const RayTrace trace = TraceReferenceRay(volume, tf, lattice);
  // 1 - 0.5^n >= 0.9 first at n = 4.
  return Check(trace.EndedEarly && trace.Samples.size() == 4, "ends at the 4th sample",
    static_cast<double>(trace.Samples.size()), 4.0);
}

int FirstDifference()
{
  std::vector<glm::dvec4> a(10, glm::dvec4(0.1)), b = a;
  b[6] += glm::dvec4(0.0, 0.0, 0.0, 0.02);
  b[8] += glm::dvec4(0.5);
  double largest = 0.0;
  int failures = Check(FirstDifferingSample(a, b, 0.01, &largest) == 6, "first differing sample",
    FirstDifferingSample(a, b, 0.01), 6.0);
  failures += Check(std::abs(largest - 0.5) < 1e-12, "largest difference", largest, 0.5);
  failures += Check(FirstDifferingSample(a, a, 0.0) == -1, "equal traces", FirstDifferingSample(a, a, 0.0), -1);
  b = a;
  b.pop_back();
  failures += Check(FirstDifferingSample(a, b, 0.0) == 9, "shorter trace", FirstDifferingSample(a, b, 0.0), 9);
  const RayTrace none = TraceReferenceRay(ReferenceVolume(), ReferenceTransferFunction(), RayLattice());
  failures += Check(!none.Error.empty(), "no volume is an error", none.Error.size(), 1.0);
  return failures;
}
} // namespace

int TestReferenceRayTrace(int, char*[])
{
  return raystage_checks::RunTest({ ConstantRay, EarlyTermination, FirstDifference }, "passed");
}
