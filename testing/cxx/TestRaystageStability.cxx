// Numerical stability: ray setup happens in texture space, so where the volume
// sits and how large it is must not change the image. Marschner-Lobb 41^3 is
// placed with origin 0, 1e6 and -1e7 (on every axis) and spacing 1, 1e-4 and 1e4
// (all 9 combinations), the opacity unit distance scaled with the spacing (2
// voxels) and the camera framed the same way relative to the volume (reset on
// its bounds, then orbited). Each image, read unquantised from a float
// framebuffer, must be within RMSE 1/255 of the one at origin 0, spacing 1, and
// no channel of any image may be NaN or Inf. A tenth render puts NaN, +Inf and
// -Inf voxels into the volume: the output must still be finite everywhere.
// Prints every RMSE, and for comparison (not asserted) the stock GPU ray
// caster's RMSE under the same moves.
#include "RaystageChecks.h"
#include "RaystageFloatFramebuffer.h"
#include "RaystageTestUtilities.h"

#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <limits>
#include <string>

namespace
{
constexpr int Size = 128;

// Renders `image` with a fresh Raystage mapper (default settings), or the stock
// GPU ray caster at the same sampling, in a fresh float-framebuffer window, the
// camera framed on the volume.
bool Render(vtkImageData* image, double unitDistance, raystage::FloatImage& out, bool stock = false)
{
  vtkSmartPointer<vtkVolumeMapper> mapper;
  if (stock)
  {
    mapper = raystage_test::MakeStockMapper(image, image->GetSpacing()[0] / 2.0);
  }
  else
  {
    mapper = vtkSmartPointer<vtkRaystageMapper>::New();
    mapper->SetInputData(image);
  }
  auto volume = raystage_test::MakeVolume(mapper, raystage_test::MakeProperty(0.0, 1.0, unitDistance));
  vtkRenderer* renderer;
  auto window = raystage_test::MakeFloatScene(volume, Size, Size, 30, 20, &renderer);
  return raystage_test::RenderFloat(renderer, out);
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

void Place(vtkImageData* image, double origin, double spacing)
{
  image->SetOrigin(origin, origin, origin);
  image->SetSpacing(spacing, spacing, spacing);
}

// The image at one origin and spacing against the base: RMSE below 1/255, nothing non-finite.
int CheckMove(vtkImageData* image, double origin, double spacing, const raystage::FloatImage& base)
{
  Place(image, origin, spacing);
  raystage::FloatImage rendered;
  if (!Render(image, 2.0 * spacing, rendered))
  {
    std::printf("origin %g, spacing %g: FAILED: no float image\n", origin, spacing);
    return 1;
  }
  const long long bad = raystage_test::CountNonFinite(rendered);
  const raystage::ImageComparison cmp = raystage::CompareImages(rendered, base);
  std::printf("origin %g, spacing %g: RMSE %.4f/255, max abs %.3f/255 against the base; "
              "%lld non-finite values\n",
    origin, spacing, 255.0 * cmp.RMSE, 255.0 * cmp.MaxAbsError, bad);
  int failures = 0;
  if (!cmp.Valid || !(cmp.RMSE < 1.0 / 255.0))
  {
    std::printf("origin %g, spacing %g: FAILED: RMSE must be below 1/255\n", origin, spacing);
    ++failures;
  }
  if (bad)
  {
    std::printf("origin %g, spacing %g: FAILED: NaN or Inf in the output\n", origin, spacing);
    ++failures;
  }
  return failures;
}

// For comparison only (not asserted): the stock GPU ray caster under the same
// moves (ParaView bug 21265: large coordinates).
void PrintStockMoves(vtkImageData* image)
{
  raystage::FloatImage stockBase;
  Place(image, 0, 1);
  if (!Render(image, 2.0, stockBase, true))
  {
    return;
  }
  for (double origin : { 1e6, -1e7 })
  {
    for (double spacing : { 1.0, 1e-4, 1e4 })
    {
      Place(image, origin, spacing);
      raystage::FloatImage rendered;
      if (Render(image, 2.0 * spacing, rendered, true))
      {
        std::printf("(stock, not asserted) origin %g, spacing %g: RMSE %.3f/255 against its "
                    "base; %lld non-finite values\n",
          origin, spacing, 255.0 * raystage::ImageRMSE(rendered, stockBase),
          raystage_test::CountNonFinite(rendered));
      }
    }
  }
}

// Non-finite voxels: the mapper replaces them (as the reference does); nothing
// non-finite may reach the output.
int CheckNonFiniteVoxels(vtkImageData* image)
{
  Place(image, 0, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const double specials[] = { std::numeric_limits<double>::quiet_NaN(),
    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); i += 97)
  {
    scalars->SetComponent(i, 0, specials[(i / 97) % 3]);
  }
  scalars->Modified();
  raystage::FloatImage withSpecials;
  const bool rendered = Render(image, 2.0, withSpecials);
  const long long bad = rendered ? raystage_test::CountNonFinite(withSpecials) : -1;
  std::printf("NaN/Inf voxels (every 97th point): %lld non-finite output values, mean alpha %.3f\n",
    bad, rendered ? MeanAlpha(withSpecials) : 0.0);
  return rendered && bad == 0 ? 0 : raystage_checks::Fail("NaN or Inf voxels reach the output");
}
} // namespace

int TestRaystageStability(int, char*[])
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  raystage::FloatImage base;
  Place(image, 0, 1);
  if (!Render(image, 2.0, base) || MeanAlpha(base) < 0.1)
  {
    std::printf("FAILED: the base image (origin 0, spacing 1) could not be rendered or is blank\n");
    return 1;
  }
  std::printf("origin 0, spacing 1: the base image, mean alpha %.3f\n", MeanAlpha(base));

  int failures = 0;
  for (double origin : { 0.0, 1e6, -1e7 })
  {
    for (double spacing : { 1.0, 1e-4, 1e4 })
    {
      failures += CheckMove(image, origin, spacing, base);
    }
  }
  PrintStockMoves(image);
  failures += CheckNonFiniteVoxels(image);
  return failures == 0 ? 0 : 1;
}
