// Debug view of the entry-point stage for a clipped proxy: each pixel shows the
// texture coordinate where its ray enters (the cut face is a cap).
#include "RaystageTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkPlane.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

int TestRaystageEntryPoints(int argc, char* argv[])
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  vtkNew<vtkRaystageProxyGeometry> proxy;
  proxy->SetInputData(image);
  proxy->UseClipPlaneOn();
  proxy->GetClipPlane()->SetOrigin(0, 0, 0);
  proxy->GetClipPlane()->SetNormal(-1, -1, -1);

  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetProxyGeometryConnection(proxy->GetOutputPort());
  mapper->SetDebugOutput(vtkRaystageMapper::ENTRY_POINTS);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  auto volume = raystage_test::MakeVolume(mapper, property);
  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(300, 300, &ren);
  ren->AddVolume(volume);
  ren->ResetCamera();
  ren->GetActiveCamera()->Azimuth(35);
  ren->GetActiveCamera()->Elevation(25);
  ren->ResetCameraClippingRange();
  window->Render();
  return !vtkRegressionTestImage(window);
}
