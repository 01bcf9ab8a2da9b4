// Translucent surfaces in a volume, against VTK's stock GPU ray caster in the
// same window: one sphere at opacity 0.4, and three overlapping spheres at
// different depths and opacities, with the renderer's depth peeling for volumes
// on (vtkDualDepthPeelingPass draws the volume between the peeled layers) and
// off (the volume over the translucent geometry). RMSE must stay within
// 2/255 in each case, and peeling must change the stock image (the scene
// intermixes). A compositing whose rays cannot be cut at the layers (MIP) is
// warned about once under peeling and drawn whole behind them: near the stock
// MIP without peeling where no sphere covers the volume. Prints the figures.
#include "RaystageTestUtilities.h"

#include "vtkActor.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
struct Sphere
{
  double Center[3];
  double Radius;
  double Opacity;
  double Color[3];
};

// The spheres of a scene: one, or three at different depths (from the camera
// at +z, orbited) that overlap in the image and cut the volume's surface.
std::vector<vtkSmartPointer<vtkActor>> MakeSpheres(bool three)
{
  std::vector<Sphere> spheres = { { { 0.0, 0.0, 0.1 }, 0.55, 0.4, { 1.0, 0.9, 0.2 } } };
  if (three)
  {
    spheres.push_back({ { 0.35, 0.3, 0.75 }, 0.4, 0.3, { 0.1, 0.9, 0.3 } });
    spheres.push_back({ { -0.4, -0.25, -0.6 }, 0.5, 0.6, { 0.8, 0.2, 1.0 } });
  }
  std::vector<vtkSmartPointer<vtkActor>> actors;
  for (const Sphere& s : spheres)
  {
    auto actor = raystage_test::MakeSphereActor(s.Center[0], s.Center[1], s.Center[2], s.Radius, 48);
    actor->GetProperty()->SetColor(s.Color[0], s.Color[1], s.Color[2]);
    actor->GetProperty()->SetOpacity(s.Opacity);
    actors.push_back(actor);
  }
  return actors;
}

// The window's image with only `volume` and the actors in view.
vtkSmartPointer<vtkImageData> CaptureWith(vtkRenderWindow* window, vtkRenderer* ren,
  vtkVolume* volume, const std::vector<vtkSmartPointer<vtkActor>>& actors)
{
  ren->RemoveAllViewProps();
  ren->AddVolume(volume);
  for (const auto& actor : actors)
  {
    ren->AddActor(actor);
  }
  return raystage_test::Capture(window);
}

// Depth peeling for volumes on with at most `peels` peels (what is left after them is
// alpha blended), or off.
void UsePeeling(vtkRenderer* ren, bool on, int peels = 4)
{
  ren->SetUseDepthPeeling(on);
  ren->SetUseDepthPeelingForVolumes(on);
  ren->SetMaximumNumberOfPeels(peels);
  ren->SetOcclusionRatio(0.0);
}

// Raystage against stock for one scene and peeling setting (peels: 0 for peeling off);
// false if they differ.
bool CompareScene(vtkRenderWindow* window, vtkRenderer* ren,
  const raystage_test::ComparedVolumes& volumes, bool three, int peels,
  vtkSmartPointer<vtkImageData>& stock)
{
  const auto actors = MakeSpheres(three);
  UsePeeling(ren, peels > 0, peels);
  auto raystage = CaptureWith(window, ren, volumes.RaystageVolume, actors);
  const double raystageMs = raystage_test::MillisecondsPerFrame(window, 3);
  stock = CaptureWith(window, ren, volumes.StockVolume, actors);
  const double stockMs = raystage_test::MillisecondsPerFrame(window, 3);
  const double rmse = raystage_test::RMSE255(raystage, stock);
  const std::string name = std::string(three ? "three-spheres" : "one-sphere") +
    (peels == 0 ? "-unpeeled" : peels == 1 ? "-one-peel" : "-peeled");
  std::printf("%s: RMSE Raystage vs stock = %.3f/255; ms/frame Raystage %.1f, stock %.1f\n",
    name.c_str(), rmse, raystageMs, stockMs);
  raystage_test::WritePNG(raystage, "TranslucentSurfaces-raystage-" + name + ".png");
  raystage_test::WritePNG(stock, "TranslucentSurfaces-stock-" + name + ".png");
  if (!(rmse < 2.0))
  {
    std::printf("FAILED: %s differs from the stock mapper by more than 2/255\n", name.c_str());
    return false;
  }
  return true;
}

