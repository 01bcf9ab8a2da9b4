// RaystageProxyGeometry's Tight option: on a sparse volume the proxy shrinks to
// the hull of the blocks that can be visible, and the mapper's image with that
// proxy equals the image with the plain box (the sample lattice belongs to the
// box, so a proxy never shifts samples).
#include "RaystageTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMassProperties.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRenderWindow.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>

namespace
{
// One ball of radius 0.3 at (0.3, -0.2, 0.1) in [-1,1]^3, zero elsewhere.
vtkSmartPointer<vtkImageData> MakeBall(int n)
{
  return raystage_test::MakeAnalyticVolume(n, [](const double x[3]) {
    const double r =
      std::sqrt(std::pow(x[0] - 0.3, 2) + std::pow(x[1] + 0.2, 2) + std::pow(x[2] - 0.1, 2));
    return std::max(0.0, 1.0 - r / 0.3);
  });
}

double EnclosedVolume(vtkPolyData* mesh)
{
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(mesh);
  mass->Update();
  return mass->GetVolume();
}
} // namespace

int TestRaystageTightProxy(int, char*[])
{
  auto image = MakeBall(64);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->EmptySpaceSkippingOff(); // the proxy alone
  auto window = raystage_test::RenderVolumeScene(mapper, image, 160, 30, 20);
  vtkVolume* volume = raystage_test::SceneVolume(window);
  auto box = raystage_test::Capture(window);

  vtkNew<vtkRaystageProxyGeometry> proxy;
  proxy->SetInputData(image);
  proxy->Update();
  const double boxVolume = EnclosedVolume(proxy->GetOutput());
  proxy->TightOn();
  proxy->SetOpacityFunction(volume->GetProperty()->GetScalarOpacity());
  proxy->Update();
  const double tightVolume = EnclosedVolume(proxy->GetOutput());
  mapper->SetProxyGeometryConnection(proxy->GetOutputPort());
  auto tight = raystage_test::Capture(window);
  const double rmse = raystage_test::RMSE255(tight, box);
  std::printf("proxy volume: box %.3f, tight %.3f (%.1f%%); image RMSE tight vs box %.3f/255\n",
    boxVolume, tightVolume, 100.0 * tightVolume / boxVolume, rmse);
  const bool ok = tightVolume < 0.25 * boxVolume && tightVolume > 0.0 && rmse < 0.5;
  std::printf("%s\n", ok ? "PASSED" : "FAILED: the tight proxy must be small and exact");
  return ok ? 0 : 1;
}
