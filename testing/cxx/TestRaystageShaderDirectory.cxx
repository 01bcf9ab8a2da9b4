// Live module files: with a shader folder set (vtkRaystageModules::
// SetShaderDirectory, or RAYSTAGE_SHADER_DIR), a module file there replaces the
// embedded one; editing it changes the next render with no restart, a typo is
// reported with its slot and line and the last good image stays, and unsetting
// the folder brings the embedded modules back.
#include "RaystageTestUtilities.h"

#include "vtkImageData.h"
#include "vtkOutputWindow.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageModules.h"
#include "vtkRenderWindow.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace
{
const char* const Module = "classification/transfer_function_1d";

void WriteModule(const std::filesystem::path& folder, const std::string& text)
{
  std::filesystem::create_directories(folder / "classification");
  std::ofstream(folder / (std::string(Module) + ".glsl")) << text;
}

// The embedded module with every sample's colour made red (opacity kept).
std::string RedModule(std::string text)
{
  const std::string head = "vec4 rs_classify(float value, vec3 t)\n{";
  const size_t at = text.find(head);
  if (at == std::string::npos)
  {
    return {};
  }
  text.replace(at, head.size(),
    "vec4 rs_classifyAsBuilt(float value, vec3 t);\n" + head +
      "\n  return vec4(1.0, 0.0, 0.0, rs_classifyAsBuilt(value, t).a);\n}\n"
      "vec4 rs_classifyAsBuilt(float value, vec3 t)\n{");
  return text;
}
}

int TestRaystageShaderDirectory(int, char*[])
{
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever(); // a compile error is expected
  const std::string embedded = vtkRaystageModules::GetSource(Module);
  const std::string red = RedModule(embedded);
  const auto folder = std::filesystem::temp_directory_path() /
    ("raystage-shader-folder-" + std::to_string(reinterpret_cast<uintptr_t>(&embedded)));
  std::filesystem::remove_all(folder);
  raystage_test::WatchedScene scene(33, 200);
  auto plain = raystage_test::Capture(scene.Window);
  int failures = red.empty() ? 1 : 0;

  WriteModule(folder, embedded);
  vtkRaystageModules::SetShaderDirectory(folder.string());
  const double same = raystage_test::RMSE255(raystage_test::Capture(scene.Window), plain);
  std::printf("folder with the embedded text: RMSE to the embedded image %.3f/255\n", same);
  failures += same < 0.01 ? 0 : 1;

  WriteModule(folder, red);
  auto edited = raystage_test::Capture(scene.Window);
  double rgb[3];
  raystage_test::CenterPixel(edited, rgb);
  const double changed = raystage_test::RMSE255(edited, plain);
  std::printf("edited file: centre (%g, %g, %g), RMSE to before %.2f/255\n", rgb[0], rgb[1],
    rgb[2], changed);
  failures += (rgb[0] > 2 * rgb[1] && rgb[0] > 2 * rgb[2] && changed > 5.0) ? 0 : 1;

  const int before = scene.Errors.Count;
  WriteModule(folder, red + "\nvec4 broken(float v) { return v +; }\n");
  const double kept = raystage_test::RMSE255(raystage_test::Capture(scene.Window), edited);
  // The message names the edited file (its folder is the slot) and the line.
  const bool named =
    scene.Errors.Last.find(folder.string() + "/" + Module + ".glsl, line") != std::string::npos;
  std::printf("typo: %d error(s), slot and line named %d, RMSE to the last good image %.3f/255\n",
    scene.Errors.Count - before, named, kept);
  failures += (scene.Errors.Count > before && named && kept < 0.5) ? 0 : 1;

  vtkRaystageModules::SetShaderDirectory("");
  const double restored = raystage_test::RMSE255(raystage_test::Capture(scene.Window), plain);
  std::printf("folder unset: RMSE to the embedded image %.3f/255\n", restored);
  failures += restored < 0.01 ? 0 : 1;
  std::filesystem::remove_all(folder);
  return failures == 0 ? 0 : 1;
}