// RMSE (1/255) of a and b over the pixels where `cover` shows its background (its corner's colour).
double RMSEWhereUncovered(vtkImageData* a, vtkImageData* b, vtkImageData* cover)
{
  vtkDataArray* pa = a->GetPointData()->GetScalars();
  vtkDataArray* pb = b->GetPointData()->GetScalars();
  vtkDataArray* pc = cover->GetPointData()->GetScalars();
  double sum = 0.0;
  vtkIdType count = 0;
  for (vtkIdType t = 0; t < pc->GetNumberOfTuples(); ++t)
  {
    bool background = true;
    for (int c = 0; c < 3; ++c)
    {
      background = background && std::abs(pc->GetComponent(t, c) - pc->GetComponent(0, c)) < 1.0;
    }
    for (int c = 0; background && c < 3; ++c, ++count)
    {
      const double d = pa->GetComponent(t, c) - pb->GetComponent(t, c);
      sum += d * d;
    }
  }
  return count ? std::sqrt(sum / static_cast<double>(count)) : 1e9;
}

// MIP under peeling: one warning in two frames, and the volume drawn whole.
bool CheckUnpeelable(vtkRenderWindow* window, vtkRenderer* ren,
  const raystage_test::ComparedVolumes& volumes)
{
  raystage_test::ErrorWatcher warnings;
  warnings.WatchWarnings(volumes.Raystage);
  volumes.Raystage->SetCompositingMode(vtkRaystageMapper::MIP);
  volumes.Stock->SetBlendModeToMaximumIntensity();
  const std::vector<vtkSmartPointer<vtkActor>> none;
  UsePeeling(ren, false);
  auto stockAlone = CaptureWith(window, ren, volumes.StockVolume, none);
  const auto sphere = MakeSpheres(false);
  ren->RemoveAllViewProps();
  ren->AddActor(sphere[0]);
  auto cover = raystage_test::Capture(window);
  UsePeeling(ren, true);
  auto peeled = CaptureWith(window, ren, volumes.RaystageVolume, sphere);
  window->Render();
  // Where the sphere does not cover it, the volume alone.
  const double rmse = RMSEWhereUncovered(peeled, stockAlone, cover);
  std::printf("MIP under peeling: %d warning(s) (%s); RMSE vs stock MIP alone away from the "
              "sphere %.3f/255\n",
    warnings.Count, warnings.Last.c_str(), rmse);
  raystage_test::WritePNG(peeled, "TranslucentSurfaces-raystage-mip-peeled.png");
  volumes.Raystage->SetCompositingMode(vtkRaystageMapper::DVR);
  volumes.Stock->SetBlendModeToComposite();
  if (warnings.Count != 1 || !(rmse < 2.0))
  {
    std::printf("FAILED: MIP under peeling is not one warning and the whole volume\n");
    return false;
  }
  return true;
}
} // namespace

int TestRaystageTranslucentSurfaces(int, char*[])
{
  auto image = raystage_test::MakeMarschnerLobb(48);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.5);
  const auto volumes = raystage_test::MakeComparedVolumes(image, property, 2.0);
  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(300, 300, &ren);
  ren->AddVolume(volumes.RaystageVolume);
  raystage_test::FrameCameraFromFront(ren, 30, 20);

  int failures = 0;
  for (bool three : { false, true })
  {
    vtkSmartPointer<vtkImageData> peeled, unpeeled;
    failures += CompareScene(window, ren, volumes, three, 4, peeled) ? 0 : 1;
    failures += CompareScene(window, ren, volumes, three, 0, unpeeled) ? 0 : 1;
    const double change = raystage_test::RMSE255(peeled, unpeeled);
    std::printf("%s: stock peeled vs unpeeled %.2f/255\n", three ? "three" : "one", change);
    if (!(change > 5.0))
    {
      std::printf("FAILED: peeling does not change the scene; it tests nothing\n");
      ++failures;
    }
  }
  // One peel for three spheres: the layers behind it are alpha blended (with the volume between them).
  vtkSmartPointer<vtkImageData> onePeel;
  failures += CompareScene(window, ren, volumes, true, 1, onePeel) ? 0 : 1;
  failures += CheckUnpeelable(window, ren, volumes) ? 0 : 1;
  return failures == 0 ? 0 : 1;
}
