// Work a frame does not need is not done: unchanged frames redraw no entry/exit
// textures, upload nothing and build no program; each kind of change redoes only
// its own part; interaction switches to the interactive sampling rate without a
// program build.
#include "RaystageTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <functional>

namespace
{
struct Counts
{
  int EntryExit, Volume, TransferFunction, Occupancy, Builds;
};

Counts Read(vtkRaystageMapper* mapper)
{
  const vtkRaystageFrameStatistics& s = mapper->GetLastFrameStatistics();
  return { s.EntryExitRenders, s.VolumeUploads, s.TransferFunctionUploads, s.OccupancyUpdates,
    mapper->GetNumberOfProgramBuilds() };
}
} // namespace

int TestRaystageLazyPasses(int, char*[])
{
  auto image = raystage_test::MakeMarschnerLobb(33);
  vtkNew<vtkRaystageMapper> mapper;
  auto window = raystage_test::RenderVolumeScene(mapper, image, 96, 30, 20);
  vtkRenderer* ren = window->GetRenderers()->GetFirstRenderer();
  vtkVolume* volume = raystage_test::SceneVolume(window);
  int failures = 0;
  auto expect = [&](const char* what, Counts expected, const std::function<void()>& change) {
    const Counts before = Read(mapper);
    change();
    window->Render();
    const Counts after = Read(mapper);
    const Counts done = { after.EntryExit - before.EntryExit, after.Volume - before.Volume,
      after.TransferFunction - before.TransferFunction, after.Occupancy - before.Occupancy,
      after.Builds - before.Builds };
    std::printf("%-40s entry/exit %d volume %d TF %d occupancy %d builds %d\n", what,
      done.EntryExit, done.Volume, done.TransferFunction, done.Occupancy, done.Builds);
    if (done.EntryExit != expected.EntryExit || done.Volume != expected.Volume ||
      done.TransferFunction != expected.TransferFunction ||
      done.Occupancy != expected.Occupancy || done.Builds != expected.Builds)
    {
      std::printf("FAILED: %s (expected %d %d %d %d %d)\n", what, expected.EntryExit,
        expected.Volume, expected.TransferFunction, expected.Occupancy, expected.Builds);
      ++failures;
    }
  };
  expect("unchanged frame", { 0, 0, 0, 0, 0 }, [] {});
  expect("camera orbit", { 1, 0, 0, 0, 0 }, [&] { ren->GetActiveCamera()->Azimuth(10); });
  expect("sampling rate", { 0, 0, 0, 0, 0 }, [&] { mapper->SetSamplingRate(1.5); });
  // The hull of the visible blocks stays (Marschner-Lobb fills the box): no redraw.
  expect("opacity function", { 0, 0, 1, 1, 0 },
    [&] { volume->GetProperty()->GetScalarOpacity()->AddPoint(0.4, 0.1); });
  expect("data modified", { 1, 1, 0, 1, 0 }, [&] { image->Modified(); });
  expect("unchanged frame again", { 0, 0, 0, 0, 0 }, [] {});

  // Interaction: ParaView and VTK interactors raise the desired update rate.
  mapper->SetInteractiveSamplingRate(0.5);
  expect("interactive frame", { 0, 0, 0, 0, 0 }, [&] { window->SetDesiredUpdateRate(5.0); });
  const vtkRaystageFrameStatistics interactive = mapper->GetLastFrameStatistics();
  expect("still frame", { 0, 0, 0, 0, 0 }, [&] { window->SetDesiredUpdateRate(0.002); });
  const vtkRaystageFrameStatistics still = mapper->GetLastFrameStatistics();
  std::printf("interactive: %d at rate %.2f; still: %d at rate %.2f\n", interactive.Interactive,
    interactive.SamplingRate, still.Interactive, still.SamplingRate);
  if (!interactive.Interactive || interactive.SamplingRate != 0.5 || still.Interactive ||
    still.SamplingRate != 1.5)
  {
    std::printf("FAILED: interactive sampling rate\n");
    ++failures;
  }
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
