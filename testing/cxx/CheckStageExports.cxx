// The files the Raystage Inspector's Export writes (gui.TestRaystageInspector):
// <name>.exr and <name>.png of each of the nine stages in the folder given, and
// a final colour EXR with some pixel that is not black.
#include "ExrImageIO.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

int CheckStageExports(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: CheckStageExports <folder>\n");
    return 1;
  }
  const std::string folder = argv[1];
  const char* names[] = { "proxy_geometry", "entry_points", "exit_points", "ray_length",
    "sample_count", "skipped_fraction", "accumulated_opacity", "depth", "final_colour" };
  int found = 0;
  for (const char* name : names)
  {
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
  const bool ok = found == 18 && largest > 0.0;
  std::printf("%s\n", ok ? "PASSED" : "FAILED");
  return ok ? 0 : 1;
}
