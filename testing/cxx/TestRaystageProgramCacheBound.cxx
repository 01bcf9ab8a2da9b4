// The program cache is bounded: with room for 3 programs, cycling through 6
// compositing modes keeps at most 3, each new program is compiled once, the
// least recently used goes first (returning to the last one compiles nothing,
// returning to the first compiles it again), and a program that fails to
// compile is not compiled again at every frame.
#include "RaystageTestUtilities.h"

#include "vtkImageData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"

#include <cstdio>

int TestRaystageProgramCacheBound(int, char*[])
{
  auto image = raystage_test::MakeMarschnerLobb(33);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetProgramCacheCapacity(3);
  auto window = raystage_test::RenderVolumeScene(mapper, image, 64, 30, 20);
  int failures = 0;
  auto expect = [&](const char* what, int mode, int expectedBuilds) {
    const int before = mapper->GetNumberOfProgramBuilds();
    mapper->SetCompositingMode(mode);
    window->Render();
    const int builds = mapper->GetNumberOfProgramBuilds() - before;
    std::printf("%-34s builds %d (expected %d), cached %d\n", what, builds, expectedBuilds,
      mapper->GetNumberOfCachedPrograms());
    if (builds != expectedBuilds || mapper->GetNumberOfCachedPrograms() > 3)
    {
      std::printf("FAILED: %s\n", what);
      ++failures;
    }
  };
  expect("DVR (rendered first)", vtkRaystageMapper::DVR, 0);
  expect("MIP", vtkRaystageMapper::MIP, 1);
  expect("MinIP", vtkRaystageMapper::MINIP, 1);
  expect("Average (DVR leaves)", vtkRaystageMapper::AVERAGE, 1);
  expect("Additive (MIP leaves)", vtkRaystageMapper::ADDITIVE, 1);
  expect("FirstHitPoint (MinIP leaves)", vtkRaystageMapper::FIRST_HIT_POINT, 1);
  expect("Additive again (still cached)", vtkRaystageMapper::ADDITIVE, 0);
  expect("DVR again (evicted: compiled again)", vtkRaystageMapper::DVR, 1);

  raystage_test::ErrorWatcher errors;
  errors.Watch(mapper);
  mapper->SetCompositingShader(raystage_test::ReadTestShader("broken_compositing.glsl").c_str());
  const int before = mapper->GetNumberOfProgramBuilds();
  for (int frame = 0; frame < 4; ++frame)
  {
    window->Render();
  }
  const int builds = mapper->GetNumberOfProgramBuilds() - before;
  std::printf("broken override over 4 frames: %d build(s), %d error(s)\n", builds, errors.Count);
  if (builds != 1 || errors.Count != 1)
  {
    std::printf("FAILED: a failed program must be built and reported once\n");
    ++failures;
  }
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
