#include "ReferenceTransferFunction2D.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace raystage
{
ReferenceTransferFunction2DClassifier::ReferenceTransferFunction2DClassifier(
  ReferenceVolume values, double lo, double hi, const glm::dvec3& spacing,
  ReferenceFunction2D function, double opacityDistance)
  : Values(std::move(values))
  , Lo(lo)
  , Hi(hi)
  , Spacing(glm::abs(spacing))
  , Function(std::move(function))
  , OpacityDistance(opacityDistance)
{
}

glm::ivec3 ReferenceTransferFunction2DClassifier::GetDimensions() const
{
  return this->Values.GetDimensions();
}

std::string ReferenceTransferFunction2DClassifier::Check() const
{
  if (!this->Values.IsValid())
  {
    return "the 2D classifier has no values";
  }
  if (this->Function.Width < 1 || this->Function.Height < 1 ||
    this->Function.Texels.size() !=
      static_cast<std::size_t>(this->Function.Width) * this->Function.Height)
  {
    return "the 2D function is not a width x height RGBA image";
  }
  if (!(this->OpacityDistance > 0.0) || !(this->Hi > this->Lo) ||
    !(this->Spacing.x > 0 && this->Spacing.y > 0 && this->Spacing.z > 0))
  {
    return "the 2D classifier needs a positive opacity distance, range and spacing";
  }
  return "";
}

double ReferenceTransferFunction2DClassifier::GradientMagnitude(const glm::dvec3& index) const
{
  const glm::ivec3 dims = this->Values.GetDimensions();
  glm::dvec3 gradient(0.0);
  for (int axis = 0; axis < 3; ++axis)
  {
    if (dims[axis] < 2)
    {
      continue;
    }
    glm::dvec3 step(0.0);
    step[axis] = 1.0;
    const double difference =
      this->Values.SampleIndex(index + step) - this->Values.SampleIndex(index - step);
    const double span = dims[axis] / (dims[axis] - 1.0); // the stock mapper's wider difference
    gradient[axis] = span * difference / (2.0 * this->Spacing[axis]);
  }
  return glm::length(gradient);
}

glm::dvec2 ReferenceTransferFunction2DClassifier::Lookup(const glm::dvec3& index) const
{
  const double range = this->Hi - this->Lo;
  const double meanVoxel = (this->Spacing.x + this->Spacing.y + this->Spacing.z) / 3.0;
  const double x = (this->Values.SampleIndex(index) - this->Lo) / range;
  const double y = this->GradientMagnitude(index) * meanVoxel / (0.25 * range);
  return glm::clamp(glm::dvec2(x, y), 0.0, 1.0);
}

glm::dvec4 ReferenceTransferFunction2DClassifier::Texture(const glm::dvec2& xy) const
{
  const int w = this->Function.Width, h = this->Function.Height;
  const double u = std::min(w - 1.0, std::max(0.0, xy.x * w - 0.5));
  const double v = std::min(h - 1.0, std::max(0.0, xy.y * h - 0.5));
  const int i = std::min(w - 2, static_cast<int>(u)), j = std::min(h - 2, static_cast<int>(v));
  const int i0 = std::max(0, i), j0 = std::max(0, j);
  const int i1 = std::min(w - 1, i0 + 1), j1 = std::min(h - 1, j0 + 1);
  const double fu = u - i0, fv = v - j0;
  auto at = [&](int x, int y) { return this->Function.Texels[static_cast<std::size_t>(y) * w + x]; };
  return glm::mix(glm::mix(at(i0, j0), at(i1, j0), fu), glm::mix(at(i0, j1), at(i1, j1), fu), fv);
}

glm::dvec4 ReferenceTransferFunction2DClassifier::Classify(const glm::dvec3& index) const
{
  const glm::dvec4 rgba = glm::clamp(this->Texture(this->Lookup(index)), 0.0, 1.0);
  return glm::dvec4(glm::dvec3(rgba),
    ReferenceTransferFunction::Extinction(rgba.a, this->OpacityDistance));
}
} // namespace raystage
