// Raystage's 2D transfer function against VTK's stock GPU ray caster (what
// ParaView's "Volume" draws) in the same process, scene and property. The 2D
// functions are made as ParaView's editor makes them (vtkPVTransferFunction2D::
// Build): an RGBA image with origin (Range[0], Range[2]) and spacing
// ((Range[1] - Range[0]) / width, (Range[3] - Range[2]) / height), the value
// axis over the data range and the gradient axis in data units per world
// length up to the largest gradient magnitude of the volume (as the editor's
// histogram shows it, e.g. Range [0, 197, 0, 110]). Boxes at gradient 5-20,
// 20-60, 40-80 and 70-105 of a 0-110 axis, made by vtkPVTransferFunction2D
// itself (Gaussian box textures), each alone; on a field of short waves
// (gradient magnitudes across the whole axis) at spacing 1 and (0.5, 2, 3), and
// on ../shared/data/neghip.vti (as is and stretched) when present.
// Pass: per box RMSE against stock < 4/255 and the same amount drawn (within
// 3%) at 8 samples per voxel, and under 2/255 between the two converged images
// (32 samples per voxel). At 8 the 2/255 target is met by 12 of the 16 boxes;
// the other four are sampling error (each ray caster against its own converged
// image: e.g. waves 5-20, Raystage 1.46, stock 2.49), and sharp edges of a
// transfer function differ by 2.2-4/255 between the two ray casters here on
// the value axis alone ("hard value edges"), from their different sample
// positions. The all-covering 2D function must equal the same 1D function
// within 1/255 in Raystage. Prints every figure.
//
// Per box it also prints each ray caster against its own image at 4 x the
// rate (stock's 2D opacities made for that rate: it does not correct them)
// and the two converged images against each other: what is left between the
// converged images is a difference of models, the rest is sampling. The
// gradient axis is checked on its own first: on a ramp of n points stock reads
// n / (n - 1) times the one-voxel central difference (its difference spans
// n / (n - 1) voxels each way, see vtkRaystageModuleUniforms::StockLookupGradient),
// and so must Raystage (within one 8-bit step).
#include "RaystageTestUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPVTransferFunction2D.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkXMLImageDataReader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace
{
constexpr int FunctionSize = 256;
constexpr double SamplesPerVoxel = 8.0;

// sin x sin y sin z over wavelengths of 9, 11 and 13 voxels (data range about [-1, 1]).
vtkSmartPointer<vtkImageData> MakeWaves(int n, const double spacing[3])
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(-0.5 * (n - 1) * spacing[0], -0.5 * (n - 1) * spacing[1], 0.0);
  vtkNew<vtkFloatArray> values;
  values->SetName("waves");
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  const double pi2 = 2.0 * std::acos(-1.0);
  vtkIdType id = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        values->SetValue(id++,
          static_cast<float>(std::sin(pi2 * (i + 0.3) / 9.0) * std::sin(pi2 * (j + 0.6) / 11.0) *
            std::sin(pi2 * (k + 0.2) / 13.0)));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// The largest central-difference gradient magnitude (data units per world length).
double LargestGradient(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  const double* s = image->GetSpacing();
  vtkDataArray* v = image->GetPointData()->GetScalars();
  auto at = [&](int i, int j, int k) {
    return v->GetComponent((static_cast<vtkIdType>(k) * dims[1] + j) * dims[0] + i, 0);
  };
  double largest = 0.0;
  for (int k = 1; k + 1 < dims[2]; ++k)
  {
    for (int j = 1; j + 1 < dims[1]; ++j)
    {
      for (int i = 1; i + 1 < dims[0]; ++i)
      {
        const double gx = (at(i + 1, j, k) - at(i - 1, j, k)) / (2 * s[0]);
        const double gy = (at(i, j + 1, k) - at(i, j - 1, k)) / (2 * s[1]);
        const double gz = (at(i, j, k + 1) - at(i, j, k - 1)) / (2 * s[2]);
        largest = std::max(largest, std::sqrt(gx * gx + gy * gy + gz * gz));
      }
    }
  }
  return largest;
}

// An RGBA image as vtkPVTransferFunction2D::Build makes it over range
// (xmin, xmax, ymin, ymax), filled by fill(pixel centre x, pixel low edge y, rgba).
template <typename Fill>
vtkSmartPointer<vtkImageData> MakeEditorFunction(const double range[4], Fill fill)
{
  const int n = FunctionSize;
  const double sx = (range[1] - range[0]) / n, sy = (range[3] - range[2]) / n;
  auto function = raystage_test::MakeTransferFunction2D(
    n, n, [&](int i, int j, float c[4]) { fill(range[0] + i * sx, range[2] + j * sy, i, c); });
  function->SetOrigin(range[0], range[2], 0.0);
  function->SetSpacing(sx, sy, 1.0);
  return function;
}

struct Box
{
  const char* Name;
  double Y0, Y1; // on a 0-110 gradient axis (fractions of the editor's range x 110)
  float Rgba[4];
};

const Box Boxes[] = {
  { "gradient 5-20", 5, 20, { 1.0f, 0.3f, 0.1f, 0.6f } },
  { "gradient 20-60", 20, 60, { 0.2f, 0.9f, 0.3f, 0.5f } },
  { "gradient 40-80", 40, 80, { 0.2f, 0.4f, 1.0f, 0.5f } },
  { "gradient 70-105", 70, 105, { 1.0f, 0.9f, 0.2f, 0.6f } },
};

// ParaView's own function (vtkPVTransferFunction2D, its Gaussian box texture)
// with one box over values [25%, 95%] of the data range.
vtkSmartPointer<vtkImageData> MakeEditorBoxFunction(const double range[4], const Box& box)
{
  vtkNew<vtkPVTransferFunction2D> editor;
  editor->SetRange(range[0], range[1], range[2], range[3]);
  editor->SetOutputDimensions(FunctionSize, FunctionSize);
  const double x0 = range[0] + 0.25 * (range[1] - range[0]);
  const double y0 = range[2] + box.Y0 / 110 * (range[3] - range[2]);
  editor->AddControlBox(x0, y0, 0.7 * (range[1] - range[0]),
    (box.Y1 - box.Y0) / 110 * (range[3] - range[2]), box.Rgba[0], box.Rgba[1], box.Rgba[2],
    box.Rgba[3]);
  editor->Build();
  auto function = vtkSmartPointer<vtkImageData>::New();
  function->DeepCopy(editor->GetFunction());
  return function;
}

// A hard-edged box over values [25%, 95%] and all gradients (for information:
// how far the two ray casters differ on a sharp edge of the value axis alone).
vtkSmartPointer<vtkImageData> MakeHardValueBox(const double range[4])
{
  const double x0 = range[0] + 0.25 * (range[1] - range[0]);
  const double x1 = range[0] + 0.95 * (range[1] - range[0]);
  return MakeEditorFunction(range, [&](double x, double, int, float c[4]) {
    if (x >= x0 && x < x1)
    {
      c[0] = 1.0f, c[1] = 0.9f, c[2] = 0.2f, c[3] = 0.3f;
    }
  });
}

// A 1D function over the data range and the 2D function whose every row equals it.
void MakeEqualFunctions(const double range[4], vtkVolumeProperty* property1D,
  vtkSmartPointer<vtkImageData>& function2D)
{
  const double lo = range[0], hi = range[1];
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, 0.1, 0.2, 0.8);
  color->AddRGBPoint(lo + 0.5 * (hi - lo), 0.2, 0.8, 0.3);
  color->AddRGBPoint(hi, 0.9, 0.3, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, 0.0);
  opacity->AddPoint(lo + 0.3 * (hi - lo), 0.02);
  opacity->AddPoint(hi, 0.4);
  property1D->SetColor(color);
  property1D->SetScalarOpacity(opacity);
  // Column i sits at fraction i / (width - 1) of the value axis (VTK's image convention).
  function2D = MakeEditorFunction(range, [&](double, double, int i, float c[4]) {
    const double v = lo + (hi - lo) * i / (FunctionSize - 1.0);
    double rgb[3];
    color->GetColor(v, rgb);
    c[0] = static_cast<float>(rgb[0]), c[1] = static_cast<float>(rgb[1]);
    c[2] = static_cast<float>(rgb[2]), c[3] = static_cast<float>(opacity->GetValue(v));
  });
}
} // namespace

