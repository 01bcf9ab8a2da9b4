// Programs are made for the configuration and cached by their text: returning
// to a used configuration compiles nothing, and changes that do not alter the
// program (sampling rate, transfer function, modules a configuration does not
// use) compile nothing either.
#include "RaystageTestUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <functional>

int TestRaystageProgramCache(int, char*[])
{
  auto image = raystage_test::MakeMarschnerLobb(33);
  vtkNew<vtkRaystageMapper> mapper;
  auto window = raystage_test::RenderVolumeScene(mapper, image, 96, 30, 20);
  vtkVolume* volume = raystage_test::SceneVolume(window);
  int failures = 0;
  auto expect = [&](const char* what, int expectedBuilds, const std::function<void()>& change) {
    const int before = mapper->GetNumberOfProgramBuilds();
    change();
    window->Render();
    const int builds = mapper->GetNumberOfProgramBuilds() - before;
    std::printf("%-58s builds %d (expected %d), cached %d\n", what, builds, expectedBuilds,
      mapper->GetNumberOfCachedPrograms());
    if (builds != expectedBuilds)
    {
      std::printf("FAILED: %s\n", what);
      ++failures;
    }
  };
  std::printf("first render: %d build(s)\n", mapper->GetNumberOfProgramBuilds());
  expect("sampling rate 2 -> 0.5", 0, [&] { mapper->SetSamplingRate(0.5); });
  expect("early ray termination 0.99 -> 0.9", 0, [&] { mapper->SetEarlyRayTermination(0.9); });
  expect("transfer function colour", 0,
    [&] { volume->GetProperty()->GetRGBTransferFunction()->AddRGBPoint(0.6, 1, 0, 1); });
  expect("gradient mode Sobel (nothing needs a gradient)", 0,
    [&] { mapper->SetGradientMode(vtkRaystageMapper::SOBEL); });
  expect("shading Phong (DVR shades: new program)", 1,
    [&] { mapper->SetShadingMode(vtkRaystageMapper::PHONG); });
  expect("compositing MIP (shading and gradient drop out)", 1,
    [&] { mapper->SetCompositingMode(vtkRaystageMapper::MIP); });
  expect("shading Lambert under MIP (MIP does not shade)", 0,
    [&] { mapper->SetShadingMode(vtkRaystageMapper::LAMBERT); });
  expect("back to DVR + Phong + Sobel (used before)", 0, [&] {
    mapper->SetCompositingMode(vtkRaystageMapper::DVR);
    mapper->SetShadingMode(vtkRaystageMapper::PHONG);
  });
  expect("back to the first configuration", 0,
    [&] { mapper->SetShadingMode(vtkRaystageMapper::SHADING_NONE); });
  expect("pre-integrated classification", 1,
    [&] { mapper->SetClassificationMode(vtkRaystageMapper::PRE_INTEGRATED); });
  expect("sampling rate under pre-integration (table, not program)", 0,
    [&] { mapper->SetSamplingRate(3.0); });
  expect("re-render unchanged", 0, [] {});
  std::printf("%s: %d program builds in all, %d cached\n", failures ? "FAILED" : "PASSED",
    mapper->GetNumberOfProgramBuilds(), mapper->GetNumberOfCachedPrograms());
  return failures ? 1 : 0;
}
