// TestRaystageBox's scene with a mapper at the stock defaults, as VTK's object factory
// makes it (UseStockDefaults: no jittering, the stock sample distance and ray end): the
// C++ image python.TestRaystageVTKPython.*.autoload/.register hold the factory-made
// vtkGPUVolumeRayCastMapper() of a plain VTK Python script to.
#include "RaystageTestUtilities.h"

#include "vtkImageData.h"
#include "vtkRaystageMapper.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"

int TestRaystageBoxStockDefaults(int argc, char* argv[])
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->UseStockDefaults();
  auto window = raystage_test::RenderVolumeScene(mapper, image, 300, 30, 20);
  return !vtkRegressionTestImage(window);
}