namespace
{
struct Scene
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkRenderer* Renderer = nullptr;
};

// Renders one volume prop alone in the scene's window (same camera every time).
vtkSmartPointer<vtkImageData> RenderAlone(Scene& scene, vtkVolume* volume)
{
  scene.Renderer->RemoveAllViewProps();
  scene.Renderer->AddVolume(volume);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 1);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  raystage_test::FrameCamera(scene.Renderer, 30, 20);
  return raystage_test::Capture(scene.Window);
}

vtkSmartPointer<vtkVolumeProperty> MakeBaseProperty(vtkImageData* image)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  property->SetScalarOpacityUnitDistance(raystage_test::MinimumSpacing(image) / SamplesPerVoxel);
  return property;
}

// The same function with each texel's opacity a made 1 - (1 - a)^(1 / k): the
// stock mapper does not correct a 2D function's opacities for its sample
// distance (vtkOpenGLVolumeTransferFunction2D ignores it), so at k times the
// rate it needs this function to draw what the original draws at the base rate.
vtkSmartPointer<vtkImageData> OpacityForRate(vtkImageData* function, double k)
{
  auto thinner = vtkSmartPointer<vtkImageData>::New();
  thinner->DeepCopy(function);
  vtkDataArray* rgba = thinner->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < rgba->GetNumberOfTuples(); ++i)
  {
    const double a = std::min(1.0, std::max(0.0, rgba->GetComponent(i, 3)));
    rgba->SetComponent(i, 3, 1.0 - std::pow(1.0 - a, 1.0 / k));
  }
  return thinner;
}

