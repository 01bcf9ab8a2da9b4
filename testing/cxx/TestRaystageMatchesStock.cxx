// Raystage against VTK's stock GPU ray caster (what ParaView's "Volume" uses) on
// the same scene, camera and transfer function at 512x512, from outside and with
// the camera inside the volume, and mixed with an opaque sphere: RMSE must stay
// within 8/255. Prints the figures.
#include "RaystageTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>

namespace
{
void Outside(vtkRenderer* ren)
{
  raystage_test::FrameCameraFromFront(ren, 30, 20);
}

} // namespace

int TestRaystageMatchesStock(int, char*[])
{
  const int n = 64;
  auto image = raystage_test::MakeMarschnerLobb(n);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  const auto volumes = raystage_test::MakeComparedVolumes(image, property, 2.0);
  vtkVolume* raystageVolume = volumes.RaystageVolume;
  vtkVolume* stockVolume = volumes.StockVolume;

  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(512, 512, &ren);
  auto sphereActor = raystage_test::MakeSphereActor(0.2, 0.1, 0.85, 0.5, 48);

  int failures = 0;
  for (int view = 0; view < 3; ++view)
  {
    const char* names[] = { "outside", "inside", "with-opaque-sphere" };
    const char* name = names[view];
    ren->RemoveAllViewProps();
    ren->AddVolume(raystageVolume);
    view == 1 ? raystage_test::PlaceCameraInside(ren) : Outside(ren);
    if (view == 2)
    {
      ren->AddActor(sphereActor);
    }
    auto raystageImage = raystage_test::Capture(window);
    const double raystageMs = raystage_test::MillisecondsPerFrame(window, 5);
    ren->RemoveVolume(raystageVolume);
    ren->AddVolume(stockVolume);
    auto stockImage = raystage_test::Capture(window);
    const double stockMs = raystage_test::MillisecondsPerFrame(window, 5);
    const double rmse = raystage_test::RMSE255(raystageImage, stockImage);
    const double background[3] = { 0.1, 0.1, 0.15 };
    const double content = raystage_test::MeanDifferenceFrom(stockImage, background);
    std::printf("%s: RMSE Raystage vs stock = %.3f/255 (image content %.1f/255 from background); "
                "ms/frame Raystage %.1f, stock %.1f (ratio %.2f)\n",
      name, rmse, content, raystageMs, stockMs, raystageMs / stockMs);
    raystage_test::WritePNG(raystageImage, std::string("MatchesStock-raystage-") + name + ".png");
    raystage_test::WritePNG(stockImage, std::string("MatchesStock-stock-") + name + ".png");
    if (!(rmse < 8.0) || content < 5.0)
    {
      std::printf("FAILED: %s view differs from the stock mapper (or is empty)\n", name);
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}
