// Absurd property values and degenerate geometry get one clear message, never a
// silent wrong image: NaN rates and thresholds are refused (the value stays),
// huge ones are clamped as documented; a zero or negative unit distance is
// reported and 1 is used; zero spacing and an all-zero direction matrix draw
// nothing with an error that says so; a string array chosen as scalars is named;
// a volume longer than GL_MAX_3D_TEXTURE_SIZE names the limit.
#include "RaystageTestUtilities.h"

#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkStringArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace
{
int failures = 0;

void Expect(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
  failures += ok ? 0 : 1;
}

bool Says(const raystage_test::ErrorWatcher& watcher, const char* words)
{
  return watcher.All.find(words) != std::string::npos;
}

void CheckNumbers()
{
  vtkNew<vtkRaystageMapper> mapper;
  raystage_test::ErrorWatcher errors(mapper);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  mapper->SetSamplingRate(nan);
  mapper->SetEarlyRayTermination(nan);
  mapper->SetInteractiveSamplingRate(nan);
  Expect(errors.Count == 3 && mapper->GetSamplingRate() == 2.0 &&
      mapper->GetEarlyRayTermination() == 0.99 && mapper->GetInteractiveSamplingRate() == 1.0,
    "NaN rates and threshold refused with 3 errors (" + std::to_string(errors.Count) + ")");
  mapper->SetSamplingRate(1e9);
  mapper->SetEarlyRayTermination(-5);
  Expect(mapper->GetSamplingRate() == 64.0 && mapper->GetEarlyRayTermination() == 0.0,
    "huge rate clamped to 64, negative threshold to 0");
  errors.Reset();
  mapper->SetDepthThreshold(nan);
  Expect(errors.Count == 1 && mapper->GetDepthThreshold() == 0.5,
    "NaN depth threshold refused with an error, 0.5 kept");
  mapper->SetDepthThreshold(7.0);
  Expect(mapper->GetDepthThreshold() == 1.0, "depth threshold clamped to 1");
}

void CheckUnitDistance(vtkImageData* image)
{
  vtkNew<vtkRaystageMapper> mapper;
  auto window = raystage_test::RenderVolumeScene(mapper, image, 96, 30, 20);
  vtkVolume* volume = raystage_test::SceneVolume(window);
  volume->GetProperty()->SetScalarOpacityUnitDistance(1.0);
  auto one = raystage_test::Capture(window);
  raystage_test::ErrorWatcher warnings;
  warnings.WatchWarnings(mapper);
  for (double bad : { 0.0, -1.0 })
  {
    volume->GetProperty()->SetScalarOpacityUnitDistance(bad);
    const double rmse = raystage_test::RMSE255(raystage_test::Capture(window), one);
    Expect(rmse < 0.5 && Says(warnings, "unit distance"),
      "unit distance " + std::to_string(bad) + ": reported, drawn as 1 (RMSE " +
        std::to_string(rmse) + "/255)");
  }
}

void CheckGeometry(const char* what, vtkImageData* image, const char* words)
{
  vtkNew<vtkRaystageMapper> mapper;
  raystage_test::ErrorWatcher errors(mapper);
  auto window = raystage_test::RenderVolumeScene(mapper, image, 64, 30, 20);
  window->Render();
  Expect(errors.Count == 1 && Says(errors, words),
    std::string(what) + ": " + std::to_string(errors.Count) + " error(s): " + errors.Last);
}
} // namespace

int TestRaystageBadProperties(int, char*[])
{
  CheckNumbers();
  auto image = raystage_test::MakeMarschnerLobb(33);
  CheckUnitDistance(image);

  auto flat = raystage_test::MakeMarschnerLobb(33);
  flat->SetSpacing(0.0, 0.0, 0.0);
  CheckGeometry("zero spacing", flat, "spans no volume");
  auto noDirection = raystage_test::MakeMarschnerLobb(33);
  vtkNew<vtkMatrix3x3> zero;
  zero->Zero();
  noDirection->SetDirectionMatrix(zero);
  CheckGeometry("all-zero direction matrix", noDirection, "spans no volume");

  auto named = raystage_test::MakeMarschnerLobb(17);
  vtkNew<vtkStringArray> names;
  names->SetName("names");
  names->SetNumberOfValues(named->GetNumberOfPoints());
  named->GetPointData()->AddArray(names);
  {
    vtkNew<vtkRaystageMapper> mapper;
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectScalarArray("names");
    raystage_test::ErrorWatcher errors(mapper);
    raystage_test::RenderVolumeScene(mapper, named, 64, 30, 20);
    Expect(errors.Count == 1 && Says(errors, "vtkStringArray"), "string array: " + errors.Last);
  }

  // An axis past GL_MAX_3D_TEXTURE_SIZE is no longer an error: it is bricked
  // (cxx.TestRaystageBricking renders one).
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