// Both ray casters at ConvergedFactor times the rate: how far each one's image at
// the test's rate is from its own converged image, and how far the two converged
// images are apart (what sample positions cannot explain); returns that.
double CompareConverged(Scene& scene, const raystage_test::ComparedVolumes& volumes,
  vtkImageData* raystage, vtkImageData* stock)
{
  constexpr double factor = 4.0;
  vtkVolumeProperty* property = volumes.StockVolume->GetProperty();
  vtkSmartPointer<vtkImageData> function = property->GetTransferFunction2D();
  const double spacing = volumes.Stock->GetSampleDistance();
  volumes.Raystage->SetSamplingRate(SamplesPerVoxel * factor);
  volumes.Stock->SetSampleDistance(static_cast<float>(spacing / factor));
  auto raystageConverged = RenderAlone(scene, volumes.RaystageVolume);
  property->SetTransferFunction2D(OpacityForRate(function, factor));
  auto stockConverged = RenderAlone(scene, volumes.StockVolume);
  property->SetTransferFunction2D(function);
  volumes.Raystage->SetSamplingRate(SamplesPerVoxel);
  volumes.Stock->SetSampleDistance(static_cast<float>(spacing));
  const double converged = raystage_test::RMSE255(raystageConverged, stockConverged);
  std::printf("      at %g samples/voxel vs %g: Raystage %.3f, stock %.3f /255; converged Raystage "
              "vs converged stock %.3f/255 [2/255 %s]\n",
    SamplesPerVoxel, SamplesPerVoxel * factor, raystage_test::RMSE255(raystage, raystageConverged),
    raystage_test::RMSE255(stock, stockConverged), converged, converged < 2.0 ? "met" : "not met");
  return converged;
}

