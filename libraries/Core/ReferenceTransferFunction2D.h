/**
 * @file ReferenceTransferFunction2D.h
 * @brief A 2D transfer function (value x gradient magnitude) for the reference
 * renderer: the continuous form of what VTK's stock GPU ray caster and
 * vtkRaystageMapper's TransferFunction2D classification read.
 *
 * The RGBA image is read as both ray casters read it: the whole image spans
 * [0, 1] on both axes (texel centres at (i + 0.5) / width, bilinear, clamped at
 * the edges), x the value normalised over [Lo, Hi] and y VTK's normalised
 * gradient magnitude |grad f| * mean voxel size / (0.25 (Hi - Lo)), with
 * |grad f| in data units per world length from central differences of the
 * trilinear field one voxel each way, times the stock mapper's n / (n - 1)
 * per axis (its difference spans n / (n - 1) voxels). The image is read as
 * given, not resampled to the stock texture size. An axis-aligned lattice
 * (Spacing per axis).
 *
 * The alpha a of a texel is the opacity over OpacityDistance (world units):
 * extinction -ln(1 - a) / OpacityDistance. Which length that is, is the model
 * (vtkRaystageMapper::TransferFunction2DOpacity): the scalar opacity unit
 * distance, or the stock mapper's sample distance (it does not correct a 2D
 * function's opacity, so each of its samples takes the texel's alpha).
 * Plain C++ (GLM).
 */
#ifndef RaystageReferenceTransferFunction2D_h
#define RaystageReferenceTransferFunction2D_h

#include "ReferenceRenderer.h"

#include <string>
#include <vector>

namespace raystage
{
struct ReferenceFunction2D
{
  int Width = 0;
  int Height = 0;
  std::vector<glm::dvec4> Texels; ///< RGBA, x fastest, row 0 at gradient 0
};

class ReferenceTransferFunction2DClassifier : public ReferenceClassifier
{
public:
  ReferenceTransferFunction2DClassifier(ReferenceVolume values, double lo, double hi,
    const glm::dvec3& spacing, ReferenceFunction2D function, double opacityDistance);

  glm::ivec3 GetDimensions() const override;
  std::string Check() const override;
  glm::dvec4 Classify(const glm::dvec3& index) const override;

  /// The texture coordinates (value axis, gradient axis) of a sample, each in [0, 1].
  glm::dvec2 Lookup(const glm::dvec3& index) const;
  /// The function's RGBA at texture coordinates (bilinear over texel centres).
  glm::dvec4 Texture(const glm::dvec2& xy) const;

private:
  /// |grad f| (data units per world length) as the stock mapper's lookup reads it.
  double GradientMagnitude(const glm::dvec3& index) const;

  ReferenceVolume Values;
  double Lo = 0.0;
  double Hi = 1.0;
  glm::dvec3 Spacing{ 1.0 };
  ReferenceFunction2D Function;
  double OpacityDistance = 1.0;
};
} // namespace raystage

#endif
