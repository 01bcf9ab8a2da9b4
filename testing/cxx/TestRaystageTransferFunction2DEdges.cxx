// A 2D transfer function read past its edges (issue 21): on waves of 7, 8 and
// 9 voxels (33^3) VTK's normalised gradient magnitude (|grad f| * mean voxel /
// (0.25 * range), stock's central difference) reaches about 1.5, past the top
// of the function's image, as when ParaView's 2D editor was not rescaled to
// the data. The stock GPU ray caster reads such samples at the image's edge
// (GL_CLAMP_TO_EDGE, the lookup not range-tested); so must Raystage's
// transfer_function_2d.glsl and its 2D block rule (empty-space skipping must
// not drop them). Checked, at 8 samples per voxel with opacities per sample
// (unit distance = sample distance: stock does not correct a 2D function):
// - one box over the whole image, each row the 1D function: Raystage's image
//   within 4/255 of its 1D image and within 2/255 of stock's 2D image;
// - only the top two rows opaque (only samples at or past the top show):
//   something drawn, skipping on equal to skipping off (0.5/255), and within
//   0.2 of stock's coverage (a hard edge on the gradient axis: RMSE printed);
// - the 2D block rule itself (raystage::OpacityTable2D): a block whose
//   gradients all lie past the top is visible when the top row is.
// Prints every figure and the fraction of voxels past the top.
#include "RaystageFloatFramebuffer.h"
#include "RaystageProperties.h" // RaystageToolkit
#include "RaystageTestUtilities.h"

#include "BlockClassification.h"
#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <functional>

namespace
{
constexpr int N = 33;
constexpr double Rate = 8.0;
constexpr double Voxel = 2.0 / (N - 1);

vtkSmartPointer<vtkImageData> MakeWaves()
{
  const double pi2 = 2.0 * std::acos(-1.0);
  return raystage_test::MakeGrid(N, Voxel, -1.0, "waves", [=](int i, int j, int k) {
    return 0.5 + 0.5 * std::sin(pi2 * i / 7.0) * std::sin(pi2 * j / 8.0) * std::sin(pi2 * k / 9.0);
  });
}

// The fraction of inner voxels whose stock-normalised gradient magnitude is past 1.
double FractionPastTop(vtkImageData* image)
{
  vtkDataArray* v = image->GetPointData()->GetScalars();
  double range[2];
  v->GetRange(range);
  auto at = [&](int i, int j, int k) { return v->GetTuple1((k * N + j) * N + i); };
  int past = 0, all = 0;
  for (int k = 1; k + 1 < N; ++k)
  {
    for (int j = 1; j + 1 < N; ++j)
    {
      for (int i = 1; i + 1 < N; ++i, ++all)
      {
        const double gx = at(i + 1, j, k) - at(i - 1, j, k), gy = at(i, j + 1, k) - at(i, j - 1, k);
        const double gz = at(i, j, k + 1) - at(i, j, k - 1);
        const double g = 0.5 * std::sqrt(gx * gx + gy * gy + gz * gz); // per voxel
        past += g / (0.25 * (range[1] - range[0])) > 1.0 ? 1 : 0;
      }
    }
  }
  return static_cast<double>(past) / all;
}

// Low opacities per sample over [0, 1] (the scene's 1D function).
vtkSmartPointer<vtkVolumeProperty> MakeBaseProperty()
{
  auto property = raystage_test::MakeProperty(0.0, 1.0, Voxel / Rate);
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
  opacity->RemoveAllPoints();
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.3, 0.0);
  opacity->AddPoint(0.5, 0.03);
  opacity->AddPoint(0.75, 0.06);
  opacity->AddPoint(1.0, 0.09);
  return property;
}

// A 256 x 256 function, fill(value, gradient, rgba) over [0, 1]^2, made for a gradient
// range of 0.1 (origin and spacing, which no ray caster reads), set as the property's.
void SetFunction2D(vtkVolumeProperty* property, const std::function<void(double, double, double*)>& fill)
{
  raystage_toolkit::SetUnitTransferFunction2D(property, fill);
}
} // namespace

namespace
{
struct Scene
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkRenderer* Renderer = nullptr;
  vtkSmartPointer<vtkImageData> Image = MakeWaves();

  Scene()
  {
    this->Window = raystage_test::MakeWindow(128, 128, &this->Renderer);
    raystage_test::UseFloatFramebuffer(this->Renderer);
  }

  raystage::FloatImage Render(vtkVolumeMapper* mapper, vtkVolumeProperty* property)
  {
    this->Renderer->RemoveAllViewProps();
    this->Renderer->AddVolume(raystage_test::MakeVolume(mapper, property));
    raystage_test::FrameCameraFromFront(this->Renderer, 30, 20);
    raystage::FloatImage image;
    raystage_test::RenderFloat(this->Renderer, image);
    this->Renderer->RemoveAllViewProps();
    return image;
  }

