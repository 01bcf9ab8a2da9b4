// The float framebuffer of RaystageFloatFramebuffer.h shows the same image as the
// 8-bit window, only unquantised: for vtkRaystageMapper and for the stock
// vtkOpenGLGPUVolumeRayCastMapper (Marschner-Lobb 41^3, 160x128, transparent
// black), the float RGBA read from the vtkFramebufferPass's colour texture is
// within 8-bit quantisation of the 8-bit RGBA capture of the same scene without
// the pass (max abs <= 1/255, RMSE <= 0.5/255), holds values between the 1/255
// steps (it is not an 8-bit image in disguise), has no NaN or Inf, and is not blank.
#include "RaystageFloatFramebuffer.h"
#include "RaystageTestUtilities.h"

#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkImageData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
// Share of the channel values above 1e-3 that lie off the 1/255 grid.
double OffGridShare(const raystage::FloatImage& image)
{
  long long values = 0, off = 0;
  for (float v : image.Pixels)
  {
    if (v > 1e-3f)
    {
      ++values;
      const double steps = 255.0 * v;
      off += std::abs(steps - std::round(steps)) > 0.02 ? 1 : 0;
    }
  }
  return values ? static_cast<double>(off) / static_cast<double>(values) : 0.0;
}

double MeanAlpha(const raystage::FloatImage& image)
{
  double sum = 0.0;
  for (std::size_t p = 3; p < image.Pixels.size(); p += 4)
  {
    sum += image.Pixels[p];
  }
  return image.Pixels.empty() ? 0.0 : 4.0 * sum / static_cast<double>(image.Pixels.size());
}

int Check(const std::string& name, vtkVolume* shown, vtkVolume* hidden)
{
  shown->VisibilityOn();
  hidden->VisibilityOff();
  // The 8-bit capture: a plain renderer in a window with alpha planes.
  vtkRenderer* renderer;
  auto window = raystage_test::MakeWindow(160, 128, &renderer);
  window->SetAlphaBitPlanes(1);
  renderer->SetBackground(0, 0, 0);
  renderer->SetBackgroundAlpha(0.0);
  renderer->AddVolume(shown);
  raystage_test::FrameCamera(renderer, 30, 20);
  window->Render();
  raystage::FloatImage eight;
  vtkRaystageReferenceUtilities::ReadFramebuffer(window, eight);

  // The same scene through the float pass.
  raystage_test::UseFloatFramebuffer(renderer);
  raystage::FloatImage floating;
  const bool read = raystage_test::RenderFloat(renderer, floating);
  renderer->RemoveVolume(shown);
  if (!read || eight.IsEmpty())
  {
    std::printf("%s: FAILED: could not read the %s framebuffer\n", name.c_str(),
      read ? "8-bit" : "float");
    return 1;
  }
  const raystage::ImageComparison cmp = raystage::CompareImages(floating, eight);
  const long long bad = raystage_test::CountNonFinite(floating);
  const double offGrid = OffGridShare(floating), alpha = MeanAlpha(floating);
  std::printf("%s: float vs 8-bit: RMSE %.3f/255, max abs %.3f/255; %.1f%% of the float values "
              "off the 1/255 grid; mean alpha %.3f; %lld non-finite values\n",
    name.c_str(), 255.0 * cmp.RMSE, 255.0 * cmp.MaxAbsError, 100.0 * offGrid, alpha, bad);
  int failures = 0;
  if (!cmp.Valid || !(cmp.MaxAbsError <= 1.0 / 255.0 + 1e-6) || !(cmp.RMSE <= 0.5 / 255.0))
  {
    std::printf("%s: FAILED: the float image is not the 8-bit image within quantisation\n",
      name.c_str());
    ++failures;
  }
  if (!(offGrid > 0.5))
  {
    std::printf("%s: FAILED: the float image looks quantised to 1/255\n", name.c_str());
    ++failures;
  }
  if (!(alpha > 0.1))
  {
    std::printf("%s: FAILED: the image is (nearly) blank\n", name.c_str());
    ++failures;
  }
  if (bad)
  {
    std::printf("%s: FAILED: NaN or Inf in the float image\n", name.c_str());
    ++failures;
  }
  return failures;
}
} // namespace

int TestRaystageFloatFramebuffer(int, char*[])
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  auto volumes = raystage_test::MakeComparedVolumes(image, property, 2.0);
  int failures = 0;
  failures += Check("raystage", volumes.RaystageVolume, volumes.StockVolume);
  failures += Check("vtk-gpu", volumes.StockVolume, volumes.RaystageVolume);
  return failures == 0 ? 0 : 1;
}
