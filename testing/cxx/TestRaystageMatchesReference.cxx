// vtkRaystageMapper (default sampling rate 2) against the CPU reference renderer
// on Marschner-Lobb 41^3, black transparent background, 256x256, from outside
// and from inside the volume, with and without early ray termination: the float
// RGBA framebuffer must be within RMSE 2/255 of the converged reference, and
// without early termination its alpha channel alone too. Prints RMSE, max abs error
// and PSNR, and writes the reference, the framebuffer and the error map as EXR
// and PNG into the working directory.
#include "RaystageReferenceView.h"
#include "RaystageTestUtilities.h"

#include "ExrImageIO.h"
#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkImageData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace
{
namespace ref = vtkRaystageReferenceUtilities;

// RMSE and max abs of one channel, and its mean.
void ChannelStats(const raystage::FloatImage& a, const raystage::FloatImage& b, int channel,
  double& rmse, double& maxAbs, double& meanA)
{
  double sum = 0.0;
  maxAbs = meanA = 0.0;
  const std::size_t pixels = a.Pixels.size() / 4;
  for (std::size_t p = 0; p < pixels; ++p)
  {
    const double d = a.Pixels[4 * p + channel] - b.Pixels[4 * p + channel];
    sum += d * d;
    maxAbs = std::max(maxAbs, std::abs(d));
    meanA += a.Pixels[4 * p + channel];
  }
  rmse = std::sqrt(sum / pixels);
  meanA /= pixels;
}

// Where the largest difference is, to tell a systematic offset from a stray pixel.
void PrintWorstPixel(const std::string& name, const raystage::FloatImage& framebuffer,
  const raystage::FloatImage& reference)
{
  int wx = 0, wy = 0;
  float worst = -1.0f;
  int over = 0;
  double sumInliers = 0.0;
  for (int y = 0; y < reference.Height; ++y)
  {
    for (int x = 0; x < reference.Width; ++x)
    {
      float e = 0.0f;
      for (int c = 0; c < 4; ++c)
      {
        e = std::max(e, std::abs(framebuffer.At(x, y)[c] - reference.At(x, y)[c]));
      }
      over += e > 8.0f / 255.0f ? 1 : 0;
      for (int c = 0; e <= 8.0f / 255.0f && c < 4; ++c)
      {
        const double d = framebuffer.At(x, y)[c] - reference.At(x, y)[c];
        sumInliers += d * d;
      }
      if (e > worst)
      {
        worst = e;
        wx = x;
        wy = y;
      }
    }
  }
  const float* f = framebuffer.At(wx, wy);
  const float* r = reference.At(wx, wy);
  const double inliers = 4.0 * (static_cast<double>(reference.Width) * reference.Height - over);
  std::printf("%s: %d pixels differ by more than 8/255 (RMSE without them %.3f/255); worst at "
              "(%d, %d): framebuffer (%.3f %.3f %.3f %.3f), reference (%.3f %.3f %.3f %.3f)\n",
    name.c_str(), over, 255.0 * std::sqrt(sumInliers / inliers), wx, wy, f[0], f[1], f[2], f[3],
    r[0], r[1], r[2], r[3]);
}

void WriteImages(const std::string& name, const raystage::FloatImage& reference,
  const raystage::FloatImage& framebuffer)
{
  const raystage::FloatImage errors = raystage::ErrorMap(framebuffer, reference);
  std::string error;
  for (const auto& file : { std::make_pair("reference", &reference),
         std::make_pair("framebuffer", &framebuffer), std::make_pair("error", &errors) })
  {
    const std::string path = "MatchesReference-" + name + "-" + file.first + ".exr";
    if (!raystage::WriteExr(path, *file.second, &error))
    {
      std::printf("could not write %s: %s\n", path.c_str(), error.c_str());
    }
  }
  const int w = reference.Width, h = reference.Height;
  raystage_test::WritePNG(ref::ToImageDataRGB8(raystage::ToRGB8(reference), w, h),
    "MatchesReference-" + name + "-reference.png");
  // White at 8/255: the ramp shows where the mapper departs from the reference.
  raystage_test::WritePNG(ref::ToImageDataRGB8(raystage::ErrorMapToRGB8(errors, 8.0 / 255.0), w, h),
    "MatchesReference-" + name + "-error.png");
}

// The converged reference for the renderer's current camera and size.
bool RenderReference(const std::string& name, vtkRenderer* renderer, vtkImageData* image,
  vtkVolume* volume, raystage::FloatImage& expected)
{
  auto reference = raystage_test::MakeReferenceOfView(image, volume, renderer, 4.0);
  reference->Update();
  if (!ref::ToFloatImage(reference->GetOutput(), expected))
  {
    std::printf("%s: FAILED: the reference renderer produced no image\n", name.c_str());
    return false;
  }
  std::printf("%s: reference at %g samples per voxel, convergence RMSE %.3g (converged %d), "
              "%.2f s\n",
    name.c_str(), reference->GetLastSamplesPerVoxel(), reference->GetLastConvergenceRMSE(),
    reference->GetLastConverged(), reference->GetLastRenderSeconds());
  if (!reference->GetLastConverged())
  {
    std::printf("%s: FAILED: the reference did not converge\n", name.c_str());
    return false;
  }
  return true;
}

// Renders with the mapper's current settings and compares the framebuffer with
// the reference. checkAlpha: the alpha channel alone must match too (without
// early ray termination, which stops rays at an opacity of 0.99 by design).
int CompareMapper(const std::string& name, vtkRenderWindow* window,
  const raystage::FloatImage& expected, bool checkAlpha)
{
  window->Render();
  raystage::FloatImage framebuffer;
  if (!ref::ReadFramebuffer(window, framebuffer))
  {
    std::printf("%s: FAILED: could not read the framebuffer\n", name.c_str());
    return 1;
  }
  const raystage::ImageComparison all = raystage::CompareImages(framebuffer, expected);
  double alphaRMSE, alphaMax, framebufferMeanAlpha, referenceMeanAlpha, unused;
  ChannelStats(framebuffer, expected, 3, alphaRMSE, alphaMax, framebufferMeanAlpha);
  ChannelStats(expected, framebuffer, 3, unused, unused, referenceMeanAlpha);
  std::printf("%s: mapper vs reference: RMSE %.3f/255, max abs %.3f/255, PSNR %.2f dB\n",
    name.c_str(), 255.0 * all.RMSE, 255.0 * all.MaxAbsError, all.PSNR);
  std::printf("%s: alpha channel: framebuffer mean %.4f, reference mean %.4f, RMSE %.3f/255, "
              "max abs %.3f/255\n",
    name.c_str(), framebufferMeanAlpha, referenceMeanAlpha, 255.0 * alphaRMSE, 255.0 * alphaMax);
  PrintWorstPixel(name, framebuffer, expected);
  WriteImages(name, expected, framebuffer);

  int failures = 0;
  if (!all.Valid || !(all.RMSE < 2.0 / 255.0))
  {
    std::printf("%s: FAILED: RMSE must be below 2/255\n", name.c_str());
    ++failures;
  }
  // The alpha read back must be the volume's accumulated opacity (needs alpha
  // bit planes and a transparent background), not a constant 1.
  if (checkAlpha && !(alphaRMSE < 2.0 / 255.0))
  {
    std::printf("%s: FAILED: the framebuffer alpha is not the accumulated opacity\n", name.c_str());
    ++failures;
  }
  return failures;
}

int CompareView(const std::string& view, vtkRenderWindow* window, vtkRenderer* renderer,
  vtkImageData* image, vtkVolume* volume, vtkRaystageMapper* mapper)
{
  raystage::FloatImage expected;
  if (!RenderReference(view, renderer, image, volume, expected))
  {
    return 1;
  }
  int failures = 0;
  mapper->SetEarlyRayTermination(0.99); // the default
  failures += CompareMapper(view + "-default", window, expected, false);
  mapper->SetEarlyRayTermination(1.0); // off: the same model as the reference
  failures += CompareMapper(view + "-no-early-termination", window, expected, true);
  return failures;
}
} // namespace

int TestRaystageMatchesReference(int, char*[])
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  vtkNew<vtkRaystageMapper> mapper; // default sampling rate (2) and early termination
  mapper->SetInputData(image);
  auto volume = raystage_test::MakeVolume(mapper, property);

  vtkRenderer* renderer;
  auto window = raystage_test::MakeWindow(256, 256, &renderer);
  window->SetAlphaBitPlanes(1);
  renderer->SetBackground(0, 0, 0);
  renderer->SetBackgroundAlpha(0.0);
  renderer->AddVolume(volume);
  std::printf("window alpha bit planes: %d; mapper sampling rate %g, early termination %g\n",
    window->GetAlphaBitPlanes(), mapper->GetSamplingRate(), mapper->GetEarlyRayTermination());

  int failures = 0;
  raystage_test::FrameCamera(renderer, 30, 20);
  failures += CompareView("outside", window, renderer, image, volume, mapper);
  raystage_test::PlaceCameraInside(renderer);
  failures += CompareView("inside", window, renderer, image, volume, mapper);
  return failures == 0 ? 0 : 1;
}
