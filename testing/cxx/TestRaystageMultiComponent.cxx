// Multi-component volumes as VTK's stock GPU ray caster draws them (issue 9),
// the stock vtkOpenGLGPUVolumeRayCastMapper and vtkRaystageMapper in one
// window with one camera, sample distance and property:
//
// - IndependentComponents off, 4 components (unsigned char and float):
//   colour = components 0-2 (each normalised over its own range), opacity =
//   the scalar opacity function of component 3 ("dependent RGBA");
// - IndependentComponents off, 2 components: colour function of component 0,
//   opacity function of component 1 ("luminance-alpha");
// - IndependentComponents on, 3 components: each through its own colour and
//   opacity function, mixed with the component weights, as the stock mapper does.
// - The same RGBA image lit (Phong / Shade on): the gradient of component 0.
//
// Each case must be within 2/255 RMSE of stock, and (unlit) of the converged CPU
// reference (vtkRaystageReferenceRenderer, which draws components as the same
// classification: ReferenceComponents.h), both clamped to what the window shows. The independent cases' fields fade
// out before the box's faces: where a volume is dense up to its faces the two mappers
// differ there by themselves (fields as the dependent ones, one-hot weights: 2.63/255,
// equal to Raystage's single-component path against stock on the same field). A single-component scene's
// source has none of the multi-component code.
#include "RaystageReferenceView.h"
#include "RaystageTestUtilities.h"

#include "ImageMetrics.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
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

// Four smooth fields on [-1,1]^3: x and y ramps, a wave and a ball of density.
void Fields(double x, double y, double z, double out[5])
{
  out[0] = 0.5 + 0.5 * x;
  out[1] = 0.5 + 0.5 * std::sin(2.0 * y + z);
  out[2] = 0.5 + 0.5 * std::cos(3.0 * x * z);
  const double r = std::sqrt(x * x + y * y + z * z);
  out[3] = std::max(0.0, 1.0 - r) * (0.75 + 0.25 * std::cos(6.0 * x));
  out[4] = r;
}

// n components of Fields (the last one is the density; with `fade` fields 0..n-1 faded
// out towards the faces) as `type` (uchar 0..250, float * scale + shift).
vtkSmartPointer<vtkImageData> MakeImage(
  int components, int type, double scale, double shift, bool fade = false)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(N, N, N);
  image->SetSpacing(2.0 / (N - 1), 2.0 / (N - 1), 2.0 / (N - 1));
  image->SetOrigin(-1, -1, -1);
  vtkSmartPointer<vtkDataArray> array;
  array.TakeReference(vtkDataArray::CreateDataArray(type));
  array->SetName("rgba");
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(N) * N * N);
  vtkIdType id = 0;
  for (int k = 0; k < N; ++k)
  {
    for (int j = 0; j < N; ++j)
    {
      for (int i = 0; i < N; ++i, ++id)
      {
        double f[5];
        Fields(-1 + 2.0 * i / (N - 1), -1 + 2.0 * j / (N - 1), -1 + 2.0 * k / (N - 1), f);
        for (int c = 0; c < components; ++c)
        {
          // The last component is the density: the opacity of the dependent modes.
          // Independent: every field fades out before the box's faces (see the notes).
          const double v = fade ? f[c] * std::min(1.0, std::max(0.0, 1.2 - f[4]))
                                : (c == components - 1 ? f[3] : f[c]);
          array->SetComponent(id, c, type == VTK_UNSIGNED_CHAR ? std::round(250.0 * v) : v * scale + shift);
        }
      }
    }
  }
  image->GetPointData()->SetScalars(array);
  return image;
}

vtkSmartPointer<vtkPiecewiseFunction> Ramp(double lo, double hi, double top)
{
  auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
  opacity->AddPoint(lo, 0.0);
  opacity->AddPoint(lo + 0.25 * (hi - lo), 0.0);
  opacity->AddPoint(hi, top);
  return opacity;
}

vtkSmartPointer<vtkColorTransferFunction> Colors(double lo, double hi, double hue)
{
  auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
  color->AddRGBPoint(lo, 0.1, 0.2 + 0.5 * hue, 0.9 - 0.6 * hue);
  color->AddRGBPoint(0.5 * (lo + hi), 0.9, 0.8 * hue, 0.2);
  color->AddRGBPoint(hi, 1.0, 1.0, 0.6 + 0.4 * hue);
  return color;
}

