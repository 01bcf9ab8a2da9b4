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
  auto window = raystage_test::RenderVolumeScene(mapper, image, 300, 30, 20);
  return !vtkRegressionTestImage(window);
}
