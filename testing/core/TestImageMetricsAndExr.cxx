// Image metrics on images with known answers, and EXR float I/O: exact round
// trip, clear failures on missing or garbage files.
#include "RaystageChecks.h"
#include "ExrImageIO.h"
#include "ImageMetrics.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <string>

namespace
{
using raystage_checks::Check;

bool Near(double a, double b, double tolerance = 1e-9)
{
  return std::abs(a - b) <= tolerance;
}
} // namespace

int TestImageMetrics(int, char*[])
{
  int failures = 0;
  raystage::FloatImage a(2, 2), b(2, 2);
  b.At(1, 0)[2] = 0.5f; // one of 16 values differs by 0.5
  const raystage::ImageComparison c = raystage::CompareImages(a, b);
  std::printf("one channel off by 0.5 in a 2x2 image: RMSE %.6f, max abs %.6f, PSNR %.4f dB\n",
    c.RMSE, c.MaxAbsError, c.PSNR);
  failures += Check(c.Valid && Near(c.RMSE, 0.125) && Near(c.MaxAbsError, 0.5) &&
      Near(c.PSNR, 20.0 * std::log10(8.0)),
    "RMSE 0.125, max abs 0.5, PSNR 18.0618");

  raystage::FloatImage d(3, 1);
  for (int x = 0; x < 3; ++x)
  {
    for (int k = 0; k < 4; ++k)
    {
      d.At(x, 0)[k] = 0.25f; // every value off by 0.25 from zero
    }
  }
  const raystage::ImageComparison e = raystage::CompareImages(d, raystage::FloatImage(3, 1));
  failures += Check(e.Valid && Near(e.RMSE, 0.25) && Near(e.PSNR, 20.0 * std::log10(4.0)),
    "uniform 0.25 error: RMSE 0.25, PSNR 12.04");

  const raystage::ImageComparison same = raystage::CompareImages(b, b);
  failures += Check(same.Valid && same.RMSE == 0.0 && same.MaxAbsError == 0.0 &&
      same.PSNR == std::numeric_limits<double>::infinity(),
    "identical images: RMSE 0, PSNR infinite");

  const raystage::ImageComparison mismatch = raystage::CompareImages(a, d);
  std::printf("size mismatch reports: '%s'\n", mismatch.Error.c_str());
  failures += Check(!mismatch.Valid && !mismatch.Error.empty() &&
      std::isinf(raystage::ImageRMSE(a, d)),
    "different sizes are not comparable");

  const raystage::FloatImage map = raystage::ErrorMap(a, b);
  failures += Check(map.Width == 2 && map.Height == 2 && map.At(1, 0)[0] == 0.5f &&
      map.At(0, 0)[0] == 0.0f && map.At(1, 1)[1] == 0.0f && map.At(1, 0)[3] == 1.0f,
    "error map holds the per-pixel max abs error");
  const std::vector<unsigned char> rgb = raystage::ErrorMapToRGB8(map, 0.5);
  failures += Check(rgb.size() == 12 && rgb[3] == 255 && rgb[4] == 255 && rgb[5] == 255 &&
      rgb[0] == 0 && rgb[1] == 0 && rgb[2] == 0,
    "error ramp: full scale white, zero black");
  const std::vector<unsigned char> half = raystage::ErrorMapToRGB8(map, 1.0);
  failures += Check(half[3] == 255 && half[4] == 0 && half[5] == 0, "error ramp: half scale red");
  return failures == 0 ? 0 : 1;
}

int TestExrRoundTrip(int, char*[])
{
  int failures = 0;
  // Odd, non-square size (orientation and strides) and values a half float
  // could not hold: only a float round trip is bit exact.
  raystage::FloatImage image(7, 5);
  std::mt19937 random(42);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (float& v : image.Pixels)
  {
    v = uniform(random);
  }
  image.At(0, 0)[0] = 1e-30f;
  image.At(6, 4)[3] = 123456.789f;
  image.At(3, 2)[1] = -0.3f;
  std::string error;
  const std::string path = "ReferenceRoundTrip.exr";
  const bool written = raystage::WriteExr(path, image, &error);
  failures += Check(written, ("write " + path + (error.empty() ? "" : ": " + error)).c_str());
  raystage::FloatImage read;
  const bool readOk = raystage::ReadExr(path, read, &error);
  failures += Check(readOk, ("read back" + (error.empty() ? "" : ": " + error)).c_str());
  const bool exact = read.Width == image.Width && read.Height == image.Height &&
    read.Pixels.size() == image.Pixels.size() &&
    std::memcmp(read.Pixels.data(), image.Pixels.data(), image.Pixels.size() * sizeof(float)) == 0;
  failures += Check(exact, "round trip is bit exact (7x5, float)");

  raystage::FloatImage missing;
  error.clear();
  const bool missingOk = raystage::ReadExr("no-such-file.exr", missing, &error);
  std::printf("missing file reports: '%s'\n", error.c_str());
  failures += Check(!missingOk && !error.empty() && missing.IsEmpty(), "missing file fails");

  {
    std::ofstream garbage("Garbage.exr", std::ios::binary);
    garbage << "this is not an OpenEXR file, just some text to trip the reader";
  }
  error.clear();
  raystage::FloatImage junk;
  const bool junkOk = raystage::ReadExr("Garbage.exr", junk, &error);
  std::printf("garbage file reports: '%s'\n", error.c_str());
  failures += Check(!junkOk && !error.empty() && junk.IsEmpty(), "garbage file fails");

  error.clear();
  const bool emptyOk = raystage::WriteExr("Empty.exr", raystage::FloatImage(), &error);
  failures += Check(!emptyOk && !error.empty(), "writing an empty image fails");
  error.clear();
  const bool dirOk = raystage::WriteExr("no-such-directory/x.exr", image, &error);
  std::printf("unwritable path reports: '%s'\n", error.c_str());
  failures += Check(!dirOk && !error.empty(), "writing into a missing directory fails");
  return failures == 0 ? 0 : 1;
}
