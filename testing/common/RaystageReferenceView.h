/**
 * @file RaystageReferenceView.h
 * @brief The CPU reference's view of a test scene, for per-pixel comparisons
 * of the mapper's depth with raystage::ReferenceOpacityCrossing.
 */
#ifndef RaystageReferenceView_h
#define RaystageReferenceView_h

#include "ReferenceRenderer.h"

#include <glm/glm.hpp>

class vtkCamera;
class vtkImageData;

namespace raystage_test
{
/**
 * An image's point scalars (component 0) as a reference volume, and the
 * reference camera of a VTK camera at width x height pixels.
 */
struct ReferenceView
{
  raystage::ReferenceVolume Values;
  raystage::ReferenceCamera Camera;
  /// Texture coordinates to voxels along each axis (dimensions - 1).
  glm::dvec3 ToIndex{ 0.0 };

  /// The texture position of window depth d (0 near, 1 far) at pixel (x, y).
  glm::dvec3 DepthToTexture(int x, int y, double d) const;
  /// The distance from a to b in voxels, in steps of stepVoxels.
  double Steps(const glm::dvec3& a, const glm::dvec3& b, double stepVoxels) const;
};

ReferenceView MakeReferenceView(vtkImageData* image, vtkCamera* camera, int width, int height);
} // namespace raystage_test

#endif
