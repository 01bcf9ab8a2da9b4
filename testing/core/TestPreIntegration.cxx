// The pre-integration core without VTK or GL (libraries/Core/PreIntegration.h):
// closed forms for a constant transfer function, the optical depth of a linear
// opacity ramp against a fine quadrature, the table's (front, back) layout, and
// a segment equal to its two halves composited (what pre_integrated.glsl's
// half-step lookups rely on).
#include "RaystageChecks.h"
#include "PreIntegration.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
using namespace raystage;

using raystage_checks::Check;

// Colour ramps from blue to red, opacity from 0 to `top` over [0, 1].
TransferFunctionTable Ramp(int n, double top)
{
  TransferFunctionTable tf;
  for (int i = 0; i < n; ++i)
  {
    const float u = static_cast<float>(i) / (n - 1);
    tf.Entries.emplace_back(u, 0.2f, 1.f - u, static_cast<float>(top * u));
  }
  return tf;
}

int ConstantFunction()
{
  TransferFunctionTable tf;
  tf.Entries.assign(16, glm::vec4(0.25f, 0.5f, 0.75f, 0.3f));
  const double length = 0.7, unit = 0.5;
  const glm::dvec4 s = IntegrateSegment(tf, 0.1, 0.9, length, unit, 8);
  const double alpha = 1.0 - std::pow(1.0 - double(0.3f), length / unit); // entries are float
  int failures = Check(std::abs(s.a - alpha) < 1e-7, "constant: opacity", s.a, alpha);
  failures += Check(std::abs(s.g - 0.5 * alpha) < 1e-7, "constant: premultiplied colour", s.g,
    0.5 * alpha);
  return failures;
}

int RampOpticalDepth()
{
  const TransferFunctionTable tf = Ramp(4096, 0.9);
  const double length = 1.3, unit = 0.8, front = 0.2, back = 0.95;
  double depth = 0.0; // the optical depth along the ramp, fine midpoint rule (64 pieces below)
  const int n = 200000;
  for (int k = 0; k < n; ++k)
  {
    const double u = front + (back - front) * (k + 0.5) / n;
    depth += ExtinctionFromOpacity(0.9 * u, unit) * length / n;
  }
  const double expected = -std::expm1(-depth);
  const double forward = IntegrateSegment(tf, front, back, length, unit, 64).a;
  const double backward = IntegrateSegment(tf, back, front, length, unit, 64).a;
  int failures = Check(std::abs(forward - expected) < 1e-4, "ramp: opacity", forward, expected);
  failures += Check(std::abs(forward - backward) < 1e-12, "ramp: opacity symmetric", backward,
    forward);
  return failures;
}

int TableLayoutAndHalves()
{
  const TransferFunctionTable tf = Ramp(4096, 0.9);
  const int size = 64;
  const double step = 0.6, unit = 0.5;
  const std::vector<glm::vec4> table = ComputePreIntegrationTable(tf, size, step, unit);
  const int f = 10, b = 50; // front value 10/63, back 50/63
  const glm::dvec4 direct = IntegrateSegment(
    tf, f / double(size - 1), b / double(size - 1), step, unit, 2 * (b - f));
  const glm::vec4 entry = table[static_cast<size_t>(b) * size + f];
  int failures =
    Check(std::abs(entry.r - direct.r) < 1e-6, "table: entry (front, back) at [back][front]",
      entry.r, direct.r);
  // Front low (blue, transparent) and back high (red, opaque): the red of the
  // back shows less through its own front than the other way round.
  const glm::vec4 reversed = table[static_cast<size_t>(f) * size + b];
  failures += Check(reversed.r > entry.r, "table: back-to-front order differs", reversed.r, entry.r);
  // A segment equals its halves composited (front to back).
  const double front = f / double(size - 1), back = b / double(size - 1);
  const double middle = 0.5 * (front + back);
  const glm::dvec4 whole = IntegrateSegment(tf, front, back, step, unit, 400);
  const glm::dvec4 near = IntegrateSegment(tf, front, middle, 0.5 * step, unit, 200);
  const glm::dvec4 far = IntegrateSegment(tf, middle, back, 0.5 * step, unit, 200);
  const glm::dvec4 joined = near + (1.0 - near.a) * far;
  failures += Check(std::abs(joined.a - whole.a) < 1e-9 && std::abs(joined.r - whole.r) < 1e-9,
    "halves composite to the whole segment", joined.r, whole.r);
  return failures;
}
} // namespace

int TestPreIntegration(int, char*[])
{
  return raystage_checks::RunTest(
    { ConstantFunction, RampOpticalDepth, TableLayoutAndHalves }, "PASSED");
}
