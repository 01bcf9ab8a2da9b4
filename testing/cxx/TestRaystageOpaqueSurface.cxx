// A volume mixed with an opaque surface: the sphere's depth shortens the rays.
// The sphere pokes out of the near face of the volume: that cap is bright and
// sharp, the rest of it shows through (or hides behind) the dense volume in front.
#include "RaystageTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRaystageMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

int TestRaystageOpaqueSurface(int argc, char* argv[])
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(image);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.3);
  auto volume = raystage_test::MakeVolume(mapper, property);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0.2, 0.1, -0.65);
  sphere->SetRadius(0.5);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(sphereMapper);
  actor->GetProperty()->SetColor(0.9, 0.9, 0.9);

  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(300, 300, &ren);
  ren->AddVolume(volume);
  ren->AddActor(actor);
  raystage_test::FrameCamera(ren, 160, 10);
  window->Render();
  return !vtkRegressionTestImage(window);
}
