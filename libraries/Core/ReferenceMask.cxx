#include "ReferenceMask.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace raystage
{
ReferenceMaskClassifier::ReferenceMaskClassifier(
  std::unique_ptr<ReferenceClassifier> inner, ReferenceMask mask, std::vector<double> values)
  : Inner(std::move(inner))
  , Mask(std::move(mask))
{
  if (this->Inner)
  {
    this->Values = ReferenceVolume(this->Inner->GetDimensions(), std::move(values));
  }
}

glm::ivec3 ReferenceMaskClassifier::GetDimensions() const
{
  return this->Inner ? this->Inner->GetDimensions() : glm::ivec3(0);
}

std::string ReferenceMaskClassifier::Check() const
{
  if (!this->Inner)
  {
    return "the mask classifier has nothing to mask";
  }
  const std::string inner = this->Inner->Check();
  if (!inner.empty())
  {
    return inner;
  }
  if (!this->Mask.Values.IsValid() || this->Mask.Values.GetDimensions() != this->Inner->GetDimensions())
  {
    return "the mask must have the volume's dimensions";
  }
  if (this->Mask.Type == ReferenceMask::Kind::LabelMap &&
    (this->Mask.Labels.empty() || !this->Values.IsValid() || !(this->Mask.StepLength > 0.0)))
  {
    return "a label map needs a row per label, the volume's values and a step length";
  }
  return "";
}

glm::dvec4 ReferenceMaskClassifier::Classify(const glm::dvec3& index) const
{
  const glm::ivec3 dims = this->Mask.Values.GetDimensions();
  const glm::ivec3 nearest = glm::clamp(glm::ivec3(glm::floor(index + 0.5)), glm::ivec3(0), dims - 1);
  const double m = this->Mask.Values.At(nearest.x, nearest.y, nearest.z);
  if (this->Mask.Type == ReferenceMask::Kind::Binary)
  {
    return m <= 0.0 ? glm::dvec4(0.0) : this->Inner->Classify(index);
  }
  const double label = std::floor(m + 0.5);
  const glm::dvec4 sample = this->Inner->Classify(index);
  if (this->Mask.BlendFactor == 0.0 || label <= 0.0)
  {
    return sample;
  }
  const int last = static_cast<int>(this->Mask.Labels.size()) - 1;
  const int row = static_cast<int>(std::min<double>(label, last));
  glm::dvec4 own = this->Mask.Labels[row].ColorAndExtinction(this->Values.SampleIndex(index));
  const double b = this->Mask.BlendFactor;
  if (b >= 1.0)
  {
    return own;
  }
  // Step opacities over StepLength, mixed, and back to an extinction.
  const double d = this->Mask.StepLength;
  const double a0 = 1.0 - std::exp(-sample.a * d), a1 = 1.0 - std::exp(-own.a * d);
  const double a = std::min(1.0 - 1e-12, (1.0 - b) * a0 + b * a1);
  const glm::dvec3 color = (1.0 - b) * glm::dvec3(sample) + b * glm::dvec3(own);
  return glm::dvec4(color, -std::log(1.0 - a) / d);
}
} // namespace raystage
