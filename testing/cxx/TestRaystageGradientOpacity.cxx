// The volume property's gradient opacity (issue 20), the stock
// vtkOpenGLGPUVolumeRayCastMapper and vtkRaystageMapper in one window with one
// camera, sample distance and property: each step's opacity times the gradient
// opacity function at stock's gradient magnitude (data units per mean spacing,
// read over a quarter of the data range).
//
// - one component, anisotropic spacing and dimensions, a ramp of the gradient
//   opacity (the inside of the blobs fades, their rims stay), and a band;
// - DisableGradientOpacity: the image of no gradient opacity;
// - dependent RGBA (4 unsigned char components): component 0's gradient;
// - independent components (2 float components, each its own function).
// Each must be within 2/255 RMSE of stock; and gradient opacity must change the
// image (stock with against stock without: the test cannot pass by ignoring it).
// The single-component cases are also compared with the converged CPU reference
// (vtkRaystageReferenceRenderer, ReferenceGradientOpacity.h: the extinction times
// the function), without early termination, in a float framebuffer.
#include "RaystageReferenceView.h"
#include "RaystageTestUtilities.h"

#include "vtkRaystageReferenceRenderer.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace
{
// Three soft blobs and a wave on [-1,1]^3; component c shifts the blobs.
double Field(double x, double y, double z, int c)
{
  const double centres[3][3] = { { -0.35, -0.2, 0.1 }, { 0.35, 0.25, -0.1 }, { 0.0, 0.1, 0.45 } };
  double v = 0.0;
  for (int b = 0; b < 3; ++b)
  {
    const double dx = x - centres[b][0] + 0.15 * c, dy = y - centres[b][1], dz = z - centres[b][2];
    v += std::exp(-(dx * dx + dy * dy + dz * dz) / (0.2 + 0.08 * b));
  }
  return v + 0.1 * std::sin(3.0 * x + 2.0 * y);
}

// An image of `components` fields (as `type`: uchar 0..250, or the field * scale)
// with dimensions dims and spacing spanning [-1,1] along x.
vtkSmartPointer<vtkImageData> MakeImage(const int dims[3], int components, int type, double scale)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  const double h = 2.0 / (dims[0] - 1);
  image->SetSpacing(h, 1.25 * h, 0.8 * h);
  image->SetOrigin(-1, -1, -1);
  vtkSmartPointer<vtkDataArray> array;
  array.TakeReference(vtkDataArray::CreateDataArray(type));
  array->SetName("values");
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  vtkIdType id = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i, ++id)
      {
        const double x = -1 + i * h, y = -1 + j * 1.25 * h, z = -1 + k * 0.8 * h;
        for (int c = 0; c < components; ++c)
        {
          const double v = Field(x, y, z, c);
          array->SetComponent(id, c, type == VTK_UNSIGNED_CHAR ? std::round(200.0 * std::min(1.25, v)) : scale * v);
        }
      }
    }
  }
  image->GetPointData()->SetScalars(array);
  return image;
}

// The gradient opacity: 0 at no gradient to 1 at `full` (data units per mean spacing),
// or a band around it.
vtkSmartPointer<vtkPiecewiseFunction> GradientFunction(double full, bool band)
{
  auto g = vtkSmartPointer<vtkPiecewiseFunction>::New();
  g->AddPoint(0.0, band ? 0.0 : 0.05);
  g->AddPoint(full, 1.0);
  if (band)
  {
    g->AddPoint(2.0 * full, 0.0);
  }
  return g;
}

struct Case
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Image;
  bool Independent;
  bool Band;
  bool Disabled;
  bool Reference; // compared with the reference too (one component)
  double Full;    // where the function reaches 1 (ramp) or peaks (band), over the range
};

vtkSmartPointer<vtkVolumeProperty> MakeProperty(const Case& c, bool gradientOpacity)
{
  vtkDataArray* array = c.Image->GetPointData()->GetScalars();
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetInterpolationTypeToLinear();
  property->SetIndependentComponents(c.Independent || array->GetNumberOfComponents() == 1);
  const int count = c.Independent ? array->GetNumberOfComponents() : 1;
  for (int i = 0; i < count; ++i)
  {
    double range[2];
    array->GetRange(range, c.Independent ? i : array->GetNumberOfComponents() - 1);
    const double w = range[1] - range[0];
    auto color = vtkSmartPointer<vtkColorTransferFunction>::New();
    color->AddRGBPoint(range[0], 0.2, 0.3 + 0.5 * i, 0.9 - 0.5 * i);
    color->AddRGBPoint(range[0] + 0.6 * w, 1.0, 0.6, 0.2);
    color->AddRGBPoint(range[1], 1.0, 1.0, 0.8);
    auto opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
    opacity->AddPoint(range[0] + 0.15 * w, 0.0);
    opacity->AddPoint(range[1], 0.8);
    property->SetColor(i, color);
    property->SetScalarOpacity(i, opacity);
    property->SetScalarOpacityUnitDistance(i, 0.1);
    if (gradientOpacity)
    {
      // A fraction of the range per mean spacing: the blobs' flanks.
      property->SetGradientOpacity(i, GradientFunction(c.Full * w * (i + 1), c.Band));
      property->SetDisableGradientOpacity(i, c.Disabled ? 1 : 0);
    }
  }
  return property;
}

