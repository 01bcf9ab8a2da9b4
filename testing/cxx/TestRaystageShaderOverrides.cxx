// A slot's module replaced by user GLSL (vtkRaystageMapper::SetCompositingShader,
// the representation's CompositingShader): a valid override shows in the image;
// a broken one is reported with the slot and the line within the user's text,
// and the last good program keeps rendering; clearing it restores the module.
#include "RaystageTestUtilities.h"

#include "vtkImageData.h"
#include "vtkOutputWindow.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"

#include <cstdio>
#include <string>

int TestRaystageShaderOverrides(int, char*[])
{
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever(); // a compile error is expected
  raystage_test::WatchedScene scene(33, 160);
  int failures = 0;
  auto plain = raystage_test::Capture(scene.Window);

  // testing/glsl/: red wherever a ray runs, and the same with a typo on line 3.
  const std::string redCompositing = raystage_test::ReadTestShader("red_compositing.glsl");
  const std::string brokenCompositing = raystage_test::ReadTestShader("broken_compositing.glsl");
  scene.Mapper->SetCompositingShader(redCompositing.c_str());
  auto red = raystage_test::Capture(scene.Window);
  double rgb[3];
  raystage_test::CenterPixel(red, rgb);
  const std::string source = scene.Mapper->GetFragmentShaderSource();
  const bool inSource = source.find("the CompositingShader override") != std::string::npos;
  std::printf("valid override: centre pixel (%g, %g, %g), named in the source: %d\n", rgb[0],
    rgb[1], rgb[2], inSource);
  if (rgb[0] < 250 || rgb[1] > 5 || rgb[2] > 5 || !inSource)
  {
    std::printf("FAILED: the red compositing override does not show\n");
    ++failures;
  }

  const int buildsBefore = scene.Mapper->GetNumberOfProgramBuilds();
  scene.Mapper->SetCompositingShader(brokenCompositing.c_str());
  auto broken = raystage_test::Capture(scene.Window);
  auto brokenAgain = raystage_test::Capture(scene.Window);
  const double kept = raystage_test::RMSE255(broken, red);
  std::printf("broken override: RMSE to the last good image %.3f/255, builds +%d, message:\n%s\n",
    kept, scene.Mapper->GetNumberOfProgramBuilds() - buildsBefore, scene.Errors.All.c_str());
  const bool lineNamed =
    scene.Errors.All.find("the CompositingShader override, line 3") != std::string::npos;
  if (kept > 0.01 || !lineNamed || scene.Mapper->GetNumberOfProgramBuilds() - buildsBefore != 1)
  {
    std::printf("FAILED: a broken override must be reported once with its line and keep the "
                "last good image\n");
    ++failures;
  }

  scene.Mapper->SetCompositingShader(nullptr);
  auto restored = raystage_test::Capture(scene.Window);
  const double back = raystage_test::RMSE255(restored, plain);
  std::printf("override cleared: RMSE to the original %.3f/255\n", back);
  if (back > 0.01)
  {
    std::printf("FAILED: clearing the override must restore the built-in module\n");
    ++failures;
  }
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
