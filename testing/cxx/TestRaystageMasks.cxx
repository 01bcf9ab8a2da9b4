// Masks and label maps (issue 20): vtkGPUVolumeRayCastMapper::SetMaskInput with
// SetMaskTypeToBinary / SetMaskTypeToLabelMap and SetMaskBlendFactor, the stock
// vtkOpenGLGPUVolumeRayCastMapper and vtkRaystageMapper (a vtkGPUVolumeRayCastMapper)
// in one window with one camera, sample distance, property and mask:
//
// - binary: a ball and a slab of the volume kept (mask 1), the rest left out (0), DVR
//   and MIP;
// - label map: labels 0 (drawn as without a mask), 1 (colour and opacity functions of
//   its own) and 2 (its own colour, component 0's opacity), blend factors 1 and 0.5.
//
// Each must be within 2/255 RMSE of stock, and the mask must change stock's image
// (stock with against stock without: the test cannot pass by ignoring it). DVR cases
// are also compared with the converged CPU reference (ReferenceMask.h; a label's opacity
// is per sample for both ray casters, so the reference takes it over their sample
// distance), Raystage and stock both, without early termination, in a float framebuffer.
#include "RaystageReferenceView.h"
#include "RaystageTestUtilities.h"

#include "vtkRaystageReferenceRenderer.h"

#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
constexpr int N = 40;

double Coordinate(int i)
{
  return -1.0 + 2.0 * i / (N - 1);
}

// A smooth volume (two soft blobs and a wave) on [-1,1]^3.
vtkSmartPointer<vtkImageData> MakeVolumeImage()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(N, N, N);
  image->SetSpacing(2.0 / (N - 1), 2.0 / (N - 1), 2.0 / (N - 1));
  image->SetOrigin(-1, -1, -1);
  vtkNew<vtkFloatArray> values;
  values->SetName("values");
  values->SetNumberOfTuples(static_cast<vtkIdType>(N) * N * N);
  vtkIdType id = 0;
  for (int k = 0; k < N; ++k)
  {
    for (int j = 0; j < N; ++j)
    {
      for (int i = 0; i < N; ++i, ++id)
      {
        const double x = Coordinate(i), y = Coordinate(j), z = Coordinate(k);
        const double a = (x + 0.3) * (x + 0.3) + y * y + z * z;
        const double b = (x - 0.35) * (x - 0.35) + (y - 0.2) * (y - 0.2) + (z + 0.1) * (z + 0.1);
        values->SetValue(id, static_cast<float>(std::exp(-a / 0.25) + 0.8 * std::exp(-b / 0.15) +
                               0.1 * std::sin(4.0 * x + 3.0 * y)));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// The mask on the volume's points: binary (a ball and a slab: 1, elsewhere 0), or
// labels (x < -0.1: 1, z > 0.25: 2, elsewhere 0).
vtkSmartPointer<vtkImageData> MakeMask(bool labels)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(N, N, N);
  image->SetSpacing(2.0 / (N - 1), 2.0 / (N - 1), 2.0 / (N - 1));
  image->SetOrigin(-1, -1, -1);
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("mask");
  mask->SetNumberOfTuples(static_cast<vtkIdType>(N) * N * N);
  vtkIdType id = 0;
  for (int k = 0; k < N; ++k)
  {
    for (int j = 0; j < N; ++j)
    {
      for (int i = 0; i < N; ++i, ++id)
      {
        const double x = Coordinate(i), y = Coordinate(j), z = Coordinate(k);
        const bool ball = (x - 0.3) * (x - 0.3) + y * y + z * z < 0.3;
        const bool slab = std::abs(y + 0.4) < 0.15;
        const int label = x < -0.1 ? 1 : (z > 0.25 ? 2 : 0);
        mask->SetValue(id, static_cast<unsigned char>(labels ? label : ((ball || slab) ? 1 : 0)));
      }
    }
  }
  image->GetPointData()->SetScalars(mask);
  return image;
}

vtkSmartPointer<vtkVolumeProperty> MakeProperty(vtkImageData* image, bool labels)
{
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  const double w = range[1] - range[0];
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetInterpolationTypeToLinear();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(range[0], 0.1, 0.3, 0.9);
  color->AddRGBPoint(range[0] + 0.6 * w, 0.9, 0.8, 0.3);
  color->AddRGBPoint(range[1], 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0] + 0.2 * w, 0.0);
  opacity->AddPoint(range[1], 0.7);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.1);
  if (labels)
  {
    vtkNew<vtkColorTransferFunction> red, green;
    red->AddRGBPoint(range[0], 0.6, 0.0, 0.0);
    red->AddRGBPoint(range[1], 1.0, 0.3, 0.2);
    green->AddRGBPoint(range[0], 0.0, 0.5, 0.0);
    green->AddRGBPoint(range[1], 0.4, 1.0, 0.3);
    vtkNew<vtkPiecewiseFunction> faint;
    faint->AddPoint(range[0] + 0.3 * w, 0.0);
    faint->AddPoint(range[1], 0.15);
    property->SetLabelColor(1, red);
    property->SetLabelScalarOpacity(1, faint);
    property->SetLabelColor(2, green);
  }
  return property;
}

