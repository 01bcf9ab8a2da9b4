#include "RaystageReferenceView.h"

#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"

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
} // namespace raystage_test
