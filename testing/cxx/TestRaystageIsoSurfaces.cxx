// Raystage's ISO compositing against VTK's stock GPU ray caster in ISOSURFACE
// blend mode, in one process on one scene (Marschner-Lobb 64^3, 256x256, no
// shading on either side: each crossing composites the transfer function's
// colour and opacity at its isovalue, as stock's iso mode does), with 1, 8, 16,
// 24, 64 and 200 isovalues spread evenly over the data range. Prints every RMSE.
//
// Stock composites at most one isovalue per step (its index into the sorted
// values moves by one); the others wait for later steps, and near the
// silhouette the ray leaves the volume first. Raystage composites every value
// a step crosses. At 2 samples per voxel a step of this volume crosses up to
// about 0.09 of the range, so stock falls behind with many values: those
// figures are printed, not checked against each other. Against the converged
// image (Raystage at 32 samples per voxel, which stock at 32 matches within
// about 1/255) Raystage at 2 samples per voxel is the closer one at every count
// (stock's error grows with the count: it misses surfaces, drawing less), and
// that is checked. At 16 samples per voxel stock keeps up, and there it is checked:
// - every count matches stock within 2/255 (or within 0.5/255 of the 1-value
//   baseline, if that is larger) and is not blank;
// - the order of the values does not matter (reversed list: the same image);
// - more values than vtkRaystageModuleUniforms::MaxIsoValues: one warning naming the
//   limit, the first MaxIsoValues values used, the image not blank.
#include "RaystageTestUtilities.h"

#include "vtkRaystageMapper.h"
#include "vtkRaystageModuleUniforms.h"

#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkImageData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace
{
const double Background[3] = { 0.1, 0.1, 0.15 };

void PlaceCamera(vtkRenderer* ren)
{
  raystage_test::FrameCameraFromFront(ren, 30, 20);
}

/// count values at the centres of count equal parts of [lo, hi], ascending or descending.
void SetIsoValues(vtkVolumeProperty* property, int count, const double range[2], bool descending)
{
  vtkContourValues* values = property->GetIsoSurfaceValues();
  values->SetNumberOfContours(0);
  for (int i = 0; i < count; ++i)
  {
    const int k = descending ? count - 1 - i : i;
    values->SetValue(i, range[0] + (k + 0.5) / count * (range[1] - range[0]));
  }
}

struct Scene
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkRenderer* Renderer = nullptr;
  vtkImageData* Image = nullptr;
  raystage_test::ComparedVolumes Volumes;
};

vtkSmartPointer<vtkImageData> Render(Scene& scene, vtkVolume* volume)
{
  scene.Renderer->RemoveAllViewProps();
  scene.Renderer->AddVolume(volume);
  return raystage_test::Capture(scene.Window);
}

int CompareCounts(Scene& scene, vtkVolumeProperty* property, const double range[2], double rate,
  bool check)
{
  scene.Volumes.Raystage->SetSamplingRate(rate);
  scene.Volumes.Stock->SetSampleDistance(
    static_cast<float>(raystage_test::MinimumSpacing(scene.Image) / rate));
  std::printf("%g samples per voxel (%s):\n", rate, check ? "checked" : "printed only");
  int failures = 0;
  double baseline = -1;
  for (int count : { 1, 8, 16, 24, 64, 200 })
  {
    SetIsoValues(property, count, range, false);
    auto raystage = Render(scene, scene.Volumes.RaystageVolume);
    auto stock = Render(scene, scene.Volumes.StockVolume);
    const double rmse = raystage_test::RMSE255(raystage, stock);
    const double content = raystage_test::MeanDifferenceFrom(raystage, Background);
    const double stockContent = raystage_test::MeanDifferenceFrom(stock, Background);
    baseline = baseline < 0 ? rmse : baseline;
    const double allowed = std::max(2.0, baseline + 0.5);
    std::printf("  %3d isovalues: RMSE Raystage vs stock = %.3f/255 (allowed %.2f); content "
                "Raystage %.1f/255, stock %.1f/255 from background\n",
      count, rmse, allowed, content, stockContent);
    const std::string suffix = std::to_string(count) + "-rate" + std::to_string(int(rate)) + ".png";
    raystage_test::WritePNG(raystage, "IsoSurfaces-raystage-" + suffix);
    raystage_test::WritePNG(stock, "IsoSurfaces-stock-" + suffix);
    if (check && (!(rmse <= allowed) || content < 2.0))
    {
      std::printf("FAILED: %d isovalues differ from stock (or the image is blank)\n", count);
      ++failures;
    }
  }
  return failures;
}

void SetRate(Scene& scene, double rate)
{
  scene.Volumes.Raystage->SetSamplingRate(rate);
  scene.Volumes.Stock->SetSampleDistance(
    static_cast<float>(raystage_test::MinimumSpacing(scene.Image) / rate));
}

struct ConvergedFigures
{
  double Raystage, Stock, StockConverged;
};

