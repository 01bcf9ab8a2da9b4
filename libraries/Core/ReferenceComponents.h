/**
 * @file ReferenceComponents.h
 * @brief Several components of a volume drawn together, for the reference
 * renderer: the continuous (emission-absorption) form of what VTK's stock GPU
 * ray caster and vtkRaystageMapper's multi-component classifications draw.
 *
 * - DependentRGBA: colour = components 0-2 (given as the values the stock
 *   mapper reads, clamped to [0, 1]), extinction = component 3's function.
 * - LuminanceAlpha: colour of component 0's function, extinction of component 1's.
 * - Independent: component i gives colour c_i and extinction s_i through its
 *   own function; the stock mixing, sum(c a w) and sum(a^2) / sum(a w) of the
 *   step opacities a, is in the limit of short steps an extinction
 *   sum(s_i^2) / sum(s_i w_i) and an emission sum(c_i s_i w_i), over the
 *   components of weight w_i > 0.
 *
 * Each component's value is clamped to [Lo, Hi] before its function (the
 * stock mapper's tables span the component's data range). Plain C++ (GLM).
 */
#ifndef RaystageReferenceComponents_h
#define RaystageReferenceComponents_h

#include "ReferenceRenderer.h"

#include <string>
#include <vector>

namespace raystage
{
/// One component: its values on the lattice and its function (own unit distance).
struct ReferenceComponent
{
  ReferenceVolume Values;
  ReferenceTransferFunction Function;
  double Weight = 1.0;
  double Lo = -1e300; ///< values are clamped to [Lo, Hi] before the function
  double Hi = 1e300;
};

enum class ReferenceComponentMode
{
  DependentRGBA,  ///< 4 components
  LuminanceAlpha, ///< 2 components
  Independent     ///< 2 to 4 components
};

class ReferenceComponentClassifier : public ReferenceClassifier
{
public:
  ReferenceComponentClassifier(
    ReferenceComponentMode mode, std::vector<ReferenceComponent> components);

  glm::ivec3 GetDimensions() const override;
  std::string Check() const override;
  glm::dvec4 Classify(const glm::dvec3& index) const override;

private:
  /// Component i's function at its clamped value there.
  glm::dvec4 Through(int i, const glm::dvec3& index) const;
  glm::dvec4 Mix(const glm::dvec3& index) const;

  ReferenceComponentMode Mode;
  std::vector<ReferenceComponent> Components;
};
} // namespace raystage

#endif
