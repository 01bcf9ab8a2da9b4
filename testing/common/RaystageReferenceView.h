/**
 * @file RaystageReferenceView.h
 * @brief The CPU reference's view of a test scene: the reference renderer of
 * a renderer's view, and what per-pixel comparisons of the mapper's depth with
 * raystage::ReferenceOpacityCrossing need.
 */
#ifndef RaystageReferenceView_h
#define RaystageReferenceView_h

#include "ReferenceRenderer.h"

#include "vtkSmartPointer.h"

#include <glm/glm.hpp>

class vtkCamera;
class vtkImageData;
class vtkRaystageReferenceRenderer;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;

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

/**
 * The reference renderer of the image and volume as the renderer shows them
 * (SetFromRenderer), converging automatically from samplesPerVoxel; not
 * updated yet, so that further settings can be made.
 */
vtkSmartPointer<vtkRaystageReferenceRenderer> MakeReferenceOfView(
  vtkImageData* image, vtkVolume* volume, vtkRenderer* renderer, double samplesPerVoxel);
/**
 * A width x height window (MakeWindow) over transparent black with alpha bit
 * planes, so its framebuffer reads as premultiplied RGBA as the reference's
 * output is; its renderer in `renderer`.
 */
vtkSmartPointer<vtkRenderWindow> MakeTransparentWindow(
  int width, int height, vtkRenderer** renderer);

/**
 * The RMSE (1/255) between the window's framebuffer and the reference's
 * output (updated here); 1e9 when either cannot be read or they differ in size.
 */
double FramebufferVsReference(
  vtkRenderWindow* window, vtkRaystageReferenceRenderer* reference);
} // namespace raystage_test

#endif
