/**
 * @file ReferenceGradientOpacity.h
 * @brief A volume property's gradient opacity for the reference renderer: the
 * continuous form of what VTK's stock GPU ray caster and vtkRaystageMapper draw.
 *
 * The stock mapper multiplies each step's opacity (already corrected for the
 * step length) by the gradient opacity function g at the sample's gradient
 * magnitude; for short steps that is the extinction sigma(v) times g. The
 * magnitude is the stock one, a definition rather than a discretisation (both
 * ray casters read it so): central differences of the trilinear field n / (n - 1)
 * voxels either side along each index axis (the stock cell step), in data units,
 * each divided by twice its axis's spacing and multiplied by the mean spacing;
 * g is read over [0, a quarter of the data range] (Table, entry 0 at 0, the last
 * at Top, linear between, the end value past it). Axis-aligned lattice
 * (Spacing per axis). Plain C++ (GLM).
 */
#ifndef RaystageReferenceGradientOpacity_h
#define RaystageReferenceGradientOpacity_h

#include "ReferenceRenderer.h"

#include <string>
#include <vector>

namespace raystage
{
struct ReferenceGradientOpacity
{
  std::vector<double> Table; ///< g over [0, Top]
  double Top = 1.0;          ///< a quarter of the data range
  glm::dvec3 Spacing{ 1.0 };

  /// The stock gradient magnitude of `values` at index coordinates.
  double Magnitude(const ReferenceVolume& values, const glm::dvec3& index) const;
  /// g at that magnitude.
  double Factor(const ReferenceVolume& values, const glm::dvec3& index) const;
};

/**
 * One value per point through a transfer function, its extinction times the
 * gradient opacity (1 where the opacity's Table is empty).
 */
class ReferenceGradientOpacityClassifier : public ReferenceClassifier
{
public:
  ReferenceGradientOpacityClassifier(ReferenceVolume values, ReferenceTransferFunction function,
    ReferenceGradientOpacity opacity);

  glm::ivec3 GetDimensions() const override;
  std::string Check() const override;
  glm::dvec4 Classify(const glm::dvec3& index) const override;

private:
  ReferenceVolume Values;
  ReferenceTransferFunction Function;
  ReferenceGradientOpacity Opacity;
};
} // namespace raystage

#endif
