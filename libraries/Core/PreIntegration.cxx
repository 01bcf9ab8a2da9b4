#include "PreIntegration.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace raystage
{
glm::dvec4 TransferFunctionTable::Lookup(double u) const
{
  if (this->Entries.empty())
  {
    return glm::dvec4(0.0);
  }
  const double x = std::min(std::max(u, 0.0), 1.0) * (this->Entries.size() - 1);
  const size_t i = std::min(static_cast<size_t>(x), this->Entries.size() - 1);
  const size_t j = std::min(i + 1, this->Entries.size() - 1);
  const double w = x - static_cast<double>(i);
  return glm::mix(glm::dvec4(this->Entries[i]), glm::dvec4(this->Entries[j]), w);
}

double ExtinctionFromOpacity(double opacity, double unitDistance)
{
  // 1 - 1e-7 keeps tau finite (about 16 per unit distance): opaque to 7 digits.
  const double a = std::min(std::max(opacity, 0.0), 1.0 - 1e-7);
  return -std::log1p(-a) / unitDistance;
}

glm::dvec4 IntegrateSegment(const TransferFunctionTable& tf, double front, double back,
  double stepLength, double unitDistance, int subSteps)
{
  // Midpoint rule over subSteps pieces; each piece is exact for constant
  // colour and extinction, so the error is that of resolving c(s) and tau(s).
  const double h = stepLength / subSteps;
  double transmittance = 1.0;
  glm::dvec3 color(0.0);
  for (int k = 0; k < subSteps; ++k)
  {
    const double s = front + (back - front) * (k + 0.5) / subSteps;
    const glm::dvec4 c = tf.Lookup(s);
    const double alpha = 1.0 - std::exp(-ExtinctionFromOpacity(c.a, unitDistance) * h);
    color += transmittance * alpha * glm::dvec3(c);
    transmittance *= 1.0 - alpha;
  }
  return glm::dvec4(color, 1.0 - transmittance);
}

std::vector<glm::vec4> ComputePreIntegrationTable(
  const TransferFunctionTable& tf, int size, double stepLength, double unitDistance)
{
  std::vector<glm::vec4> table(static_cast<size_t>(size) * size);
  auto fillRows = [&](int firstRow, int rowStep) {
    for (int b = firstRow; b < size; b += rowStep)
    {
      for (int f = 0; f < size; ++f)
      {
        const double front = static_cast<double>(f) / (size - 1);
        const double back = static_cast<double>(b) / (size - 1);
        // Two pieces per table entry the segment crosses, at least four: the
        // table cannot resolve the transfer function more finely than that.
        const int subSteps =
          std::max(4, static_cast<int>(std::ceil(2.0 * std::abs(b - f))));
        table[static_cast<size_t>(b) * size + f] =
          glm::vec4(IntegrateSegment(tf, front, back, stepLength, unitDistance, subSteps));
      }
    }
  };
  const int threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t)
  {
    workers.emplace_back(fillRows, t, threads);
  }
  fillRows(0, threads);
  for (auto& worker : workers)
  {
    worker.join();
  }
  return table;
}
} // namespace raystage
