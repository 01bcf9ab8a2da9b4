#include "AnalyticVolumes.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace raystage
{
double MarschnerLobb(double x, double y, double z, double fM, double alpha)
{
  const double pi = 3.14159265358979323846;
  const double r = std::sqrt(x * x + y * y);
  const double rhoR = std::cos(2.0 * pi * fM * std::cos(pi * r / 2.0));
  return (1.0 - std::sin(pi * z / 2.0) + alpha * (1.0 + rhoR)) / (2.0 * (1.0 + alpha));
}

double ThreeBlobs(const double x[3])
{
  const double centres[3][4] = { { -0.5, -0.4, 0.2, 0.18 }, { 0.45, 0.3, -0.3, 0.22 },
    { 0.1, 0.55, 0.6, 0.12 } };
  double v = 0.0;
  for (const auto& c : centres)
  {
    const double d2 =
      std::pow(x[0] - c[0], 2) + std::pow(x[1] - c[1], 2) + std::pow(x[2] - c[2], 2);
    v += std::exp(-d2 / (2 * c[3] * c[3]));
  }
  return std::max(std::min(v, 1.0) - 0.01, 0.0) / 0.99;
}

std::vector<float> SampleGaussianBlobs(
  const glm::ivec3& dims, const std::vector<GaussianBlob>& blobs)
{
  std::vector<float> values(static_cast<std::size_t>(dims.x) * dims.y * dims.z, 0.0f);
  for (const GaussianBlob& blob : blobs)
  {
    const int reach = static_cast<int>(std::ceil(5.0 * blob.Sigma)); // exp(-12.5): below 1e-5
    const glm::ivec3 lo = glm::max(glm::ivec3(blob.Center) - reach, 0);
    const glm::ivec3 hi = glm::min(glm::ivec3(blob.Center) + reach, dims - 1);
    for (int z = lo.z; z <= hi.z; ++z)
    {
      for (int y = lo.y; y <= hi.y; ++y)
      {
        for (int x = lo.x; x <= hi.x; ++x)
        {
          const glm::dvec3 d = glm::dvec3(x, y, z) - blob.Center;
          float& v = values[(static_cast<std::size_t>(z) * dims.y + y) * dims.x + x];
          const double g = std::exp(-glm::dot(d, d) / (2 * blob.Sigma * blob.Sigma));
          v = std::min(1.0f, v + static_cast<float>(blob.Amplitude * g));
        }
      }
    }
  }
  return values;
}
} // namespace raystage
