#include "ReferenceGradientOpacity.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace raystage
{
double ReferenceGradientOpacity::Magnitude(
  const ReferenceVolume& values, const glm::dvec3& index) const
{
  const glm::ivec3 dims = values.GetDimensions();
  const glm::dvec3 spacing = glm::abs(this->Spacing);
  const double mean = (spacing.x + spacing.y + spacing.z) / 3.0;
  glm::dvec3 gradient(0.0);
  for (int axis = 0; axis < 3; ++axis)
  {
    if (dims[axis] < 2 || !(spacing[axis] > 0.0))
    {
      continue;
    }
    glm::dvec3 step(0.0);
    step[axis] = dims[axis] / (dims[axis] - 1.0); // the stock cell step, in voxels
    const double difference = values.SampleIndex(index + step) - values.SampleIndex(index - step);
    gradient[axis] = difference * mean / (2.0 * spacing[axis]);
  }
  return glm::length(gradient);
}

double ReferenceGradientOpacity::Factor(const ReferenceVolume& values, const glm::dvec3& index) const
{
  const int last = static_cast<int>(this->Table.size()) - 1;
  if (last < 1 || !(this->Top > 0.0))
  {
    return last == 0 ? this->Table[0] : 1.0;
  }
  const double u = std::min(1.0, this->Magnitude(values, index) / this->Top) * last;
  const int i = std::min(last - 1, static_cast<int>(u));
  return this->Table[i] + (u - i) * (this->Table[i + 1] - this->Table[i]);
}

ReferenceGradientOpacityClassifier::ReferenceGradientOpacityClassifier(ReferenceVolume values,
  ReferenceTransferFunction function, ReferenceGradientOpacity opacity)
  : Values(std::move(values))
  , Function(std::move(function))
  , Opacity(std::move(opacity))
{
}

glm::ivec3 ReferenceGradientOpacityClassifier::GetDimensions() const
{
  return this->Values.GetDimensions();
}

std::string ReferenceGradientOpacityClassifier::Check() const
{
  if (!this->Values.IsValid())
  {
    return "the gradient opacity classifier has no values";
  }
  if (!this->Function.IsValid())
  {
    return "the gradient opacity classifier needs a transfer function";
  }
  return "";
}

glm::dvec4 ReferenceGradientOpacityClassifier::Classify(const glm::dvec3& index) const
{
  glm::dvec4 sample = this->Function.ColorAndExtinction(this->Values.SampleIndex(index));
  sample.a *= this->Opacity.Factor(this->Values, index);
  return sample;
}
} // namespace raystage
