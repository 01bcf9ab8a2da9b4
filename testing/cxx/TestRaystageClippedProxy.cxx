// A proxy geometry with a clip plane and a crop box, connected through the VTK
// pipeline to the mapper's port 1: the volume shows the cut.
#include "RaystageTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

int TestRaystageClippedProxy(int argc, char* argv[])
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.1, 0.0, 0.0);
  plane->SetNormal(-1.0, -0.3, -0.6);
  vtkNew<vtkPlaneCollection> planes;
  planes->AddItem(plane);
  vtkNew<vtkRaystageProxyGeometry> proxy;
  proxy->SetInputData(image);
  proxy->SetClipPlanes(planes);
  proxy->SetCropBox(0.0, 1.0, 0.1, 1.0, 0.0, 0.85);

  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetProxyGeometryConnection(proxy->GetOutputPort());
  auto window = raystage_test::RenderVolumeScene(mapper, image, 300, 30, 20);
  return !vtkRegressionTestImage(window);
}
