// vtkVolumeMapper's cropping (what ParaView's Volume and Raystage share as
// "Cropping"): the central sub-volume between the cropping region planes
// (data coordinates) is drawn, as VTK's stock GPU ray caster draws it, on a
// volume with an origin and non-unit spacing.
// Region flags other than the sub-volume are reported once and ignored.
#include "RaystageTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <cstdio>

int TestRaystageCropping(int, char*[])
{
  auto image = raystage_test::MakeMarschnerLobb(48);
  image->SetOrigin(0.5, -1.0, 2.0);
  image->SetSpacing(0.02, 0.05, 0.04);
  double bounds[6];
  image->GetBounds(bounds);
  // Keep the middle of x, the upper 60% of y and the lower 70% of z (data coordinates).
  const double planes[6] = { bounds[0] + 0.25 * (bounds[1] - bounds[0]),
    bounds[0] + 0.75 * (bounds[1] - bounds[0]), bounds[2] + 0.4 * (bounds[3] - bounds[2]),
    bounds[3], bounds[4], bounds[4] + 0.7 * (bounds[5] - bounds[4]) };
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  auto volumes = raystage_test::MakeComparedVolumes(image, property, 2.0);
  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(256, 256, &ren);
  auto whole = raystage_test::CaptureAlone(window, ren, volumes.RaystageVolume);
  for (vtkVolumeMapper* mapper : { static_cast<vtkVolumeMapper*>(volumes.Raystage),
         static_cast<vtkVolumeMapper*>(volumes.Stock) })
  {
    mapper->CroppingOn();
    mapper->SetCroppingRegionPlanes(planes);
    mapper->SetCroppingRegionFlagsToSubVolume();
  }
  auto cropped = raystage_test::CaptureAlone(window, ren, volumes.RaystageVolume);
  auto stock = raystage_test::CaptureAlone(window, ren, volumes.StockVolume);
  const double rmse = raystage_test::RMSE255(cropped, stock);
  const double change = raystage_test::RMSE255(cropped, whole);
  raystage_test::WritePNG(cropped, "Cropping-raystage.png");
  raystage_test::WritePNG(stock, "Cropping-stock.png");
  std::printf("sub-volume cropping: RMSE Raystage vs stock %.3f/255; cropped vs whole %.3f/255\n",
    rmse, change);
  int failures = !(rmse < 3.0) || !(change > 5.0) ? 1 : 0;

  raystage_test::ErrorWatcher warnings;
  warnings.WatchWarnings(volumes.Raystage);
  volumes.Raystage->SetCroppingRegionFlagsToFence();
  auto fence = raystage_test::CaptureAlone(window, ren, volumes.RaystageVolume);
  window->Render();
  const double fenceToWhole = raystage_test::RMSE255(fence, whole);
  std::printf("fence flags: %d warning(s), drawn whole (RMSE %.3f/255)\n", warnings.Count,
    fenceToWhole);
  failures += warnings.Count == 1 && fenceToWhole < 0.5 ? 0 : 1;
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