struct Case
{
  std::string Name;
  bool Labels;
  double BlendFactor;
  int BlendMode; // vtkVolumeMapper's
};

void SetMask(vtkGPUVolumeRayCastMapper* mapper, const Case& c, vtkImageData* mask)
{
  mapper->SetMaskInput(mask);
  if (c.Labels)
  {
    mapper->SetMaskTypeToLabelMap();
  }
  else
  {
    mapper->SetMaskTypeToBinary();
  }
  mapper->SetMaskBlendFactor(static_cast<float>(c.BlendFactor));
  mapper->SetBlendMode(c.BlendMode);
}

// Raystage against stock at two samples per voxel; and stock with against without the mask.
double CompareWithStock(const Case& c, vtkGPUVolumeRayCastMapper* raystage, vtkRenderer* ren,
  vtkRenderWindow* window, double& stockWithout)
{
  auto image = MakeVolumeImage();
  auto mask = MakeMask(c.Labels);
  auto property = MakeProperty(image, c.Labels);
  auto volumes = raystage_test::MakeComparedVolumes(image, property, 2.0);
  auto stockPlain = raystage_test::MakeStockMapper(image, raystage_test::MinimumSpacing(image) / 2.0);
  stockPlain->SetBlendMode(c.BlendMode);
  auto plainVolume = raystage_test::MakeVolume(stockPlain, property);
  SetMask(volumes.Stock, c, mask);
  raystage->SetInputData(image);
  SetMask(raystage, c, mask);
  auto* own = vtkRaystageMapper::SafeDownCast(raystage);
  own->SetEarlyRayTermination(1.0 - 1.0 / 255.0);
  own->SetJittering(false);
  own->SetSamplingRate(2.0);
  auto raystageVolume = raystage_test::MakeVolume(raystage, property);
  auto drawn = raystage_test::CaptureAlone(window, ren, raystageVolume);
  auto stock = raystage_test::CaptureAlone(window, ren, volumes.StockVolume);
  stockWithout = raystage_test::RMSE255(stock, raystage_test::CaptureAlone(window, ren, plainVolume));
  raystage_test::WritePNG(drawn, "Masks-" + c.Name + "-raystage.png");
  raystage_test::WritePNG(stock, "Masks-" + c.Name + "-stock.png");
  return raystage_test::RMSE255(drawn, stock);
}