// Raystage against stock on the property's current 2D function; prints the figures.
bool CompareOnce(Scene& scene, const raystage_test::ComparedVolumes& volumes, const char* name,
  bool guarded)
{
  auto raystage = RenderAlone(scene, volumes.RaystageVolume);
  auto stock = RenderAlone(scene, volumes.StockVolume);
  const double rmse = raystage_test::RMSE255(raystage, stock);
  const double background[3] = { 0.1, 0.1, 0.15 };
  const double content = raystage_test::MeanDifferenceFrom(stock, background);
  const double raystageContent = raystage_test::MeanDifferenceFrom(raystage, background);
  std::printf("  box %-17s RMSE Raystage vs stock %7.3f/255 [2/255 %s] (content: stock %6.2f, "
              "Raystage %6.2f /255)\n",
    name, rmse, rmse < 2.0 ? "met" : "not met", content, raystageContent);
  const double converged = CompareConverged(scene, volumes, raystage, stock);
  // The guard: at the test's rate RMSE under 4/255 (the floor of sharp
  // transfer-function edges between the two ray casters here, see "hard value
  // edges") and the same amount drawn within 3%; converged, under 2/255.
  const bool sameContent = std::abs(raystageContent - content) <= 0.03 * content + 0.1;
  const bool pass = rmse < 4.0 && sameContent && content > 0.5 && converged < 2.0;
  std::printf("      %s\n", guarded ? (pass ? "ok" : "FAILED") : "(information)");
  return pass;
}

// Every box alone, Raystage against stock; returns the number of failures.
int CompareBoxes(Scene& scene, vtkImageData* image, const double range[4])
{
  auto property = MakeBaseProperty(image);
  property->SetTransferFunctionModeTo2D();
  const auto volumes = raystage_test::MakeComparedVolumes(image, property, SamplesPerVoxel);
  volumes.Raystage->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_2D);
  int failures = 0;
  for (const Box& box : Boxes)
  {
    property->SetTransferFunction2D(MakeEditorBoxFunction(range, box));
    failures += CompareOnce(scene, volumes, box.Name, true) ? 0 : 1;
  }
  property->SetTransferFunction2D(MakeHardValueBox(range));
  CompareOnce(scene, volumes, "hard value edges", false);
  return failures;
}

// The all-covering 2D function against the equal 1D function, in Raystage (and stock, for information).
int CompareWith1D(Scene& scene, vtkImageData* image, const double range[4])
{
  auto property1D = MakeBaseProperty(image);
  auto property2D = MakeBaseProperty(image);
  vtkSmartPointer<vtkImageData> function2D;
  MakeEqualFunctions(range, property1D, function2D);
  property2D->SetColor(property1D->GetRGBTransferFunction());
  property2D->SetScalarOpacity(property1D->GetScalarOpacity());
  property2D->SetTransferFunction2D(function2D);
  property2D->SetTransferFunctionModeTo2D();
  const auto one = raystage_test::MakeComparedVolumes(image, property1D, SamplesPerVoxel);
  const auto two = raystage_test::MakeComparedVolumes(image, property2D, SamplesPerVoxel);
  one.Raystage->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_1D);
  two.Raystage->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_2D);
  auto raystage1D = RenderAlone(scene, one.RaystageVolume);
  auto raystage2D = RenderAlone(scene, two.RaystageVolume);
  auto stock1D = RenderAlone(scene, one.StockVolume);
  auto stock2D = RenderAlone(scene, two.StockVolume);
  const double raystage = raystage_test::RMSE255(raystage1D, raystage2D);
  const double stock = raystage_test::RMSE255(stock1D, stock2D);
  const double across = raystage_test::RMSE255(raystage2D, stock2D);
  const double background[3] = { 0.1, 0.1, 0.15 };
  const double content = raystage_test::MeanDifferenceFrom(raystage1D, background);
  const bool pass = raystage < 1.0 && content > 0.5;
  std::printf("  2D over everything vs equal 1D: Raystage %7.3f/255 %s; stock %7.3f/255; "
              "Raystage 2D vs stock 2D %7.3f/255 (content %.2f/255)\n",
    raystage, pass ? "ok" : "FAILED", stock, across, content);
  return pass ? 0 : 1;
}

