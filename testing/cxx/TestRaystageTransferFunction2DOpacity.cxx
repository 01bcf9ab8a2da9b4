// Issue 24, item 2: a box of ParaView's 2D transfer-function editor drew
// fainter in Raystage than in stock Volume. Which of the two reads the box's
// opacity right, settled with the CPU reference (its 2D classifier,
// ReferenceTransferFunction2D.h, which reads the function image as given: no
// resampling, the gradient axis as documented, straight colour, and the alpha
// as the opacity over a length it is told).
//
// The scene is ParaView's at a still render: a generated volume (ParaView's
// Wavelet at 64^3 and at 32^3, spacing 1), unit distance sqrt(3) (ParaView's
// default for unit spacing), one editor box (vtkPVTransferFunction2D) over
// 35-95% of the values and 0-60% of the gradient axis, and the stock mapper
// as Volume drives it (vtkSmartVolumeMapper at a still render: no automatic
// sample distance, LockSampleDistanceToInputSpacing, so its sample distance is
// vtkVolumeMapper::SpacingAdjustedSampleDistance, 0.316 at 64^3). Images are
// float RGBA over transparent black (RaystageFloatFramebuffer); RMSE over the
// pixels either image covers, in 1/255.
//
// Printed and checked (figures here, 64^3 / 32^3): stock against the reference whose alpha is per the
// stock sample distance (close: stock takes the texel's alpha at each sample,
// vtkOpenGLVolumeTransferFunction2D does not correct it) and against the one
// per the unit distance (far): 1.38 / 1.64 against 34.3 / 45.0; Raystage's
// OPACITY_PER_UNIT_DISTANCE (what the representation drew before) against the
// unit-distance reference (close, 0.49 / 0.58) and stock (far, 34.0 / 44.8, mean
// red 206 against 238, and the same at 16 samples per voxel: not sampling);
// OPACITY_PER_STOCK_SAMPLE (the representation now) against the stock-sample
// reference (1.30 / 2.57) and stock (1.66 / 2.85). For information: stock at
// half its sample distance, whose box then draws more opaque (its 2D opacity
// is per sample).
#include "RaystageTestUtilities.h"

#include "vtkRaystageMapper.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPVTransferFunction2D.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
constexpr int ImageSize = 160;

struct Covered
{
  double RMSE = 0.0;    // 1/255, RGB over the pixels either image covers
  double RedA = 0.0;    // mean premultiplied red of those pixels, 1/255
  double RedB = 0.0;
  double Fraction = 0.0; // of the image
};

Covered CompareCovered(const raystage::FloatImage& a, const raystage::FloatImage& b)
{
  Covered c;
  double sum = 0.0;
  long count = 0;
  const std::size_t pixels = a.Pixels.size() / 4;
  for (std::size_t p = 0; p < pixels && a.Pixels.size() == b.Pixels.size(); ++p)
  {
    if (std::max(a.Pixels[4 * p + 3], b.Pixels[4 * p + 3]) < 1.0f / 255.0f)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const double d = a.Pixels[4 * p + k] - b.Pixels[4 * p + k];
      sum += d * d;
    }
    c.RedA += a.Pixels[4 * p];
    c.RedB += b.Pixels[4 * p];
    ++count;
  }
  if (count > 0)
  {
    c.RMSE = 255.0 * std::sqrt(sum / (3.0 * count));
    c.RedA *= 255.0 / count;
    c.RedB *= 255.0 / count;
    c.Fraction = static_cast<double>(count) / pixels;
  }
  return c;
}

// ParaView's colour and opacity functions (unused in 2D mode, set as ParaView
// sets them) and the editor's function with one box.
vtkSmartPointer<vtkVolumeProperty> MakeProperty(vtkImageData* image)
{
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(range[0], 0.2, 0.3, 0.8);
  color->AddRGBPoint(range[1], 0.7, 0.0, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0], 0.0);
  opacity->AddPoint(range[1], 1.0);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->SetScalarOpacityUnitDistance(std::sqrt(3.0));
  vtkNew<vtkPVTransferFunction2D> editor;
  editor->SetRange(range[0], range[1], 0.0, 1.0);
  editor->SetOutputDimensions(256, 256);
  const double width = range[1] - range[0];
  editor->AddControlBox(range[0] + 0.35 * width, 0.0, 0.6 * width, 0.6, 1.0, 0.2, 0.1, 0.4);
  editor->Build();
  vtkNew<vtkImageData> function;
  function->DeepCopy(editor->GetFunction());
  property->SetTransferFunction2D(function);
  property->SetTransferFunctionModeTo2D();
  return property;
}

struct Scene
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkRenderer* Renderer = nullptr;
  vtkImageData* Image = nullptr;
  vtkVolumeProperty* Property = nullptr;
};

raystage::FloatImage RenderWith(Scene& scene, vtkVolumeMapper* mapper)
{
  auto volume = raystage_test::MakeVolume(mapper, scene.Property);
  scene.Renderer->RemoveAllViewProps();
  scene.Renderer->AddVolume(volume);
  raystage::FloatImage image;
  raystage_test::RenderFloat(scene.Renderer, image);
  return image;
}

raystage::FloatImage RenderRaystage(Scene& scene, int opacity, double rate)
{
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(scene.Image);
  mapper->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_2D);
  mapper->SetTransferFunction2DOpacity(opacity);
  mapper->SetSamplingRate(rate);
  mapper->SetEarlyRayTermination(1.0);
  return RenderWith(scene, mapper);
}

