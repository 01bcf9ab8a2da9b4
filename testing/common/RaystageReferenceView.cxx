#include "RaystageReferenceView.h"

#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include "ImageMetrics.h"
#include "RaystageTestUtilities.h"

namespace raystage_test
{
glm::dvec3 ReferenceView::DepthToTexture(int x, int y, double d) const
{
  const glm::dvec4 ndc((x + 0.5) / this->Camera.Width * 2.0 - 1.0,
    (y + 0.5) / this->Camera.Height * 2.0 - 1.0, 2.0 * d - 1.0, 1.0);
  const glm::dvec4 h = this->Camera.ClipToTexture * ndc;
  return glm::dvec3(h) / h.w;
}

double ReferenceView::Steps(const glm::dvec3& a, const glm::dvec3& b, double stepVoxels) const
{
  return glm::length((a - b) * this->ToIndex) / stepVoxels;
}

ReferenceView MakeReferenceView(vtkImageData* image, vtkCamera* camera, int width, int height)
{
  namespace ref = vtkRaystageReferenceUtilities;
  ReferenceView view;
  int dims[3];
  image->GetDimensions(dims);
  view.Values = ref::MakeVolume(dims, image->GetPointData()->GetScalars(), false, 0);
  vtkNew<vtkMatrix4x4> textureToWorld;
  vtkRaystageProxyGeometry::ComputeTextureToData(image, textureToWorld);
  view.Camera = ref::MakeCamera(camera, width, height, textureToWorld);
  view.ToIndex = glm::dvec3(dims[0] - 1, dims[1] - 1, dims[2] - 1);
  return view;
}

vtkSmartPointer<vtkRaystageReferenceRenderer> MakeReferenceOfView(
  vtkImageData* image, vtkVolume* volume, vtkRenderer* renderer, double samplesPerVoxel)
{
  auto reference = vtkSmartPointer<vtkRaystageReferenceRenderer>::New();
  reference->SetInputData(image);
  reference->SetVolume(volume);
  reference->SetFromRenderer(renderer);
  reference->SetSamplesPerVoxel(samplesPerVoxel);
  reference->AutomaticConvergenceOn();
  return reference;
}
vtkSmartPointer<vtkRenderWindow> MakeTransparentWindow(
  int width, int height, vtkRenderer** renderer)
{
  auto window = MakeWindow(width, height, renderer);
  window->SetAlphaBitPlanes(1);
  (*renderer)->SetBackground(0, 0, 0);
  (*renderer)->SetBackgroundAlpha(0.0);
  return window;
}

double FramebufferVsReference(vtkRenderWindow* window, vtkRaystageReferenceRenderer* reference)
{
  raystage::FloatImage framebuffer, expected;
  reference->Update();
  if (!vtkRaystageReferenceUtilities::ReadFramebuffer(window, framebuffer) ||
    !vtkRaystageReferenceUtilities::ToFloatImage(reference->GetOutput(), expected))
  {
    return 1e9;
  }
  const raystage::ImageComparison all = raystage::CompareImages(framebuffer, expected);
  return all.Valid ? 255.0 * all.RMSE : 1e9;
}
} // namespace raystage_test
