// Camera inside the volume: the entry points come from the near-plane cap.
#include "RaystageTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkRaystageMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

int TestRaystageCameraInside(int argc, char* argv[])
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(image);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  auto volume = raystage_test::MakeVolume(mapper, property);
  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(300, 300, &ren);
  ren->AddVolume(volume);
  vtkCamera* camera = ren->GetActiveCamera();
  camera->SetPosition(0.2, -0.3, 0.6);
  camera->SetFocalPoint(0.0, 0.2, -1.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(60);
  camera->SetClippingRange(0.01, 10.0);
  window->Render();
  return !vtkRegressionTestImage(window);
}
