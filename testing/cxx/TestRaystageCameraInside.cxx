// Camera inside the volume: the entry points come from the near-plane cap.
#include "RaystageTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkRaystageMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRendererCollection.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

int TestRaystageCameraInside(int argc, char* argv[])
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  vtkNew<vtkRaystageMapper> mapper;
  auto window = raystage_test::RenderVolumeScene(mapper, image, 300, 0, 0);
  raystage_test::PlaceCameraInside(window->GetRenderers()->GetFirstRenderer());
  window->Render();
  return !vtkRegressionTestImage(window);
}
