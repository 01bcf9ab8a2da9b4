// The reference's multi-component classifier (no VTK, no GL): dependent RGBA
// takes its colour from components 0-2 and its extinction from component 3's
// function; luminance-alpha colour from 0's, extinction from 1's; independent
// components with one-hot weights equal that component alone, and two equal
// components of weight 1 mix to the same extinction and colour (sum(s^2)/sum(s)).
// Wrong counts and empty functions are refused by Check().
#include "ReferenceComponents.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
using raystage::ReferenceComponent;
using raystage::ReferenceComponentClassifier;
using Mode = raystage::ReferenceComponentMode;

// A 2x2x2 component of constant value v, with a linear grey ramp of opacity 0..0.8 over [0, 1].
ReferenceComponent Constant(double v, double weight = 1.0)
{
  ReferenceComponent c;
  c.Values = raystage::ReferenceVolume(glm::ivec3(2), std::vector<double>(8, v));
  std::vector<glm::dvec4> table;
  for (int i = 0; i < 101; ++i)
  {
    const double x = i / 100.0;
    table.emplace_back(x, 0.5 * x, 1.0 - x, 0.8 * x);
  }
  c.Function = raystage::ReferenceTransferFunction(0.0, 1.0, table, 0.5);
  c.Weight = weight;
  c.Lo = 0.0;
  c.Hi = 1.0;
  return c;
}

bool Near(const glm::dvec4& a, const glm::dvec4& b)
{
  return glm::length(a - b) < 1e-9;
}
} // namespace

int TestReferenceComponents(int, char*[])
{
  int failures = 0;
  const glm::dvec3 centre(0.5);
  const ReferenceComponentClassifier rgba(
    Mode::DependentRGBA, { Constant(0.2), Constant(0.4), Constant(1.7), Constant(0.5) });
  const glm::dvec4 expectedRGBA(0.2, 0.4, 1.0, Constant(0.5).Function.ColorAndExtinction(0.5).a);
  failures += Near(rgba.Classify(centre), expectedRGBA) && rgba.Check().empty() ? 0 : 1;

  const ReferenceComponentClassifier la(Mode::LuminanceAlpha, { Constant(0.3), Constant(0.9) });
  const glm::dvec4 c0 = Constant(0.3).Function.ColorAndExtinction(0.3);
  const glm::dvec4 c1 = Constant(0.9).Function.ColorAndExtinction(0.9);
  failures += Near(la.Classify(centre), glm::dvec4(glm::dvec3(c0), c1.a)) ? 0 : 1;

  const ReferenceComponentClassifier oneHot(
    Mode::Independent, { Constant(0.3, 0.0), Constant(0.9, 1.0), Constant(0.6, 0.0) });
  failures += Near(oneHot.Classify(centre), c1) ? 0 : 1;
  // Two equal components of weight 1: sum(s^2)/sum(s) = s, emission 2 c s -> colour 2c.
  const ReferenceComponentClassifier twice(Mode::Independent, { Constant(0.9), Constant(0.9) });
  failures += Near(twice.Classify(centre), glm::dvec4(2.0 * glm::dvec3(c1), c1.a)) ? 0 : 1;

  ReferenceComponent empty = Constant(0.5);
  empty.Function = raystage::ReferenceTransferFunction();
  const ReferenceComponentClassifier three(Mode::DependentRGBA, { Constant(0), Constant(0), Constant(0) });
  const ReferenceComponentClassifier noFunction(Mode::LuminanceAlpha, { Constant(0.1), empty });
  std::printf("refused: '%s', '%s'\n", three.Check().c_str(), noFunction.Check().c_str());
  failures += !three.Check().empty() && !noFunction.Check().empty() ? 0 : 1;
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