// The stock mapper as ParaView's Volume drives it at a still render.
raystage::FloatImage RenderStock(Scene& scene)
{
  vtkNew<vtkSmartVolumeMapper> mapper;
  mapper->SetInputData(scene.Image);
  mapper->SetRequestedRenderModeToGPU();
  return RenderWith(scene, mapper);
}

raystage::FloatImage RenderStockAt(Scene& scene, double sampleDistance)
{
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(scene.Image);
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetSampleDistance(static_cast<float>(sampleDistance));
  return RenderWith(scene, mapper);
}

raystage::FloatImage RenderReference(Scene& scene, double opacityDistance)
{
  vtkNew<vtkRaystageReferenceRenderer> reference;
  reference->SetInputData(scene.Image);
  reference->SetVolumeProperty(scene.Property);
  reference->SetFromRenderer(scene.Renderer);
  reference->SetTransferFunction2DUnitDistance(opacityDistance);
  reference->SetSamplesPerVoxel(4.0);
  reference->SetConvergenceTolerance(2e-4);
  reference->AutomaticConvergenceOn();
  reference->Update();
  raystage::FloatImage image;
  vtkRaystageReferenceUtilities::ToFloatImage(reference->GetOutput(), image);
  std::printf("  reference, alpha per %.4f: %g samples/voxel, converged %d\n", opacityDistance,
    reference->GetLastSamplesPerVoxel(), reference->GetLastConverged());
  return image;
}

// Prints a comparison; true when its RMSE is below `below` (or above `above`).
bool Report(const char* what, const raystage::FloatImage& a, const raystage::FloatImage& b,
  double below, double above = -1.0)
{
  const Covered c = CompareCovered(a, b);
  const bool ok = c.Fraction > 0.05 && (below > 0 ? c.RMSE < below : true) &&
    (above > 0 ? c.RMSE > above : true);
  std::printf("  %-58s RMSE %7.3f/255 over %4.1f%%, mean red %6.1f vs %6.1f  %s\n", what, c.RMSE,
    100.0 * c.Fraction, c.RedA, c.RedB,
    below <= 0 && above <= 0 ? "(information)"
                             : (ok ? (above > 0 ? "ok (apart)" : "ok") : "FAILED"));
  return ok;
}

int CompareVolume(int n)
{
  Scene scene;
  scene.Window = raystage_test::MakeWindow(ImageSize, ImageSize, &scene.Renderer);
  raystage_test::UseFloatFramebuffer(scene.Renderer);
  auto image = raystage_test::MakeWaveletVolume(n);
  auto property = MakeProperty(image);
  scene.Image = image;
  scene.Property = property;
  vtkNew<vtkRaystageMapper> probe;
  probe->SetInputData(image);
  probe->SetTransferFunction2DOpacity(vtkRaystageMapper::OPACITY_PER_STOCK_SAMPLE);
  const double stockDistance = probe->GetTransferFunction2DUnitDistance(property);
  const double unit = property->GetScalarOpacityUnitDistance();
  std::printf("Wavelet %d^3: unit distance %.4f, stock still-render sample distance %.4f\n", n,
    unit, stockDistance);
  scene.Renderer->AddVolume(raystage_test::MakeVolume(probe, property));
  raystage_test::FrameCamera(scene.Renderer, 30, 20);
  const auto perStock = RenderReference(scene, stockDistance);
  const auto perUnit = RenderReference(scene, unit);
  const auto stock = RenderStock(scene);
  const auto before = RenderRaystage(scene, vtkRaystageMapper::OPACITY_PER_UNIT_DISTANCE, 2.0);
  const auto before16 = RenderRaystage(scene, vtkRaystageMapper::OPACITY_PER_UNIT_DISTANCE, 16.0);
  const auto after = RenderRaystage(scene, vtkRaystageMapper::OPACITY_PER_STOCK_SAMPLE, 2.0);
  int failures = 0;
  failures += Report("stock vs reference (alpha per stock sample)", stock, perStock, 2.5) ? 0 : 1;
  failures += Report("stock vs reference (alpha per unit distance)", stock, perUnit, -1, 5.0) ? 0 : 1;
  failures += Report("Raystage per unit distance vs its reference", before, perUnit, 1.5) ? 0 : 1;
  failures += Report("Raystage per unit distance vs stock (before)", before, stock, -1, 5.0) ? 0 : 1;
  failures += Report("  the same at 16 samples/voxel", before16, stock, -1, 5.0) ? 0 : 1;
  // At 32^3 the box is opaque within a voxel (alpha 0.4 per 0.158): 2 samples per
  // voxel leaves 2.6/255 of sampling error, 8 about half a level.
  failures += Report("Raystage per stock sample vs its reference", after, perStock, 3.0) ? 0 : 1;
  Report("  the same at 8 samples/voxel",
    RenderRaystage(scene, vtkRaystageMapper::OPACITY_PER_STOCK_SAMPLE, 8.0), perStock, -1);
  failures += Report("Raystage per stock sample vs stock (after)", after, stock, 3.0) ? 0 : 1;
  Report("stock at half its sample distance vs reference (per sample)",
    RenderStockAt(scene, 0.5 * stockDistance), perStock, -1);
  return failures;
}
} // namespace

int TestRaystageTransferFunction2DOpacity(int, char*[])
{
  int failures = 0;
  for (int n : { 64, 32 })
  {
    failures += CompareVolume(n);
  }
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