// A mapper (no early termination where it has the setting) against the converged reference.
double CompareWithReference(const Case& c, vtkGPUVolumeRayCastMapper* mapper)
{
  vtkRenderer* ren;
  auto window = raystage_test::MakeTransparentWindow(128, 128, &ren);
  auto image = MakeVolumeImage();
  auto mask = MakeMask(c.Labels);
  auto property = MakeProperty(image, c.Labels);
  mapper->SetInputData(image);
  SetMask(mapper, c, mask);
  const double step = raystage_test::MinimumSpacing(image) / 2.0;
  if (auto* own = vtkRaystageMapper::SafeDownCast(mapper))
  {
    own->SetEarlyRayTermination(1.0);
    own->SetSamplingRate(2.0);
  }
  else
  {
    mapper->AutoAdjustSampleDistancesOff();
    mapper->SetSampleDistance(static_cast<float>(step));
  }
  auto volume = raystage_test::MakeVolume(mapper, property);
  ren->AddVolume(volume);
  raystage_test::FrameCameraFromFront(ren, 30, 20);
  window->Render();
  auto reference = raystage_test::MakeReferenceOfView(image, volume, ren, 4.0);
  reference->SetMaskInput(mask);
  reference->SetMaskType(c.Labels ? 1 : 0);
  reference->SetMaskBlendFactor(c.BlendFactor);
  reference->SetLabelOpacityDistance(step);
  return raystage_test::FramebufferVsReference(window, reference);
}

// One case: against stock, and (DVR) both against the reference.
int RunCase(const Case& c, vtkRenderer* ren, vtkRenderWindow* window)
{
  vtkNew<vtkRaystageMapper> raystage;
  auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(raystage.Get());
  if (!gpu)
  {
    auto stock = raystage_test::MakeStockMapper(MakeVolumeImage(), 1.0);
    std::printf("%-14s vtkRaystageMapper is not a vtkGPUVolumeRayCastMapper: no mask API "
                "(stock vs reference %.3f/255)\n",
      c.Name.c_str(), c.BlendMode == vtkVolumeMapper::COMPOSITE_BLEND ? CompareWithReference(c, stock) : 0.0);
    return 1;
  }
  double stockWithout = 0.0;
  const double rmse = CompareWithStock(c, gpu, ren, window, stockWithout);
  const bool ok = rmse < 2.0, matters = stockWithout > 5.0;
  std::printf("%-14s RMSE Raystage vs stock %.3f/255 %s; stock with vs without the mask %.3f/255 %s\n",
    c.Name.c_str(), rmse, ok ? "ok" : "TOO HIGH", stockWithout, matters ? "ok" : "UNEXPECTED");
  int failures = (ok ? 0 : 1) + (matters ? 0 : 1);
  if (c.BlendMode == vtkVolumeMapper::COMPOSITE_BLEND)
  {
    vtkNew<vtkRaystageMapper> again;
    const double toReference =
      CompareWithReference(c, vtkGPUVolumeRayCastMapper::SafeDownCast(again.Get()));
    auto stock = raystage_test::MakeStockMapper(MakeVolumeImage(), 1.0);
    const double stockToReference = CompareWithReference(c, stock);
    const bool close = toReference < 2.0;
    std::printf("%-14s RMSE vs reference: Raystage %.3f/255 %s, stock %.3f/255\n", c.Name.c_str(),
      toReference, close ? "ok" : "TOO HIGH", stockToReference);
    failures += close ? 0 : 1;
  }
  return failures;
}
} // namespace

int TestRaystageMasks(int, char*[])
{
  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(256, 256, &ren);
  const Case cases[] = {
    { "binary", false, 1.0, vtkVolumeMapper::COMPOSITE_BLEND },
    { "binary-mip", false, 1.0, vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND },
    { "labels", true, 1.0, vtkVolumeMapper::COMPOSITE_BLEND },
    { "labels-blend", true, 0.5, vtkVolumeMapper::COMPOSITE_BLEND },
  };
  int failures = 0;
  for (const Case& c : cases)
  {
    failures += RunCase(c, ren, window);
  }
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