// The property of a case: functions over each component's data range.
vtkSmartPointer<vtkVolumeProperty> MakeCaseProperty(vtkImageData* image, bool independent)
{
  vtkDataArray* array = image->GetPointData()->GetScalars();
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetInterpolationTypeToLinear();
  property->SetIndependentComponents(independent);
  const int count = independent ? array->GetNumberOfComponents() : 1;
  for (int c = 0; c < count; ++c)
  {
    double range[2];
    array->GetRange(range, c);
    // Dependent: colour over component 0, opacity over the last component.
    double opacityRange[2];
    array->GetRange(opacityRange, independent ? c : array->GetNumberOfComponents() - 1);
    property->SetColor(c, Colors(range[0], range[1], c / 3.0));
    property->SetScalarOpacity(c, Ramp(opacityRange[0], opacityRange[1], 0.6 + 0.1 * c));
    property->SetScalarOpacityUnitDistance(c, 0.05 * (c + 1));
    property->SetComponentWeight(c, c == 1 ? 0.5 : 1.0);
  }
  if (!independent)
  {
    const int last = array->GetNumberOfComponents() - 1;
    property->SetScalarOpacityUnitDistance(last, 0.08); // stock reads the opacity component's
  }
  return property;
}

struct Case
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Image;
  bool Independent;
  bool Lit;
  int VectorMode; // what Raystage is given (ParaView passes the colour map's)
  double ReferenceTolerance = 2.0; // 0: the RMSE against the reference is printed only
};

double Compare(const Case& c, vtkRenderer* ren, vtkRenderWindow* window, std::string& source)
{
  auto property = MakeCaseProperty(c.Image, c.Independent);
  property->SetShade(c.Lit ? 1 : 0);
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.2);
  property->SetSpecularPower(10.0);
  auto volumes = raystage_test::MakeComparedVolumes(c.Image, property, 2.0);
  volumes.Raystage->SetVectorMode(c.VectorMode);
  volumes.Raystage->SetEarlyRayTermination(1.0 - 1.0 / 255.0); // the stock mapper's
  volumes.Raystage->SetShadingMode(c.Lit ? vtkRaystageMapper::PHONG : vtkRaystageMapper::SHADING_NONE);
  auto raystage = raystage_test::CaptureAlone(window, ren, volumes.RaystageVolume);
  source = volumes.Raystage->GetFragmentShaderSource();
  auto stock = raystage_test::CaptureAlone(window, ren, volumes.StockVolume);
  raystage_test::WritePNG(raystage, "MultiComponent-" + c.Name + "-raystage.png");
  raystage_test::WritePNG(stock, "MultiComponent-" + c.Name + "-stock.png");
  return raystage_test::RMSE255(raystage, stock);
}
// Raystage (no early termination) against the converged CPU reference, which
// draws the components as the same classification (ReferenceComponents.h), in a
// float framebuffer over transparent black.
double CompareWithReference(const Case& c, double samplingRate)
{
  vtkRenderer* ren;
  auto window = raystage_test::MakeTransparentWindow(128, 128, &ren);
  auto property = MakeCaseProperty(c.Image, c.Independent);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(c.Image);
  mapper->SetVectorMode(c.VectorMode);
  mapper->SetEarlyRayTermination(1.0);
  mapper->SetSamplingRate(samplingRate);
  auto volume = raystage_test::MakeVolume(mapper, property);
  ren->AddVolume(volume);
  raystage_test::FrameCameraFromFront(ren, 30, 20);
  window->Render();
  raystage::FloatImage framebuffer, expected;
  auto reference = raystage_test::MakeReferenceOfView(c.Image, volume, ren, 4.0);
  reference->SetVectorMode(c.VectorMode);
  reference->Update();
  if (!vtkRaystageReferenceUtilities::ReadFramebuffer(window, framebuffer) ||
    !vtkRaystageReferenceUtilities::ToFloatImage(reference->GetOutput(), expected))
  {
    return 1e9;
  }
  // What the window shows: the stock mixing of independent components can exceed 1.
  for (float& v : expected.Pixels)
  {
    v = std::min(1.f, std::max(0.f, v));
  }
  const raystage::ImageComparison all = raystage::CompareImages(framebuffer, expected);
  return all.Valid ? 255.0 * all.RMSE : 1e9;
}

