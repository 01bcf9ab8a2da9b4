// Plain-VTK users customise the assembled ray-traversal shader through the
// volume's vtkOpenGLShaderProperty: a valid replacement shows in the image and
// in GetFragmentShaderSource(); a broken one is reported and the last good
// program keeps rendering (the view never goes black because of a typo).
#include "RaystageTestUtilities.h"

#include "vtkImageData.h"
#include "vtkOpenGLShaderProperty.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkShader.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkPropCollection.h"

#include <cstdio>

int TestRaystageShaderReplacement(int, char*[])
{
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever(); // a compile error is expected
  raystage_test::WatchedScene scene(33, 200);
  vtkVolume* volume = raystage_test::SceneVolume(scene.Window);
  auto* shaderProperty = vtkOpenGLShaderProperty::SafeDownCast(volume->GetShaderProperty());
  int failures = 0;

  auto plain = raystage_test::Capture(scene.Window);
  const std::string red = raystage_test::ReadTestShader("red_output.glsl");
  shaderProperty->AddFragmentShaderReplacement("fragOutput0 = rs_output(ray);", true, red, false);
  auto replaced = raystage_test::Capture(scene.Window);
  double rgb[3];
  raystage_test::CenterPixel(replaced, rgb);
  const bool inSource = scene.Mapper->GetFragmentShaderSource().find(red) != std::string::npos;
  std::printf("valid replacement: centre pixel (%g, %g, %g), in source %d\n", rgb[0], rgb[1], rgb[2],
    inSource);
  if (!(rgb[0] > 250 && rgb[1] < 5 && rgb[2] < 5) || !inSource)
  {
    std::printf("FAILED: the replacement does not show\n");
    ++failures;
  }

  shaderProperty->ClearAllFragmentShaderReplacements();
  shaderProperty->AddFragmentShaderReplacement(
    "fragOutput0 = rs_output(ray);", true, "fragOutput0 = rs_output(ray) +;", false);
  const int before = scene.Errors.Count;
  auto broken = raystage_test::Capture(scene.Window);
  const double kept = raystage_test::RMSE255(broken, replaced);
  std::printf("broken replacement: %d error(s) reported, RMSE to the last good image %.3f/255\n",
    scene.Errors.Count - before, kept);
  if (scene.Errors.Count == before || kept > 0.5)
  {
    std::printf("FAILED: a broken replacement must be reported and keep the last good image\n");
    ++failures;
  }

  shaderProperty->ClearAllFragmentShaderReplacements();
  const double restored = raystage_test::RMSE255(raystage_test::Capture(scene.Window), plain);
  std::printf("replacements cleared: RMSE to the original %.3f/255\n", restored);
  failures += restored < 0.5 ? 0 : 1;
  return failures == 0 ? 0 : 1;
}
