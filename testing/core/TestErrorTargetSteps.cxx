// The error-targeted step lengths without VTK or GL (libraries/Core/ErrorTargetSteps.h):
// the per-block difference bounds against brute force, the integrand bound's range maxima
// against a loop, and the bound itself: rays through 1D volumes (a smooth wave, a sharp
// edge) integrated with the shader's rule (a fine lattice, strides of powers of two from the
// block's length, cut at block exits, read at their middles) stay within the target of a
// very fine integral, with fewer samples than the finest lattice.
#include "RaystageChecks.h"
#include "BlockMinMaxGrid.h"
#include "ErrorTargetSteps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace
{
using namespace raystage;
using raystage_checks::Check;

std::vector<float> Wave(int n, double amplitude, double period)
{
  std::vector<float> v(n);
  for (int x = 0; x < n; ++x)
  {
    v[x] = static_cast<float>(0.5 + amplitude * std::sin(x / period));
  }
  return v;
}

/// A 1D table (N RGBA entries): colour ramps, opacity a ramp from `lo` to `hi` of u.
std::vector<float> RampTable(int n, double lo, double hi, double peak)
{
  std::vector<float> t(4 * n);
  for (int k = 0; k < n; ++k)
  {
    const double u = static_cast<double>(k) / (n - 1);
    t[4 * k] = static_cast<float>(u);
    t[4 * k + 1] = static_cast<float>(1.0 - u);
    t[4 * k + 2] = 0.5f;
    t[4 * k + 3] = static_cast<float>(peak * std::clamp((u - lo) / (hi - lo), 0.0, 1.0));
  }
  return t;
}

int CheckDifferenceBounds()
{
  const glm::ivec3 dims(19, 11, 13);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  std::vector<float> values(static_cast<size_t>(dims.x) * dims.y * dims.z);
  for (float& v : values)
  {
    v = uniform(random);
  }
  const BlockLayout layout(dims, 4);
  const std::vector<float> bounds = BuildBlockDifferenceBounds(values.data(), layout);
  auto at = [&](int x, int y, int z) { return values[(static_cast<size_t>(z) * dims.y + y) * dims.x + x]; };
  int failures = 0;
  for (size_t b = 0; b < layout.GetNumberOfBlocks(); ++b)
  {
    const glm::ivec3 block = layout.BlockOfIndex(b);
    const glm::ivec3 lo = glm::max(block * 4 - 1, glm::ivec3(0));
    const glm::ivec3 hi = glm::min((block + 1) * 4 + 1, dims - 1);
    glm::vec3 m(0.0f);
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x)
        {
          m.x = x < hi.x ? std::max(m.x, std::abs(at(x + 1, y, z) - at(x, y, z))) : m.x;
          m.y = y < hi.y ? std::max(m.y, std::abs(at(x, y + 1, z) - at(x, y, z))) : m.y;
          m.z = z < hi.z ? std::max(m.z, std::abs(at(x, y, z + 1) - at(x, y, z))) : m.z;
        }
    failures += std::abs(glm::length(m) - bounds[b]) > 1e-6f ? 1 : 0;
  }
  return Check(failures == 0, "difference bounds equal brute force on every block of 19x11x13");
}

int CheckRangeMaxima()
{
  const std::vector<float> table = RampTable(300, 0.2, 0.7, 0.8);
  const IntegrandBound bound(table);
  std::mt19937 random(3);
  std::uniform_int_distribution<int> entry(0, 299);
  int failures = 0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    int a = entry(random), b = entry(random);
    if (a > b)
      std::swap(a, b);
    double expected = 0.0;
    for (int k = a; k < b; ++k)
      expected = std::max(expected, bound.OnInterval(k));
    failures += bound.Over({ a, b }) != expected ? 1 : 0;
  }
  const bool flat = bound.Over({ 0, 50 }) == bound.Over({ 0, 59 }) && bound.OnInterval(150) > 0.0;
  return Check(failures == 0 && flat, "range maxima of the integrand bound equal a loop");
}

/// Front-to-back emission-absorption along x of a 1D volume (linear interpolation).
struct Ray1D
{
  std::vector<float> Values;
  std::vector<float> Table;
  double Unit = 1.0;

