#include "ReferenceComponents.h"

#include <algorithm>
#include <utility>

namespace raystage
{
ReferenceComponentClassifier::ReferenceComponentClassifier(
  ReferenceComponentMode mode, std::vector<ReferenceComponent> components)
  : Mode(mode)
  , Components(std::move(components))
{
}

glm::ivec3 ReferenceComponentClassifier::GetDimensions() const
{
  return this->Components.empty() ? glm::ivec3(0) : this->Components[0].Values.GetDimensions();
}

std::string ReferenceComponentClassifier::Check() const
{
  const size_t n = this->Components.size();
  const bool counted = this->Mode == ReferenceComponentMode::DependentRGBA
    ? n == 4
    : (this->Mode == ReferenceComponentMode::LuminanceAlpha ? n == 2 : n >= 2 && n <= 4);
  if (!counted)
  {
    return "the component mode does not take " + std::to_string(n) + " components";
  }
  for (const ReferenceComponent& c : this->Components)
  {
    if (!c.Values.IsValid() || c.Values.GetDimensions() != this->GetDimensions())
    {
      return "a component is empty or its values do not match the dimensions";
    }
  }
  const bool dependent = this->Mode != ReferenceComponentMode::Independent;
  for (size_t i = 0; i < n; ++i)
  {
    // Dependent RGBA reads no function for its colour components.
    const bool read = !dependent || this->Mode == ReferenceComponentMode::LuminanceAlpha ||
      i == n - 1;
    if (read && !this->Components[i].Function.IsValid())
    {
      return "the transfer function of component " + std::to_string(i) + " is empty";
    }
  }
  return std::string();
}

glm::dvec4 ReferenceComponentClassifier::Through(int i, const glm::dvec3& index) const
{
  const ReferenceComponent& c = this->Components[i];
  const double v = std::min(std::max(c.Values.SampleIndex(index), c.Lo), c.Hi);
  return c.Function.ColorAndExtinction(v);
}

glm::dvec4 ReferenceComponentClassifier::Mix(const glm::dvec3& index) const
{
  glm::dvec3 emission(0.0);
  double weighted = 0.0, squares = 0.0;
  for (size_t i = 0; i < this->Components.size(); ++i)
  {
    const glm::dvec4 e = this->Through(static_cast<int>(i), index);
    const double w = this->Components[i].Weight;
    weighted += e.a * w;
    if (w > 0.0)
    {
      emission += glm::dvec3(e) * e.a * w;
      squares += e.a * e.a;
    }
  }
  const double extinction = weighted > 0.0 ? squares / weighted : 0.0;
  return extinction > 0.0 ? glm::dvec4(emission / extinction, extinction) : glm::dvec4(0.0);
}

glm::dvec4 ReferenceComponentClassifier::Classify(const glm::dvec3& index) const
{
  switch (this->Mode)
  {
    case ReferenceComponentMode::DependentRGBA:
    {
      glm::dvec3 rgb;
      for (int c = 0; c < 3; ++c)
      {
        rgb[c] = std::min(std::max(this->Components[c].Values.SampleIndex(index), 0.0), 1.0);
      }
      return glm::dvec4(rgb, this->Through(3, index).a);
    }
    case ReferenceComponentMode::LuminanceAlpha:
      return glm::dvec4(glm::dvec3(this->Through(0, index)), this->Through(1, index).a);
    default:
      return this->Mix(index);
  }
}
} // namespace raystage