// f = x on n^3 points at spacing 1: |grad f| = 1 everywhere, at 4 / (n - 1) of the
// gradient axis for a one-voxel central difference. An opaque 2D function whose red
// grows with the row, k * row / (height - 1), k = 0.1 (n - 1), shows 0.4 at that
// height; the centre pixel's red over 0.4 is the factor a ray caster's gradient axis
// has over the one-voxel difference. Prints both; returns the two factors.
void ReadGradientAxis(Scene& scene, int n, double factors[2])
{
  auto ramp = vtkSmartPointer<vtkImageData>::New();
  ramp->SetDimensions(n, n, n);
  ramp->SetOrigin(-0.5 * (n - 1), -0.5 * (n - 1), -0.5 * (n - 1));
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id)
  {
    values->SetValue(id, static_cast<float>(id % n));
  }
  ramp->GetPointData()->SetScalars(values);
  const double k = 0.1 * (n - 1);
  const double range[4] = { 0, n - 1.0, 0, 1 };
  auto property = MakeBaseProperty(ramp);
  property->SetTransferFunctionModeTo2D();
  property->SetTransferFunction2D(MakeEditorFunction(range, [&](double, double y, int, float c[4]) {
    c[0] = static_cast<float>(k * (y * FunctionSize) / (FunctionSize - 1.0));
    c[3] = 1.0f;
  }));
  const auto volumes = raystage_test::MakeComparedVolumes(ramp, property, SamplesPerVoxel);
  volumes.Raystage->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_2D);
  vtkVolume* props[2] = { volumes.RaystageVolume, volumes.StockVolume };
  for (int m = 0; m < 2; ++m)
  {
    double rgb[3];
    raystage_test::CenterPixel(RenderAlone(scene, props[m]), rgb);
    factors[m] = rgb[0] / 255.0 / 0.4;
  }
  std::printf("gradient axis on a ramp of %d points: factor over the one-voxel central difference: "
              "Raystage %.4f, stock %.4f (n/(n-1) = %.4f)\n",
    n, factors[0], factors[1], n / (n - 1.0));
}

int CompareVolume(Scene& scene, const std::string& name, vtkImageData* image)
{
  double range[4] = { 0, 1, 0, LargestGradient(image) };
  image->GetPointData()->GetScalars()->GetRange(range, 0);
  const double* s = image->GetSpacing();
  std::printf("%s: spacing (%g, %g, %g), editor Range [%g, %g, %g, %g] (gradient axis in data "
              "units per world length)\n",
    name.c_str(), s[0], s[1], s[2], range[0], range[1], range[2], range[3]);
  return CompareBoxes(scene, image, range) + CompareWith1D(scene, image, range);
}
} // namespace

int TestRaystageTransferFunction2DStock(int, char*[])
{
  Scene scene;
  scene.Window = raystage_test::MakeWindow(200, 200, &scene.Renderer);
  int failures = 0;
  for (int n : { 17, 41 })
  {
    // One 8-bit step of the red at 0.4 is a factor of 1/102.
    double factors[2];
    ReadGradientAxis(scene, n, factors);
    if (!(std::abs(factors[0] - factors[1]) < 0.011))
    {
      std::printf("FAILED: Raystage's gradient axis is not stock's\n");
      ++failures;
    }
  }
  const double unit[3] = { 1, 1, 1 }, uneven[3] = { 0.5, 2, 3 };
  failures += CompareVolume(scene, "waves 48^3", MakeWaves(48, unit));
  failures += CompareVolume(scene, "waves 48^3", MakeWaves(48, uneven));
  const std::string dir = raystage_test::SharedDataDirectory();
  if (dir.empty())
  {
    std::printf("neghip: SKIPPED (../shared/data is absent)\n");
  }
  else
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName((dir + "/neghip.vti").c_str());
    reader->Update();
    vtkImageData* neghip = reader->GetOutput();
    if (neghip->GetPointData()->GetScalars())
    {
      failures += CompareVolume(scene, "neghip", neghip);
      vtkNew<vtkImageData> stretched;
      stretched->ShallowCopy(neghip);
      stretched->SetSpacing(0.5, 2, 3);
      failures += CompareVolume(scene, "neghip stretched", stretched);
    }
    else
    {
      std::printf("neghip: SKIPPED (no scalars in %s/neghip.vti)\n", dir.c_str());
    }
  }
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}

