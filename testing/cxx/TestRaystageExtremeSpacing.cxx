// Spacings and origins that single precision cannot hold (issue 21): the
// mapper composes texture -> world -> clip in double, but a world-space vector
// of a volume at spacing 1e30 squares past float's range (its length was Inf:
// every step opaque) and one at 1e-20 to nothing. Marschner-Lobb 41^3 at
// spacing 1e30 (origin 0, 1e30 and -1e30) and 1e-20 (origin 0 and 1e-20), the
// unit distance scaled with the spacing and the camera framed alike, must draw
// the image at spacing 1 within RMSE 1/255 (float framebuffer), unlit and lit
// (Phong), with nothing non-finite. What cannot be drawn must say so with one
// error naming the spacing or origin, and draw nothing: spacing 1e-30 (a box
// of 4e-29, in front of any VTK camera's near plane, which stays 1e-20 or
// further away; culled before the mapper renders) with origin 0 and 1e-30, and
// origin 1e30 at spacing 1 (the box is below the origin's precision in
// double). Prints every figure, and the stock GPU ray caster's (not asserted).
#include "RaystageFloatFramebuffer.h"
#include "RaystageTestUtilities.h"

#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"

#include "vtkImageData.h"
#include "vtkOutputWindow.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <string>

namespace
{
constexpr int Size = 128;

struct Placement
{
  double Spacing;
  double Origin;
};

// Renders the volume at the placement (unit distance two voxels) with Raystage (unlit or
// Phong) or stock in a fresh float-framebuffer window; `errors` watches the mapper.
bool Render(const Placement& p, raystage::FloatImage& out, bool lit, bool stock = false,
  raystage_test::ErrorWatcher* errors = nullptr)
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  image->SetSpacing(p.Spacing, p.Spacing, p.Spacing);
  image->SetOrigin(p.Origin, p.Origin, p.Origin);
  vtkSmartPointer<vtkVolumeMapper> mapper;
  if (stock)
  {
    mapper = raystage_test::MakeStockMapper(image, p.Spacing / 2.0);
  }
  else
  {
    auto raystage = vtkSmartPointer<vtkRaystageMapper>::New();
    raystage->SetShadingMode(lit ? vtkRaystageMapper::PHONG : vtkRaystageMapper::SHADING_NONE);
    mapper = raystage;
  }
  mapper->SetInputData(image);
  if (errors)
  {
    errors->Watch(mapper);
  }
  auto property = raystage_test::MakeProperty(0.0, 1.0, 2.0 * p.Spacing);
  property->SetShade(lit ? 1 : 0);
  auto volume = raystage_test::MakeVolume(mapper, property);
  vtkRenderer* renderer;
  auto window = raystage_test::MakeWindow(Size, Size, &renderer);
  raystage_test::UseFloatFramebuffer(renderer);
  renderer->AddVolume(volume);
  raystage_test::FrameCameraFromFront(renderer, 30, 20);
  return raystage_test::RenderFloat(renderer, out);
}

double MeanAlpha(const raystage::FloatImage& image)
{
  double sum = 0.0;
  for (size_t p = 3; p < image.Pixels.size(); p += 4)
  {
    sum += image.Pixels[p];
  }
  return image.Pixels.empty() ? 0.0 : 4.0 * sum / static_cast<double>(image.Pixels.size());
}

std::string Name(const Placement& p)
{
  char text[64];
  std::snprintf(text, sizeof(text), "spacing %g, origin %g", p.Spacing, p.Origin);
  return text;
}
} // namespace

namespace
{
// The placement must draw the base image (within 1/255, nothing non-finite).
int CheckDrawn(const Placement& p, const raystage::FloatImage& base, bool lit)
{
  raystage::FloatImage image;
  const bool rendered = Render(p, image, lit);
  const long long bad = raystage_test::CountNonFinite(image);
  const double rmse = 255.0 * raystage::ImageRMSE(image, base);
  std::printf("%s%s: RMSE %.4f/255 against spacing 1; mean alpha %.3f; %lld non-finite\n",
    Name(p).c_str(), lit ? " (Phong)" : "", rmse, MeanAlpha(image), bad);
  if (!rendered || !(rmse < 1.0) || bad != 0)
  {
    std::printf("%s: FAILED: must draw the image of spacing 1 within 1/255\n", Name(p).c_str());
    return 1;
  }
  return 0;
}

// The placement must give one error holding `words` and draw nothing.
int CheckRefused(const Placement& p, const char* words)
{
  raystage_test::ErrorWatcher errors;
  raystage::FloatImage image;
  Render(p, image, false, false, &errors);
  std::printf("%s: %d error(s), mean alpha %.3f: %s\n", Name(p).c_str(), errors.Count,
    MeanAlpha(image), errors.Last.c_str());
  if (errors.Count != 1 || errors.Last.find(words) == std::string::npos || MeanAlpha(image) > 0.0)
  {
    std::printf("%s: FAILED: must draw nothing and say once why (\"%s\")\n", Name(p).c_str(), words);
    return 1;
  }
  return 0;
}

// The stock ray caster's figures under the same moves, for comparison.
void PrintStock(const Placement* placements, int count)
{
  raystage::FloatImage base;
  if (!Render({ 1.0, 0.0 }, base, false, true))
  {
    return;
  }
  for (int i = 0; i < count; ++i)
  {
    raystage::FloatImage image;
    Render(placements[i], image, false, true);
    std::printf("(stock, not asserted) %s: RMSE %.3f/255 against its spacing 1; mean alpha %.3f\n",
      Name(placements[i]).c_str(), 255.0 * raystage::ImageRMSE(image, base), MeanAlpha(image));
  }
}
} // namespace

int TestRaystageExtremeSpacing(int, char*[])
{
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever(); // errors are expected here
  raystage::FloatImage base, litBase;
  if (!Render({ 1.0, 0.0 }, base, false) || !Render({ 1.0, 0.0 }, litBase, true) ||
    MeanAlpha(base) < 0.1)
  {
    std::printf("FAILED: the base image (spacing 1, origin 0) could not be rendered or is blank\n");
    return 1;
  }
  const double lighting = 255.0 * raystage::ImageRMSE(litBase, base);
  std::printf("spacing 1: Phong against unlit %.2f/255 (the lit cases light)\n", lighting);
  if (!(lighting > 5.0))
  {
    std::printf("FAILED: Phong must change the image\n");
    return 1;
  }
  const Placement drawn[] = { { 1e30, 0.0 }, { 1e30, 1e30 }, { 1e30, -1e30 }, { 1e-20, 0.0 },
    { 1e-20, 1e-20 } };
  int failures = 0;
  for (const Placement& p : drawn)
  {
    failures += CheckDrawn(p, base, false);
    failures += CheckDrawn(p, litBase, true);
  }
  failures += CheckRefused({ 1e-30, 0.0 }, "spacing (1e-30, 1e-30, 1e-30)");
  failures += CheckRefused({ 1e-30, 1e-30 }, "spacing (1e-30, 1e-30, 1e-30)");
  failures += CheckRefused({ 1.0, 1e30 }, "origin (1e+30, 1e+30, 1e+30)");
  const Placement compared[] = { { 1e30, 0.0 }, { 1e-20, 0.0 }, { 1e-30, 0.0 } };
  PrintStock(compared, 3);
  return failures == 0 ? 0 : 1;
}
