// A Tight proxy leaves out blocks that are invisible under its opacity function.
// Modes that read invisible samples (Average here) must not use it: the mapper
// says so once and draws the box, and its image equals the one without a proxy
// (while the same hull, unmarked, changes it). DVR keeps using the Tight proxy.
// The filter warns that "the crop box and clip planes remove the whole volume"
// only when they do, not when Tight is empty because nothing is visible.
#include "RaystageTestUtilities.h"

#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPolyData.h"
#include "vtkRaystageBoxEntryExit.h"
#include "vtkRaystageEntryExitPoints.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRenderWindow.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
// One ball with zeros around it: a Tight hull is the hull of the ball's
// blocks, and Average (the mean value along each ray, invisible samples
// included) through that hull is brighter than through the box.
vtkSmartPointer<vtkImageData> MakeBall(int n)
{
  return raystage_test::MakeAnalyticVolume(n, [](const double x[3]) {
    const double r = std::sqrt(std::pow(x[0] - 0.2, 2) + std::pow(x[1], 2) + std::pow(x[2], 2));
    return std::max(0.0, 1.0 - r / 0.4);
  });
}

int CheckFilterWarnings(vtkImageData* image)
{
  vtkNew<vtkPiecewiseFunction> nothing; // everything invisible
  nothing->AddPoint(0.0, 0.0);
  nothing->AddPoint(1.0, 0.0);
  vtkNew<vtkRaystageProxyGeometry> proxy;
  proxy->SetInputData(image);
  proxy->TightOn();
  proxy->SetOpacityFunction(nothing);
  raystage_test::ErrorWatcher warnings;
  warnings.WatchWarnings(proxy);
  proxy->Update();
  const int invisibleWarnings = warnings.Count;
  proxy->TightOff();
  proxy->SetCropBox(1.5, 2.0, 0, 1, 0, 1); // a crop box beside the volume
  proxy->Update();
  std::printf("filter warnings: all invisible + Tight %d (expected 0), empty crop box %d "
              "(expected 1): %s\n", invisibleWarnings, warnings.Count - invisibleWarnings,
    warnings.Last.c_str());
  return invisibleWarnings == 0 && warnings.Count == 1 ? 0 : 1;
}
} // namespace

int TestRaystageTightProxyGuard(int, char*[])
{
  auto image = MakeBall(64);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->EmptySpaceSkippingOff();
  mapper->SetCompositingMode(vtkRaystageMapper::AVERAGE);
  auto window = raystage_test::RenderVolumeScene(mapper, image, 160, 0, 0);
  vtkVolume* volume = raystage_test::SceneVolume(window);
  vtkPiecewiseFunction* opacity = volume->GetProperty()->GetScalarOpacity();
  opacity->RemoveAllPoints(); // zero invisible, the faintest ball values opaque
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.02, 0.0);
  opacity->AddPoint(0.05, 0.9);
  opacity->AddPoint(1.0, 0.9);
  auto withoutProxy = raystage_test::Capture(window);

  vtkNew<vtkRaystageProxyGeometry> proxy;
  proxy->SetInputData(image);
  proxy->TightOn();
  proxy->SetOpacityFunction(opacity);
  mapper->SetProxyGeometryConnection(proxy->GetOutputPort());
  raystage_test::ErrorWatcher warnings;
  warnings.WatchWarnings(mapper);
  auto guarded = raystage_test::Capture(window);
  window->Render();
  const int guardWarnings = warnings.Count;
  const std::string mipProvider = mapper->GetLastEntryExitProvider()->GetClassName();
  // What MIP through the hull would give: the same mesh without its mark.
  vtkNew<vtkPolyData> unmarked;
  unmarked->DeepCopy(proxy->GetOutput());
  unmarked->GetFieldData()->RemoveArray(vtkRaystageProxyGeometry::TightHullMarkName());
  mapper->SetProxyGeometryData(unmarked);
  auto throughHull = raystage_test::Capture(window);
  const double hullRmse = raystage_test::RMSE255(throughHull, withoutProxy);
  mapper->SetProxyGeometryConnection(proxy->GetOutputPort());
  const double rmse = raystage_test::RMSE255(guarded, withoutProxy);
  std::printf("Average with a Tight proxy: %d warning(s), provider %s, RMSE to no proxy %.3f/255 "
              "(through the unmarked hull: %.3f/255)\n  %s\n", guardWarnings,
    mipProvider.c_str(), rmse, hullRmse, warnings.Last.c_str());
  int failures = 0;
  if (guardWarnings != 1 || mipProvider != "vtkRaystageBoxEntryExit" || !(rmse < 0.5) ||
    !(hullRmse > 2.0))
  {
    std::printf("FAILED: Average must not use the Tight proxy\n");
    ++failures;
  }
  mapper->SetCompositingMode(vtkRaystageMapper::DVR);
  window->Render();
  const std::string dvrProvider = mapper->GetLastEntryExitProvider()->GetClassName();
  std::printf("DVR with the Tight proxy: provider %s\n", dvrProvider.c_str());
  if (dvrProvider != "vtkRaystageEntryExitPoints")
  {
    std::printf("FAILED: DVR must use the Tight proxy\n");
    ++failures;
  }
  failures += CheckFilterWarnings(image);
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
