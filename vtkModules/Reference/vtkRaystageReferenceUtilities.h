/**
 * @file vtkRaystageReferenceUtilities.h
 * @brief Adapters between VTK and the reference renderer of RaystageCore:
 * float RGBA images to and from vtkImageData and the framebuffer, cameras,
 * transfer functions and volumes.
 *
 * Tests and benchmarks use these to compare vtkRaystageMapper's framebuffer with
 * vtkRaystageReferenceRenderer's output through raystage::CompareImages.
 */
#ifndef vtkRaystageReferenceUtilities_h
#define vtkRaystageReferenceUtilities_h

#include "RaystageReferenceModule.h" // for export macro
#include "vtkSmartPointer.h"         // for return values

// Plain C++ (GLM) API: hidden from VTK's wrapping tools, whose parser would
// otherwise wade through all of GLM (vtkWrapHierarchy ran for many minutes).
#ifndef __VTK_WRAP__

#include "FloatImage.h"        // RaystageCore
#include "ReferenceRenderer.h" // RaystageCore

#include <memory>
#include <string>
#include <vector>

class vtkCamera;
class vtkDataArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkRenderWindow;
class vtkTable;
class vtkVolumeProperty;

namespace vtkRaystageReferenceUtilities
{
/// Row-major vtkMatrix4x4 to column-major glm::dmat4 (null: identity).
RAYSTAGEREFERENCE_EXPORT glm::dmat4 ToGlm(vtkMatrix4x4* matrix);

/**
 * The point scalars of a 2D image as float RGBA: 4 components taken as they are
 * (unsigned char divided by 255), 3 components with alpha 1. False (and `out`
 * empty) for anything else.
 */
RAYSTAGEREFERENCE_EXPORT bool ToFloatImage(vtkImageData* image, raystage::FloatImage& out);

/// A W x H x 1 image with a 4-component float point array "RGBA" (the scalars).
RAYSTAGEREFERENCE_EXPORT vtkSmartPointer<vtkImageData> ToImageData(const raystage::FloatImage& image);

/// 8-bit RGB pixels (3 a pixel, row 0 at the bottom) as an image for vtkPNGWriter.
RAYSTAGEREFERENCE_EXPORT vtkSmartPointer<vtkImageData> ToImageDataRGB8(
  const std::vector<unsigned char>& rgb, int width, int height);

/**
 * The window's back buffer as float RGBA (vtkRenderWindow::GetRGBAPixelData),
 * row 0 at the bottom. Render first. The alpha channel only holds the volume's
 * accumulated opacity when the window has AlphaBitPlanes on and the background
 * alpha is 0.
 */
RAYSTAGEREFERENCE_EXPORT bool ReadFramebuffer(vtkRenderWindow* window, raystage::FloatImage& out);

/**
 * The reference camera of a VTK camera for a width x height image: worldToClip
 * is camera->GetCompositeProjectionTransformMatrix(width / height, -1, 1), as
 * vtkRaystageMapper uses.
 */
RAYSTAGEREFERENCE_EXPORT raystage::ReferenceCamera MakeCamera(
  vtkCamera* camera, int width, int height, vtkMatrix4x4* textureToWorld);

/// Entries of the reference transfer-function table.
constexpr int TransferFunctionTableSize = 65536;

/**
 * Component 0 of the property as a dense table (colour or gray, and scalar
 * opacity) over the union of the functions' ranges, as vtkRaystageMapper builds
 * its (coarser) table; end values hold beyond it.
 */
RAYSTAGEREFERENCE_EXPORT bool MakeTransferFunction(vtkVolumeProperty* property,
  raystage::ReferenceTransferFunction& out, std::string& error);

/**
 * The same for the functions of component `component` and the given unit
 * distance, for values given relative to `offset` (the table's data range
 * moved by -offset: vtkRaystageScalars::ReadRelative's values).
 */
RAYSTAGEREFERENCE_EXPORT bool MakeTransferFunction(vtkVolumeProperty* property, int component,
  double unitDistance, raystage::ReferenceTransferFunction& out, std::string& error,
  double offset = 0.0);

/**
 * Whether vtkRaystageMapper draws every component of `scalars` together
 * (vtkRaystageModuleChoice::ReadsAllComponents, the same rule): 2 or 4
 * dependent components, or 2 to 4 independent ones without a vector mode.
 */
RAYSTAGEREFERENCE_EXPORT bool DrawsAllComponents(
  vtkDataArray* scalars, vtkVolumeProperty* property, int vectorMode);

/**
 * The reference classifier of the components of `scalars` (DrawsAllComponents)
 * as vtkRaystageMapper's multi-component classifications draw them: the
 * values, functions, unit distances and weights the stock mapper reads
 * (raystage::ReferenceComponentClassifier). Null with `error` set if it cannot be made.
 */
RAYSTAGEREFERENCE_EXPORT std::unique_ptr<raystage::ReferenceClassifier> MakeComponentClassifier(
  vtkDataArray* scalars, const int dimensions[3], vtkVolumeProperty* property, std::string& error);

/**
 * The reference classifier of the property's 2D transfer function
 * (raystage::ReferenceTransferFunction2DClassifier) on one value per point
 * of `image` (`values`, x fastest, as vtkRaystageScalars::Read gives them):
 * the value axis over the values' finite range, the image's spacing, and each texel's alpha the opacity over
 * `opacityDistance` (world units). Null with `error` set when the property has
 * no 4-component 2D function or the image is not axis-aligned.
 */
RAYSTAGEREFERENCE_EXPORT std::unique_ptr<raystage::ReferenceClassifier>
MakeTransferFunction2DClassifier(vtkImageData* image, std::vector<double> values,
  vtkVolumeProperty* property, double opacityDistance, std::string& error);

/**
 * One double per point of a 3D image: component `component` of `scalars`, or
 * its magnitude when `magnitude` is set.
 */
RAYSTAGEREFERENCE_EXPORT raystage::ReferenceVolume MakeVolume(
  const int dimensions[3], vtkDataArray* scalars, bool magnitude, int component);
/**
 * The reference trace (raystage::TraceReferenceRay) of the ray of a GPU trace
 * (vtkRaystageMapper::GetLastRayTrace) on the same lattice, added to that table:
 * columns ReferenceScalar and ReferenceAccumulatedR/G/B/A, DiffersFromReference
 * (1 from the first sample whose accumulated RGBA differs by more than
 * `tolerance` in a channel, 0 before) and field data FirstDifferingSample (row,
 * -1: none), LargestDifference and Tolerance. Per-sample DVR of component 0 of
 * `property` over `dataRange`. Returns the first differing row, or -2 with
 * `error` set when the table or the inputs are unusable.
 */
RAYSTAGEREFERENCE_EXPORT int CompareRayTrace(vtkTable* gpuTrace, const raystage::ReferenceVolume& volume,
  vtkVolumeProperty* property, const double dataRange[2], double earlyRayTermination,
  double tolerance, std::string& error);
} // namespace vtkRaystageReferenceUtilities

#endif // __VTK_WRAP__
#endif
// VTK-HeaderTest-Exclude: vtkRaystageReferenceUtilities.h