// Raystage and stock at `rate` and at ConvergedRate against Raystage at ConvergedRate.
ConvergedFigures MeasureAgainstConverged(Scene& scene, double rate, double convergedRate)
{
  SetRate(scene, convergedRate);
  auto converged = Render(scene, scene.Volumes.RaystageVolume);
  auto stockConverged = Render(scene, scene.Volumes.StockVolume);
  SetRate(scene, rate);
  auto raystage = Render(scene, scene.Volumes.RaystageVolume);
  auto stock = Render(scene, scene.Volumes.StockVolume);
  std::printf("content converged %.1f, Raystage %.1f, stock %.1f /255; ",
    raystage_test::MeanDifferenceFrom(converged, Background),
    raystage_test::MeanDifferenceFrom(raystage, Background),
    raystage_test::MeanDifferenceFrom(stock, Background));
  return { raystage_test::RMSE255(raystage, converged), raystage_test::RMSE255(stock, converged),
    raystage_test::RMSE255(stockConverged, converged) };
}

// Who is right at the default rate: both ray casters at `rate` against the
// converged image (Raystage at 32 samples per voxel; stock at 32 is printed
// against it and must be within 2/255: the two converge to one image). Checked:
// Raystage is no farther from it than stock (+0.25/255) at every count.
int CompareWithConverged(Scene& scene, vtkVolumeProperty* property, const double range[2],
  double rate)
{
  constexpr double convergedRate = 32.0;
  std::printf("%g samples per voxel against the converged image (Raystage at %g; checked):\n",
    rate, convergedRate);
  int failures = 0;
  for (int count : { 1, 8, 16, 24, 64, 200 })
  {
    SetIsoValues(property, count, range, false);
    std::printf("  %3d isovalues: ", count);
    const ConvergedFigures f = MeasureAgainstConverged(scene, rate, convergedRate);
    const bool pass = f.StockConverged < 2.0 && f.Raystage <= f.Stock + 0.25;
    std::printf("RMSE vs converged: Raystage %.3f/255, stock %.3f/255 (stock at %g: %.3f/255) %s\n",
      f.Raystage, f.Stock, convergedRate, f.StockConverged, pass ? "ok" : "FAILED");
    failures += pass ? 0 : 1;
  }
  return failures;
}

int CheckOrder(Scene& scene, vtkVolumeProperty* property, const double range[2])
{
  SetIsoValues(property, 64, range, false);
  auto ascending = Render(scene, scene.Volumes.RaystageVolume);
  SetIsoValues(property, 64, range, true);
  auto descending = Render(scene, scene.Volumes.RaystageVolume);
  const double rmse = raystage_test::RMSE255(ascending, descending);
  std::printf("64 isovalues ascending vs descending: RMSE %.3f/255\n", rmse);
  if (!(rmse < 0.01))
  {
    std::printf("FAILED: the order of the isovalues changes the image\n");
    return 1;
  }
  return 0;
}

int CheckBeyondLimit(Scene& scene, vtkVolumeProperty* property, const double range[2])
{
  const int limit = vtkRaystageModuleUniforms::MaxIsoValues;
  raystage_test::ErrorWatcher warnings;
  warnings.WatchWarnings(scene.Volumes.Raystage);
  // Twice the limit: the first half spans the range, so the first `limit` values do too.
  vtkContourValues* values = property->GetIsoSurfaceValues();
  values->SetNumberOfContours(0);
  for (int i = 0; i < 2 * limit; ++i)
  {
    const int k = i % limit;
    values->SetValue(i, range[0] + (k + 0.5) / limit * (range[1] - range[0]));
  }
  auto beyond = Render(scene, scene.Volumes.RaystageVolume);
  auto again = Render(scene, scene.Volumes.RaystageVolume);
  const double content = raystage_test::MeanDifferenceFrom(beyond, Background);
  const std::string limitText = std::to_string(limit);
  std::printf("%d isovalues (limit %d): %d warning(s) \"%s\"; content %.1f/255\n", 2 * limit,
    limit, warnings.Count, warnings.Last.c_str(), content);
  if (warnings.Count != 1 || warnings.Last.find(limitText) == std::string::npos || content < 2.0)
  {
    std::printf("FAILED: beyond the limit there must be one warning naming %d and an image\n",
      limit);
    return 1;
  }
  return 0;
}
} // namespace

int TestRaystageIsoSurfaces(int, char*[])
{
  auto image = raystage_test::MakeMarschnerLobb(64);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  property->ShadeOff();
  Scene scene;
  scene.Image = image;
  scene.Volumes = raystage_test::MakeComparedVolumes(image, property, 2.0);
  scene.Volumes.Raystage->SetCompositingMode(vtkRaystageMapper::ISO);
  scene.Volumes.Raystage->SetShadingMode(vtkRaystageMapper::SHADING_NONE);
  scene.Volumes.Raystage->SetEarlyRayTermination(1.0 - 1.0 / 255.0); // stock's threshold
  scene.Volumes.Stock->SetBlendModeToIsoSurface();
  scene.Window = raystage_test::MakeWindow(256, 256, &scene.Renderer);
  scene.Renderer->AddVolume(scene.Volumes.RaystageVolume);
  PlaceCamera(scene.Renderer);
  double range[2];
  image->GetScalarRange(range);

  int failures = CompareCounts(scene, property, range, 2.0, false);
  failures += CompareWithConverged(scene, property, range, 2.0);
  failures += CompareCounts(scene, property, range, 16.0, true);
  scene.Volumes.Raystage->SetSamplingRate(2.0); // the order and the limit: Raystage alone
  failures += CheckOrder(scene, property, range);
  failures += CheckBeyondLimit(scene, property, range);
  return failures == 0 ? 0 : 1;
}
