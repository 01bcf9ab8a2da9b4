/**
 * @file ReferenceMask.h
 * @brief A mapper's mask input for the reference renderer: the continuous form of
 * what VTK's stock GPU ray caster and vtkRaystageMapper draw with
 * vtkGPUVolumeRayCastMapper::SetMaskInput.
 *
 * The mask's value is read at the nearest point of the volume's lattice.
 * - Binary: where it is 0 or less the volume is empty (no extinction).
 * - Label map: where the rounded value (the label) is above 0 and the blend
 *   factor b is not 0, label l's colour and opacity (Labels[l], the last row for
 *   labels past it) replace the sample's, mixed as (1 - b) * sample + b * label.
 *   Stock reads a label's opacity per sample, not per unit distance, and mixes
 *   step opacities: both are taken over StepLength (the ray caster's sample
 *   distance, world units), converted to and from extinction there.
 * Plain C++ (GLM).
 */
#ifndef RaystageReferenceMask_h
#define RaystageReferenceMask_h

#include "ReferenceRenderer.h"

#include <memory>
#include <string>
#include <vector>

namespace raystage
{
struct ReferenceMask
{
  enum class Kind
  {
    Binary,
    LabelMap
  };
  Kind Type = Kind::Binary;
  ReferenceVolume Values;             ///< the mask on the volume's lattice
  std::vector<ReferenceTransferFunction> Labels; ///< row l: label l (unit distance: StepLength)
  double BlendFactor = 1.0;
  double StepLength = 1.0;
};

/// Another classifier's samples under a mask.
class ReferenceMaskClassifier : public ReferenceClassifier
{
public:
  ReferenceMaskClassifier(std::unique_ptr<ReferenceClassifier> inner, ReferenceMask mask,
    std::vector<double> values);

  glm::ivec3 GetDimensions() const override;
  std::string Check() const override;
  glm::dvec4 Classify(const glm::dvec3& index) const override;

private:
  std::unique_ptr<ReferenceClassifier> Inner;
  ReferenceMask Mask;
  ReferenceVolume Values; ///< the volume's values, for the label functions
};
} // namespace raystage

#endif
