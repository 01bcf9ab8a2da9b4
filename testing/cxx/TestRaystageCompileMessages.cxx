// Issue 24: a classification override with a typo on its line 10
// (testing/glsl/classification_typo_line10.glsl: an unknown function, an error
// Mesa reports with source number 0) while the statistics pass, a ray trace and
// a stage capture are asked for, over four renders:
// - one error, naming "the ClassificationShader override, line 10" (not the
//   skeleton shaders/raycast.glsl), and no error from the programs derived from
//   the frame's (statistics, trace, stage capture: no "did not build");
// - the last good image stays;
// - the trace and the capture wait: once the typo is fixed, the next render
//   traces and captures;
// - the same typo again is said once more (after a program that compiled).
#include "RaystageTestUtilities.h"

#include "vtkImageData.h"
#include "vtkOutputWindow.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkTable.h"

#include <cstdio>
#include <string>

namespace
{
bool Check(bool ok, const char* what)
{
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what);
  return ok;
}

std::string Fixed(std::string text)
{
  const size_t at = text.find("textur(");
  return at == std::string::npos ? text : text.replace(at, 7, "texture(");
}
} // namespace

int TestRaystageCompileMessages(int, char*[])
{
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever(); // the errors are expected
  const std::string broken = raystage_test::ReadTestShader("classification_typo_line10.glsl");
  auto image = raystage_test::MakeMarschnerLobb(33);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->CollectStatisticsOn();
  raystage_test::ErrorWatcher errors;
  errors.Watch(mapper);
  auto window = raystage_test::RenderVolumeScene(mapper, image, 160, 30, 20);
  auto good = raystage_test::Capture(window);
  mapper->SetClassificationShader(broken.c_str());
  mapper->TracePixel(80, 80);
  mapper->CaptureStages();
  vtkSmartPointer<vtkImageData> kept;
  for (int i = 0; i < 4; ++i)
  {
    kept = raystage_test::Capture(window);
  }
  std::printf("after four renders: %d error(s):\n%s\n", errors.Count, errors.All.c_str());
  bool ok = Check(errors.Count == 1, "one error for the typo over four renders");
  ok = Check(errors.All.find("the ClassificationShader override, line 10: error") !=
          std::string::npos,
         "it names the ClassificationShader override and line 10") && ok;
  ok = Check(errors.All.find("raycast.glsl, line 10") == std::string::npos &&
          errors.All.find("did not build") == std::string::npos,
         "no skeleton line 10, no derived program's error") && ok;
  ok = Check(raystage_test::RMSE255(kept, good) < 0.01, "the last good image stays") && ok;
  ok = Check(mapper->GetStageCaptureCount() == 0 && mapper->IsStageCapturePending(),
         "the capture waits for a program that compiles") && ok;

  mapper->SetClassificationShader(Fixed(broken).c_str());
  auto fixed = raystage_test::Capture(window);
  vtkTable* trace = mapper->GetLastRayTrace();
  std::printf("fixed: %d error(s), capture %d, trace rows %lld\n", errors.Count,
    mapper->GetStageCaptureCount(), trace ? static_cast<long long>(trace->GetNumberOfRows()) : -1);
  ok = Check(errors.Count == 1 && mapper->GetStageCaptureCount() == 1 && trace &&
          trace->GetNumberOfRows() > 0,
         "fixed: no error, the waiting capture and trace ran") && ok;
  ok = Check(raystage_test::RMSE255(fixed, good) < 0.5, "fixed: the built-in module's image") &&
    ok;

  mapper->SetClassificationShader(broken.c_str());
  raystage_test::Capture(window);
  raystage_test::Capture(window);
  ok = Check(errors.Count == 2 &&
          errors.Last.find("the ClassificationShader override, line 10: error") != std::string::npos,
         "the typo again: said once more") && ok;
  std::printf("%s\n", ok ? "PASSED" : "FAILED");
  return ok ? 0 : 1;
}
