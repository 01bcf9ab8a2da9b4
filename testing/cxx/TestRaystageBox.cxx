// The plain box proxy: Marschner-Lobb through the default proxy geometry.
#include "RaystageTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkRaystageMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

int TestRaystageBox(int argc, char* argv[])
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(image);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  auto volume = raystage_test::MakeVolume(mapper, property);
  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(300, 300, &ren);
  ren->AddVolume(volume);
  ren->ResetCamera();
  ren->GetActiveCamera()->Azimuth(30);
  ren->GetActiveCamera()->Elevation(20);
  ren->ResetCameraClippingRange();
  window->Render();
  return !vtkRegressionTestImage(window);
}