// Raystage against stock at two samples per voxel (Raystage's midpoint lattice).
double CompareWithStock(const Case& c, bool gradientOpacity, vtkRenderer* ren,
  vtkRenderWindow* window, double& stockWithout)
{
  auto property = MakeProperty(c, gradientOpacity);
  auto volumes = raystage_test::MakeComparedVolumes(c.Image, property, 2.0);
  volumes.Raystage->SetEarlyRayTermination(1.0 - 1.0 / 255.0); // the stock mapper's
  volumes.Raystage->SetJittering(false);
  auto raystage = raystage_test::CaptureAlone(window, ren, volumes.RaystageVolume);
  auto stock = raystage_test::CaptureAlone(window, ren, volumes.StockVolume);
  auto plain = raystage_test::MakeComparedVolumes(c.Image, MakeProperty(c, false), 2.0);
  stockWithout = raystage_test::RMSE255(stock, raystage_test::CaptureAlone(window, ren, plain.StockVolume));
  raystage_test::WritePNG(raystage, "GradientOpacity-" + c.Name + "-raystage.png");
  raystage_test::WritePNG(stock, "GradientOpacity-" + c.Name + "-stock.png");
  return raystage_test::RMSE255(raystage, stock);
}

// Raystage (no early termination) against the converged CPU reference.
double CompareWithReference(const Case& c, double samplingRate)
{
  vtkRenderer* ren;
  auto window = raystage_test::MakeTransparentWindow(128, 128, &ren);
  auto property = MakeProperty(c, true);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(c.Image);
  mapper->SetEarlyRayTermination(1.0);
  mapper->SetSamplingRate(samplingRate);
  auto volume = raystage_test::MakeVolume(mapper, property);
  ren->AddVolume(volume);
  raystage_test::FrameCameraFromFront(ren, 30, 20);
  window->Render();
  auto reference = raystage_test::MakeReferenceOfView(c.Image, volume, ren, 4.0);
  return raystage_test::FramebufferVsReference(window, reference);
}

// Gradient opacity compiles in only where the property has one.
bool SourceFollowsProperty(const Case& c, vtkRenderer* ren, vtkRenderWindow* window)
{
  bool ok = true;
  for (bool with : { false, true })
  {
    auto volumes = raystage_test::MakeComparedVolumes(c.Image, MakeProperty(c, with), 2.0);
    raystage_test::CaptureAlone(window, ren, volumes.RaystageVolume);
    const bool has = volumes.Raystage->GetFragmentShaderSource().find("in_gradientOpacity;") !=
      std::string::npos;
    ok = ok && has == with;
  }
  return ok;
}
} // namespace

int TestRaystageGradientOpacity(int, char*[])
{
  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(256, 256, &ren);
  const int single[3] = { 48, 40, 56 }, cube[3] = { 40, 40, 40 };
  const Case cases[] = {
    { "ramp", MakeImage(single, 1, VTK_FLOAT, 10.0), false, false, false, true, 0.06 },
    { "band", MakeImage(single, 1, VTK_FLOAT, 10.0), false, true, false, true, 0.012 },
    { "disabled", MakeImage(single, 1, VTK_FLOAT, 10.0), false, false, true, false, 0.06 },
    { "rgba-uchar", MakeImage(cube, 4, VTK_UNSIGNED_CHAR, 1.0), false, false, false, false, 0.012 },
    { "independent", MakeImage(cube, 2, VTK_FLOAT, 5.0), true, false, false, false, 0.04 },
  };
  int failures = 0;
  for (const Case& c : cases)
  {
    double stockWithout = 0.0;
    const double rmse = CompareWithStock(c, true, ren, window, stockWithout);
    const bool ok = rmse < 2.0;
    // Disabled: stock must draw its image without gradient opacity; else a different one.
    const bool matters = c.Disabled ? stockWithout < 0.01 : stockWithout > 5.0;
    std::printf("%-12s RMSE Raystage vs stock %.3f/255 %s; stock with vs without gradient "
                "opacity %.3f/255 %s\n",
      c.Name.c_str(), rmse, ok ? "ok" : "TOO HIGH", stockWithout, matters ? "ok" : "UNEXPECTED");
    failures += (ok ? 0 : 1) + (matters ? 0 : 1);
    if (c.Reference)
    {
      const double toReference = CompareWithReference(c, 2.0);
      const bool close = toReference < 2.0;
      std::printf("%-12s RMSE Raystage vs reference %.3f/255 %s\n", c.Name.c_str(), toReference,
        close ? "ok" : "TOO HIGH");
      failures += close ? 0 : 1;
    }
  }
  const bool follows = SourceFollowsProperty(cases[0], ren, window);
  std::printf("gradient opacity code only with a gradient opacity: %s\n", follows ? "yes" : "NO");
  failures += follows ? 0 : 1;
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