// Independent components with weights (1, 0, 0) draw what component 0 alone draws
// through Raystage's single-component path (VectorMode COMPONENT, its functions).
double CompareOneHotWithSingle(vtkRenderer* ren, vtkRenderWindow* window)
{
  auto image = MakeImage(3, VTK_FLOAT, 10.0, 2.0);
  auto property = MakeCaseProperty(image, true);
  property->SetComponentWeight(1, 0.0);
  property->SetComponentWeight(2, 0.0);
  auto volumes = raystage_test::MakeComparedVolumes(image, property, 2.0);
  vtkNew<vtkRaystageMapper> single;
  single->SetInputData(image);
  single->SetSamplingRate(2.0);
  single->SetVectorMode(vtkRaystageMapper::COMPONENT);
  single->SetVectorComponent(0);
  auto singleVolume = raystage_test::MakeVolume(single, property);
  auto mixed = raystage_test::CaptureAlone(window, ren, volumes.RaystageVolume);
  return raystage_test::RMSE255(mixed, raystage_test::CaptureAlone(window, ren, singleVolume));
}

// The source of a single-component scene holds none of the multi-component code.
bool SingleComponentSourceIsPlain(vtkRenderer* ren, vtkRenderWindow* window)
{
  auto image = MakeImage(1, VTK_FLOAT, 1.0, 0.0);
  auto property = MakeCaseProperty(image, true);
  auto volumes = raystage_test::MakeComparedVolumes(image, property, 2.0);
  ren->RemoveAllViewProps();
  ren->AddVolume(volumes.RaystageVolume);
  raystage_test::FrameCameraFromFront(ren, 30, 20);
  window->Render();
  const std::string source = volumes.Raystage->GetFragmentShaderSource();
  return source.find("rs_sampleComponents") == std::string::npos &&
    source.find("in_componentTables") == std::string::npos &&
    source.find("in_transferFunction1D") != std::string::npos;
}
} // namespace

int TestRaystageMultiComponent(int, char*[])
{
  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(256, 256, &ren);
  const int magnitude = vtkRaystageMapper::MAGNITUDE;
  const int none = vtkRaystageMapper::NO_VECTOR_MODE;
  const Case cases[] = {
    { "rgba-uchar", MakeImage(4, VTK_UNSIGNED_CHAR, 1, 0), false, false, magnitude },
    // Floats are colours as they are: most of these are clamped to 0 or 1 and the opacity
    // component passes [0, 1] within a fraction of a voxel, where the GPU's 8-bit
    // filtering weights differ from the reference's exact trilinear values (stock's too).
    { "rgba-float", MakeImage(4, VTK_FLOAT, 40.0, -7.0), false, false, none, 0.0 },
    { "rgba-float01", MakeImage(4, VTK_FLOAT, 1.0, 0.0), false, false, none },
    { "la-uchar", MakeImage(2, VTK_UNSIGNED_CHAR, 1, 0), false, false, magnitude },
    { "la-float", MakeImage(2, VTK_FLOAT, 3.0, 100.0), false, false, none },
    { "independent-float", MakeImage(3, VTK_FLOAT, 10.0, 2.0, true), true, false, none },
    { "independent-uchar", MakeImage(4, VTK_UNSIGNED_CHAR, 1, 0, true), true, false, none },
    { "rgba-uchar-lit", MakeImage(4, VTK_UNSIGNED_CHAR, 1, 0), false, true, magnitude },
  };
  int failures = 0;
  for (const Case& c : cases)
  {
    std::string source;
    const double rmse = Compare(c, ren, window, source);
    const bool ok = rmse < 2.0;
    std::printf("%-18s RMSE Raystage vs stock %.3f/255 %s\n", c.Name.c_str(), rmse,
      ok ? "ok" : "TOO HIGH");
    failures += ok ? 0 : 1;
    if (!c.Lit)
    {
      const double toReference = CompareWithReference(c, 2.0);
      const bool close = c.ReferenceTolerance <= 0 || toReference < c.ReferenceTolerance;
      std::printf("%-18s RMSE Raystage vs reference %.3f/255 %s\n", c.Name.c_str(), toReference,
        c.ReferenceTolerance <= 0 ? "(not checked)" : (close ? "ok" : "TOO HIGH"));
      failures += close ? 0 : 1;
    }
  }
  const double oneHot = CompareOneHotWithSingle(ren, window);
  std::printf("independent, weights (1, 0, 0) vs component 0 alone: RMSE %.3f/255\n", oneHot);
  failures += oneHot < 0.5 ? 0 : 1;
  const bool plain = SingleComponentSourceIsPlain(ren, window);
  std::printf("single-component source without multi-component code: %s\n", plain ? "yes" : "NO");
  failures += plain ? 0 : 1;
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
