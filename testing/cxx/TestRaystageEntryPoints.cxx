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
  mapper->SetProxyGeometryConnection(proxy->GetOutputPort());
  mapper->SetDebugOutput(vtkRaystageMapper::ENTRY_POINTS);
  auto window = raystage_test::RenderVolumeScene(mapper, image, 300, 35, 25);
  return !vtkRegressionTestImage(window);
}
