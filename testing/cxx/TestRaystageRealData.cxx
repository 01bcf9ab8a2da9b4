// Real volumes from ../shared/data (skipped where the folder is absent): each is
// rendered by Raystage and by the stock GPU ray caster with the same transfer
// function and camera; RMSE must stay within 8/255.
#include "RaystageTestUtilities.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cstdio>


int TestRaystageRealData(int, char*[])
{
  const std::string dir = raystage_test::SharedDataDirectory();
  if (dir.empty())
  {
    std::printf("SKIP: ../shared/data is absent\n");
    return 125;
  }
  int failures = 0;
  for (const raystage_test::SharedVolume& shared : raystage_test::LoadSharedVolumes(dir))
  {
    const char* file = shared.Name.c_str();
    vtkImageData* image = shared.Image;
    vtkVolumeProperty* property = shared.Property;

    const auto volumes = raystage_test::MakeComparedVolumes(image, property, 2.0);
    vtkRenderer* ren;
    auto window = raystage_test::MakeWindow(400, 400, &ren);
    ren->AddVolume(volumes.RaystageVolume);
    raystage_test::FrameCamera(ren, 40, 25);
    auto mine = raystage_test::Capture(window);
    const double raystageMs = raystage_test::MillisecondsPerFrame(window, 3);
    ren->RemoveAllViewProps();
    ren->AddVolume(volumes.StockVolume);
    auto theirs = raystage_test::Capture(window);
    const double stockMs = raystage_test::MillisecondsPerFrame(window, 3);
    const double rmse = raystage_test::RMSE255(mine, theirs);
    std::printf("%s: RMSE Raystage vs stock = %.3f/255; ms/frame Raystage %.1f, stock %.1f\n", file,
      rmse, raystageMs, stockMs);
    raystage_test::WritePNG(mine, std::string("RealData-raystage-") + file + ".png");
    raystage_test::WritePNG(theirs, std::string("RealData-stock-") + file + ".png");
    failures += rmse < 8.0 ? 0 : 1;
  }
  return failures == 0 ? 0 : 1;
}