  raystage::FloatImage Raystage(vtkVolumeProperty* property, bool twoD, bool skipping = true)
  {
    vtkNew<vtkRaystageMapper> mapper;
    mapper->SetInputData(this->Image);
    mapper->SetSamplingRate(Rate);
    mapper->SetEmptySpaceSkipping(skipping);
    mapper->SetClassificationMode(twoD ? vtkRaystageMapper::TRANSFER_FUNCTION_2D
                                       : vtkRaystageMapper::TRANSFER_FUNCTION_1D);
    return this->Render(mapper, property);
  }

  raystage::FloatImage Stock(vtkVolumeProperty* property)
  {
    return this->Render(raystage_test::MakeStockMapper(this->Image, Voxel / Rate), property);
  }
};

double RMSE255(const raystage::FloatImage& a, const raystage::FloatImage& b)
{
  return 255.0 * raystage::ImageRMSE(a, b);
}

double Coverage(const raystage::FloatImage& image)
{
  size_t covered = 0;
  for (size_t p = 3; p < image.Pixels.size(); p += 4)
  {
    covered += image.Pixels[p] > 0.02f ? 1 : 0;
  }
  return image.Pixels.empty() ? 0.0 : 4.0 * covered / image.Pixels.size();
}
} // namespace

namespace
{
// One box over the whole image, each row the 1D function.
int CheckWholeImage(Scene& scene)
{
  auto oneD = MakeBaseProperty();
  auto twoD = MakeBaseProperty();
  SetFunction2D(twoD, [&](double value, double, double* c) {
    twoD->GetRGBTransferFunction()->GetColor(value, c);
    c[3] = twoD->GetScalarOpacity()->GetValue(value);
  });
  const raystage::FloatImage raystage1D = scene.Raystage(oneD, false);
  const raystage::FloatImage raystage2D = scene.Raystage(twoD, true);
  const raystage::FloatImage unskipped = scene.Raystage(twoD, true, false);
  const raystage::FloatImage stock2D = scene.Stock(twoD);
  const double to1D = RMSE255(raystage2D, raystage1D), toStock = RMSE255(raystage2D, stock2D);
  const double skipping = RMSE255(raystage2D, unskipped);
  std::printf("whole image: Raystage 2D against its 1D %.3f/255, against stock 2D %.3f/255, "
              "skipping on against off %.4f/255; (stock 2D against stock 1D %.3f/255)\n",
    to1D, toStock, skipping, RMSE255(stock2D, scene.Stock(oneD)));
  if (!(to1D < 4.0) || !(toStock < 2.0) || !(skipping < 0.5))
  {
    std::printf("FAILED: the whole-image function must draw its 1D function's image\n");
    return 1;
  }
  return 0;
}

// Only the top two rows opaque: only samples at or past the top show.
int CheckTopRows(Scene& scene)
{
  auto property = MakeBaseProperty();
  SetFunction2D(property, [](double, double gradient, double* c) {
    c[0] = 1.0, c[1] = 0.6, c[2] = 0.2, c[3] = gradient > 0.99 ? 0.06 : 0.0;
  });
  const raystage::FloatImage skipped = scene.Raystage(property, true);
  const raystage::FloatImage unskipped = scene.Raystage(property, true, false);
  const raystage::FloatImage stock = scene.Stock(property);
  const double skipping = RMSE255(skipped, unskipped);
  std::printf("top rows only: coverage Raystage %.3f, stock %.3f; skipping on against off "
              "%.4f/255; (against stock %.2f/255: a hard edge on the gradient axis)\n",
    Coverage(skipped), Coverage(stock), skipping, RMSE255(skipped, stock));
  if (!(Coverage(skipped) > 0.1) || !(std::abs(Coverage(skipped) - Coverage(stock)) < 0.2) ||
    !(skipping < 0.5))
  {
    std::printf("FAILED: samples past the top must show, with skipping as without\n");
    return 1;
  }
  return 0;
}

// The 2D block rule: gradients past the table's top read its top row.
int CheckBlockRule()
{
  const int n = 4;
  std::vector<float> opacity(n * n, 0.0f);
  opacity[(n - 1) * n + 1] = 0.5f; // top row, second column
  const raystage::OpacityTable2D table(opacity, n, n);
  const bool dropped = table.IsTransparentOver({ 0.3f, 0.4f }, { 1.5f, 3.0f });
  const bool empty = table.IsTransparentOver({ 0.3f, 0.4f }, { 0.0f, 0.5f });
  std::printf("block rule: gradients 1.5-3 past the top %s, 0-0.5 %s; sample past the top %.3f\n",
    dropped ? "EMPTY" : "visible", empty ? "empty" : "VISIBLE", table.Sample(0.375, 2.0));
  if (dropped || !empty || !(table.Sample(0.375, 2.0) > 0.4))
  {
    std::printf("FAILED: the block rule must read the table's edge past its range\n");
    return 1;
  }
  return 0;
}
} // namespace

int TestRaystageTransferFunction2DEdges(int, char*[])
{
  Scene scene;
  std::printf("waves: %.1f%% of the voxels have a normalised gradient past 1\n",
    100.0 * FractionPastTop(scene.Image));
  int failures = CheckBlockRule();
  failures += CheckWholeImage(scene);
  failures += CheckTopRows(scene);
  return failures == 0 ? 0 : 1;
}
