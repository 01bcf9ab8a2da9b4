#include "RaystageScene.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

namespace raystage_toolkit
{
vtkSmartPointer<vtkRenderWindow> MakeWindow(int width, int height, vtkRenderer** renderer)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0.1, 0.1, 0.15);
  window->AddRenderer(ren);
  if (renderer)
  {
    *renderer = ren;
  }
  return window;
}

vtkSmartPointer<vtkVolume> MakeVolume(vtkVolumeMapper* mapper, vtkVolumeProperty* property)
{
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  return volume;
}

void FrameCamera(vtkRenderer* renderer, double azimuth, double elevation)
{
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(azimuth);
  renderer->GetActiveCamera()->Elevation(elevation);
  renderer->ResetCameraClippingRange();
}

void FrameCameraFromFront(vtkRenderer* renderer, double azimuth, double elevation)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 1);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30);
  FrameCamera(renderer, azimuth, elevation);
}

vtkSmartPointer<vtkGPUVolumeRayCastMapper> MakeStockMapper(
  vtkImageData* image, double sampleDistance)
{
  auto stock = vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>::New();
  stock->SetInputData(image);
  stock->SetAutoAdjustSampleDistances(0);
  stock->SetSampleDistance(sampleDistance);
  return stock;
}

ComparedVolumes MakeComparedVolumes(
  vtkImageData* image, vtkVolumeProperty* property, double samplesPerVoxel)
{
  ComparedVolumes volumes;
  volumes.Raystage = vtkSmartPointer<vtkRaystageMapper>::New();
  volumes.Raystage->SetInputData(image);
  volumes.Raystage->SetSamplingRate(samplesPerVoxel);
  volumes.Stock = MakeStockMapper(image, MinimumSpacing(image) / samplesPerVoxel);
  volumes.RaystageVolume = MakeVolume(volumes.Raystage, property);
  volumes.StockVolume = MakeVolume(volumes.Stock, property);
  return volumes;
}

double MinimumSpacing(vtkImageData* image)
{
  const double* spacing = image->GetSpacing();
  return std::min(spacing[0], std::min(spacing[1], spacing[2]));
}
} // namespace raystage_toolkit
