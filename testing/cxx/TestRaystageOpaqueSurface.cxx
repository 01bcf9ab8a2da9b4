// A volume mixed with an opaque surface: the sphere's depth shortens the rays.
// The sphere pokes out of the near face of the volume: that cap is bright and
// sharp, the rest of it shows through (or hides behind) the dense volume in front.
#include "RaystageTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkProperty.h"
#include "vtkRaystageMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

int TestRaystageOpaqueSurface(int argc, char* argv[])
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(image);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.3);
  auto volume = raystage_test::MakeVolume(mapper, property);

  auto actor = raystage_test::MakeSphereActor(0.2, 0.1, -0.65, 0.5, 48);
  actor->GetProperty()->SetColor(0.9, 0.9, 0.9);

  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(300, 300, &ren);
  ren->AddVolume(volume);
  ren->AddActor(actor);
  raystage_test::FrameCamera(ren, 160, 10);
  window->Render();
  return !vtkRegressionTestImage(window);
}
