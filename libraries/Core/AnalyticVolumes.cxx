#include "AnalyticVolumes.h"

#include <cmath>

namespace raystage
{
double MarschnerLobb(double x, double y, double z, double fM, double alpha)
{
  const double pi = 3.14159265358979323846;
  const double r = std::sqrt(x * x + y * y);
  const double rhoR = std::cos(2.0 * pi * fM * std::cos(pi * r / 2.0));
  return (1.0 - std::sin(pi * z / 2.0) + alpha * (1.0 + rhoR)) / (2.0 * (1.0 + alpha));
}
} // namespace raystage
