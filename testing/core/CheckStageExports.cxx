// The files the Raystage Inspector's Export writes (gui.TestRaystageInspector):
// <name>.exr and <name>.png of each of the nine stages in the folder given, and
// a final colour EXR with some pixel that is not black. With a second folder
// (gui.TestRaystageInspectorClientServer: the server's StageExportDirectory
// files of the same capture), every stage's EXR must equal that folder's
// (max abs difference 0: the client's images are the server's floats).
#include "ExrImageIO.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace
{
const char* const StageNames[] = { "proxy_geometry", "entry_points", "exit_points", "ray_length",
  "sample_count", "skipped_fraction", "accumulated_opacity", "depth", "final_colour" };

/// Max abs difference of a stage's EXR in two folders; -1 if either is unreadable or sizes differ.
double StageDifference(const std::string& first, const std::string& second, const char* name)
{
  raystage::FloatImage a, b;
  std::string error;
  if (!raystage::ReadExr(first + "/" + name + ".exr", a, &error) ||
    !raystage::ReadExr(second + "/" + name + ".exr", b, &error) || a.Width != b.Width ||
    a.Height != b.Height || a.Pixels.size() != b.Pixels.size())
  {
    std::printf("%s: cannot compare (%s)\n", name, error.c_str());
    return -1.0;
  }
  double largest = 0.0;
  for (std::size_t i = 0; i < a.Pixels.size(); ++i)
  {
    const bool same = a.Pixels[i] == b.Pixels[i] ||
      (std::isnan(a.Pixels[i]) && std::isnan(b.Pixels[i]));
    largest = same ? largest : std::fmax(largest, std::isfinite(a.Pixels[i] - b.Pixels[i])
          ? std::fabs(a.Pixels[i] - b.Pixels[i])
          : HUGE_VAL);
  }
  std::printf("%s: %dx%d, max abs difference %g\n", name, a.Width, a.Height, largest);
  return largest;
}

/// Whether every stage's EXR is the same in both folders.
bool SameStages(const std::string& first, const std::string& second)
{
  bool same = true;
  for (const char* name : StageNames)
  {
    same = StageDifference(first, second, name) == 0.0 && same;
  }
  return same;
}
} // namespace

int CheckStageExports(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: CheckStageExports <folder> [<folder to compare with>]\n");
    return 1;
  }
  const std::string folder = argv[1];
  const char* const* names = StageNames;
  int found = 0;
  for (int stage = 0; stage < 9; ++stage)
  {
    const char* name = names[stage];
    for (const char* extension : { ".exr", ".png" })
    {
      const std::string path = folder + "/" + name + extension;
      const bool exists = std::ifstream(path).good();
      found += exists ? 1 : 0;
      std::printf("%s: %s\n", path.c_str(), exists ? "ok" : "MISSING");
    }
  }
  raystage::FloatImage image;
  std::string error;
  double largest = 0.0;
  if (raystage::ReadExr(folder + "/final_colour.exr", image, &error))
  {
    for (float value : image.Pixels)
    {
      largest = std::isfinite(value) ? std::fmax(largest, std::fabs(value)) : largest;
    }
  }
  std::printf("%d of 18 files; final_colour.exr %dx%d, largest value %g %s\n", found,
    image.Width, image.Height, largest, error.c_str());
  bool ok = found == 18 && largest > 0.0;
  if (argc > 2)
  {
    const bool same = SameStages(folder, argv[2]);
    std::printf("the 9 stages of %s %s those of %s\n", folder.c_str(),
      same ? "equal" : "DIFFER FROM", argv[2]);
    ok = ok && same;
  }
  std::printf("%s\n", ok ? "PASSED" : "FAILED");
  return ok ? 0 : 1;
}