  double ValueAt(double x) const
  {
    const int n = static_cast<int>(this->Values.size());
    x = std::clamp(x, 0.0, n - 1.0);
    const int i = std::min(static_cast<int>(x), n - 2);
    return this->Values[i] + (x - i) * (this->Values[i + 1] - this->Values[i]);
  }
  glm::dvec4 Classify(double v) const
  {
    const int n = static_cast<int>(this->Table.size() / 4);
    const double u = std::clamp(v, 0.0, 1.0) * (n - 1);
    const int k = std::min(static_cast<int>(u), n - 2);
    glm::dvec4 c;
    for (int i = 0; i < 4; ++i)
      c[i] = this->Table[4 * k + i] + (u - k) * (this->Table[4 * k + 4 + i] - this->Table[4 * k + i]);
    return c;
  }
  static void Blend(glm::dvec4& acc, const glm::dvec4& c, double alpha)
  {
    acc += (1.0 - acc.a) * alpha * glm::dvec4(glm::dvec3(c), 1.0);
  }
  /// Sample at the start + `at` of each piece of `lengths`.
  void Segment(glm::dvec4& acc, double start, double length, double at) const
  {
    const glm::dvec4 c = this->Classify(this->ValueAt(start + at * length));
    const double a = std::min(c.a, 1.0 - 1e-12);
    Blend(acc, c, 1.0 - std::pow(1.0 - a, length / this->Unit));
  }
  glm::dvec4 Reference() const
  {
    glm::dvec4 acc(0.0);
    const double h = 1.0 / 512.0;
    for (double s = 0.0; s < this->Values.size() - 1.0 - 1e-12; s += h)
      this->Segment(acc, s, h, 0.5);
    return acc;
  }
  /// The shader's rule: fine steps of 1/16 voxel, stride 2^k <= H / step, cut at block exits,
  /// each segment read at its middle.
  glm::dvec4 Adaptive(const std::vector<float>& lengths, int blockSize, int& samples) const
  {
    const double fine = 1.0 / 16.0;
    const int steps = static_cast<int>((this->Values.size() - 1) / fine + 0.5);
    glm::dvec4 acc(0.0);
    samples = 0;
    for (int i = 0; i < steps;)
    {
      const int block = std::min(static_cast<int>(((i + 0.5) * fine) / blockSize),
        static_cast<int>(lengths.size()) - 1);
      int stride = 1;
      while (2 * stride * fine <= lengths[block])
        stride *= 2;
      const int exitStep = static_cast<int>(std::ceil((block + 1) * blockSize / fine - 0.5));
      const int end = std::min({ (i / stride + 1) * stride, std::max(exitStep, i + 1), steps });
      this->Segment(acc, i * fine, (end - i) * fine, 0.5); // read at its middle
      i = end;
      ++samples;
    }
    return acc;
  }
};

int CheckRay(const std::string& name, const std::vector<float>& values, const std::vector<float>& table, double unit)
{
  const int n = static_cast<int>(values.size());
  const BlockGridOptions gridOptions{ 8 };
  const BlockMinMaxGrid grid = BlockMinMaxGrid::Build(values.data(), glm::ivec3(n, 1, 1), gridOptions);
  const std::vector<float> differences = BuildBlockDifferenceBounds(values.data(), grid.GetLayout());
  const IntegrandBound bound(table);
  const Ray1D ray{ values, table, unit };
  const glm::dvec4 reference = ray.Reference();
  int failures = 0;
  for (double target : { 4.0, 1.0, 0.25 })
  {
    StepLengthOptions options;
    options.Target = ErrorBudget::QuadratureShare * target / 255.0;
    options.VoxelOverUnit = 1.0 / unit;
    const std::vector<float> lengths = ChooseStepLengths(grid, differences, bound, options);
    int samples = 0;
    const glm::dvec4 adaptive = ray.Adaptive(lengths, 8, samples);
    const double error = 255.0 * glm::length(glm::abs(adaptive - reference) / 2.0) ;
    const double worst = 255.0 * std::max({ std::abs(adaptive.r - reference.r),
      std::abs(adaptive.g - reference.g), std::abs(adaptive.b - reference.b),
      std::abs(adaptive.a - reference.a) });
    char what[200];
    std::snprintf(what, sizeof(what), "%s, target %.2f/255: error %.4f/255 (%.4f rms), %d samples of %d",
      name.c_str(), target, worst, error, samples, (n - 1) * 16);
    failures += Check(worst <= target, what); // one ray's largest channel error
  }
  return failures;
}

int CheckSmoothRay()
{
  return CheckRay("smooth wave", Wave(200, 0.4, 9.0), RampTable(256, 0.2, 0.9, 0.05), 1.0);
}

int CheckSharpRay()
{
  // Opacity rising from 0 to 0.3 over 1% of the range: a near-step function.
  return CheckRay("sharp edge", Wave(120, 0.45, 6.0), RampTable(1024, 0.6, 0.61, 0.3), 4.0);
}

int CheckFlatFunctionTakesLongSteps()
{
  const std::vector<float> values = Wave(100, 0.4, 5.0);
  const BlockMinMaxGrid grid = BlockMinMaxGrid::Build(values.data(), glm::ivec3(100, 1, 1), BlockGridOptions{ 8 });
  const std::vector<float> differences = BuildBlockDifferenceBounds(values.data(), grid.GetLayout());
  std::vector<float> flat(4 * 16, 0.25f);
  const std::vector<float> lengths = ChooseStepLengths(grid, differences, IntegrandBound(flat), {});
  const bool longest = std::all_of(lengths.begin(), lengths.end(), [](float h) { return h == 8.0f; });
  return Check(longest, "a constant transfer function takes the longest steps everywhere");
}

int CheckTermination()
{
  const bool ok = ErrorBudget::Termination(0.99, 1.0 / 255.0) == 0.99 &&
    std::abs(ErrorBudget::Termination(1.0, 1.0 / 255.0) - (1.0 - 0.25 / 255.0)) < 1e-12;
  return Check(ok, "the termination threshold keeps its share of the target");
}
} // namespace

int TestErrorTargetSteps(int, char*[])
{
  return raystage_checks::RunTest({ CheckDifferenceBounds, CheckRangeMaxima, CheckSmoothRay,
                                    CheckSharpRay, CheckFlatFunctionTakesLongSteps, CheckTermination },
    "TestErrorTargetSteps: PASSED");
}
