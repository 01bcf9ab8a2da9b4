// Issue 24, wood-grain rings at the defaults. With a sharp opacity spike, or
// the camera inside the volume, rays whose samples all sit at the same place
// of their steps (the midpoint lattice, Jittering off) miss or hit the spike
// together with their neighbours: the error against the converged CPU
// reference comes in bands and rings. Jittered, it is pixel noise. Measured by
// the pattern of the error: the largest |autocorrelation| at 1 to 3 pixels
// (along x and y) of the error with its 5 x 5 local mean removed (what is
// left of the spike's smooth under- or overestimate is taken out; pixel noise
// stays below 0.1).
//
// At Raystage's default settings (sampling rate 2) every case must have an
// error pattern below 0.12 and an RMSE at most 5% above that of Jittering off
// (jittering turns the rings into noise; it does not remove the spike's
// sampling error, which only more samples or PreIntegrated classification
// lower; the line printed for each case also gives PreIntegrated's figures).
// Cases: a tilted plane (a ramp's spike), a spherical shell from outside and
// from inside a 64^3 volume; neghip.vti of ../shared/data with a spike from
// outside and from inside (where the file is present).
#include "RaystageFloatFramebuffer.h"
#include "RaystageTestUtilities.h"

#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace
{
struct RingCase
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkVolumeProperty> Property;
  std::function<void(vtkRenderer*)> Camera;
};

struct Measured
{
  double RMSE = 0.0;   // /255
  double MaxAbs = 0.0; // /255
  double Pattern = 0.0;
  bool Valid = false;
};

// A colour ramp over [lo, hi] and an opacity spike of relative width `width` at `at`.
vtkSmartPointer<vtkVolumeProperty> SpikeProperty(
  double lo, double hi, double at, double width, double opacity, double unitDistance)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, 0.2, 0.4, 1.0);
  color->AddRGBPoint(hi, 1.0, 0.6, 0.2);
  vtkNew<vtkPiecewiseFunction> alpha;
  const double centre = lo + at * (hi - lo), half = 0.5 * width * (hi - lo);
  alpha->AddPoint(lo, 0.0);
  alpha->AddPoint(centre - half, 0.0);
  alpha->AddPoint(centre, opacity);
  alpha->AddPoint(centre + half, 0.0);
  alpha->AddPoint(hi, 0.0);
  property->SetColor(color);
  property->SetScalarOpacity(alpha);
  property->SetScalarOpacityUnitDistance(unitDistance);
  property->SetInterpolationTypeToLinear();
  return property;
}

// The error (summed over R, G, B) with its 5 x 5 local mean removed; 0 at the border.
std::vector<double> HighPassedError(const raystage::FloatImage& a, const raystage::FloatImage& b)
{
  const int w = a.Width, h = a.Height, r = 2;
  std::vector<double> error(static_cast<size_t>(w) * h, 0.0), out(error.size(), 0.0);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const float *p = a.At(x, y), *q = b.At(x, y);
      error[y * w + x] = (p[0] - q[0]) + (p[1] - q[1]) + (p[2] - q[2]);
    }
  }
  for (int y = r; y < h - r; ++y)
  {
    for (int x = r; x < w - r; ++x)
    {
      double mean = 0.0;
      for (int dy = -r; dy <= r; ++dy)
      {
        for (int dx = -r; dx <= r; ++dx)
        {
          mean += error[(y + dy) * w + x + dx];
        }
      }
      out[y * w + x] = error[y * w + x] - mean / 25.0;
    }
  }
  return out;
}

// The largest |autocorrelation| of the high-passed error at lags 1-3 along x and y.
double ErrorPattern(const raystage::FloatImage& a, const raystage::FloatImage& b)
{
  const std::vector<double> e = HighPassedError(a, b);
  const int w = a.Width, h = a.Height;
  double pattern = 0.0;
  for (int lag = 1; lag <= 3; ++lag)
  {
    double same = 0.0, alongX = 0.0, alongY = 0.0;
    for (int y = 0; y + lag < h; ++y)
    {
      for (int x = 0; x + lag < w; ++x)
      {
        const double v = e[y * w + x];
        same += v * v;
        alongX += v * e[y * w + x + lag];
        alongY += v * e[(y + lag) * w + x];
      }
    }
    if (same > 0.0)
    {
      pattern = std::max({ pattern, std::abs(alongX / same), std::abs(alongY / same) });
    }
  }
  return pattern;
}

Measured Measure(const raystage::FloatImage& rendered, const raystage::FloatImage& expected)
{
  Measured m;
  const raystage::ImageComparison cmp = raystage::CompareImages(rendered, expected);
  m.Valid = cmp.Valid;
  m.RMSE = 255.0 * cmp.RMSE;
  m.MaxAbs = 255.0 * cmp.MaxAbsError;
  m.Pattern = ErrorPattern(rendered, expected);
  return m;
}

// The converged CPU reference of the renderer's view.
bool RenderReference(
  const RingCase& c, vtkVolume* volume, vtkRenderer* renderer, raystage::FloatImage& expected)
{
  vtkNew<vtkRaystageReferenceRenderer> reference;
  reference->SetInputData(c.Image);
  reference->SetVolume(volume);
  reference->SetFromRenderer(renderer);
  reference->SetSamplesPerVoxel(8.0);
  reference->AutomaticConvergenceOn();
  reference->SetMaximumSamplesPerVoxel(128.0);
  reference->Update();
  return vtkRaystageReferenceUtilities::ToFloatImage(reference->GetOutput(), expected);
}

// The case at the mapper's defaults, with Jittering off and PreIntegrated (for
// comparison), each against the reference: the defaults must pass.
bool RunCase(const RingCase& c)
{
  vtkNew<vtkRaystageMapper> mapper; // the defaults
  mapper->SetInputData(c.Image);
  auto volume = raystage_test::MakeVolume(mapper, c.Property);
  vtkRenderer* renderer;
  auto window = raystage_test::MakeWindow(256, 256, &renderer);
  raystage_test::UseFloatFramebuffer(renderer);
  renderer->AddVolume(volume);
  c.Camera(renderer);
  const bool defaultJittering = mapper->GetJittering();
  raystage::FloatImage atDefaults, midpoint, preIntegrated, expected;
  bool ok = raystage_test::RenderFloat(renderer, atDefaults);
  mapper->SetJittering(false);
  ok = ok && raystage_test::RenderFloat(renderer, midpoint);
  mapper->SetClassificationMode(vtkRaystageMapper::PRE_INTEGRATED);
  ok = ok && raystage_test::RenderFloat(renderer, preIntegrated);
  ok = ok && RenderReference(c, volume, renderer, expected);
  if (!ok)
  {
    std::printf("%s: FAILED: an image is missing\n", c.Name.c_str());
    return false;
  }
  const Measured d = Measure(atDefaults, expected), m = Measure(midpoint, expected),
                 p = Measure(preIntegrated, expected);
  std::printf("%-13s defaults (Jittering %d): RMSE %6.3f max %6.2f pattern %.3f | Jittering off: "
              "RMSE %6.3f max %6.2f pattern %.3f | PreIntegrated: RMSE %6.3f max %6.2f (/255)\n",
    c.Name.c_str(), defaultJittering ? 1 : 0, d.RMSE, d.MaxAbs, d.Pattern, m.RMSE, m.MaxAbs,
    m.Pattern, p.RMSE, p.MaxAbs);
  if (!d.Valid || !m.Valid || !(d.Pattern < 0.12) || !(d.RMSE <= 1.05 * m.RMSE))
  {
    std::printf("%s: FAILED: at the defaults the error must be noise (pattern below 0.12), "
                "its RMSE at most 5%% above Jittering off's\n",
      c.Name.c_str());
    return false;
  }
  return true;
}

// 64^3 analytic volumes on [-1,1]^3: a tilted ramp (the spike is a plane) and
// the distance from the centre (the spike is a spherical shell).
vtkSmartPointer<vtkImageData> Ramp()
{
  return raystage_test::MakeAnalyticVolume(
    64, [](const double p[3]) { return 0.5 * (p[0] + 0.35 * p[1] + 0.2 * p[2]) + 0.8; });
}

vtkSmartPointer<vtkImageData> DistanceField()
{
  return raystage_test::MakeAnalyticVolume(
    64, [](const double p[3]) { return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]); });
}

void InsideNeghip(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(32.5, 30.0, 40.0);
  camera->SetFocalPoint(32.5, 32.5, 0.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(60);
  camera->SetClippingRange(0.1, 200.0);
}

std::vector<RingCase> Cases()
{
  auto outside = [](vtkRenderer* r) { raystage_test::FrameCamera(r, 30, 20); };
  std::vector<RingCase> cases;
  cases.push_back({ "plane-spike", Ramp(), SpikeProperty(0.0, 1.6, 0.5, 0.02, 1.0, 0.05), outside });
  auto field = DistanceField();
  cases.push_back(
    { "shell-outside", field, SpikeProperty(0.0, 1.74, 0.45, 0.02, 1.0, 0.05), outside });
  cases.push_back({ "shell-inside", field, SpikeProperty(0.0, 1.74, 0.55, 0.02, 0.6, 0.05),
    [](vtkRenderer* r) { raystage_test::PlaceCameraInside(r); } });
  const std::string dir = raystage_test::SharedDataDirectory();
  auto neghip = dir.empty() ? nullptr : raystage_test::ReadVolume(dir + "/neghip.vti");
  if (!neghip)
  {
    std::printf("neghip cases: skipped (../shared/data/neghip.vti is absent)\n");
    return cases;
  }
  cases.push_back({ "neghip-spike", neghip, SpikeProperty(0.0, 255.0, 0.3, 0.02, 1.0, 2.0),
    [](vtkRenderer* r) { raystage_test::FrameCamera(r, 40, 25); } });
  cases.push_back(
    { "neghip-inside", neghip, SpikeProperty(0.0, 255.0, 0.3, 0.05, 0.3, 2.0), InsideNeghip });
  return cases;
}
} // namespace

int TestRaystageRings(int, char*[])
{
  int failures = 0;
  for (const RingCase& c : Cases())
  {
    failures += RunCase(c) ? 0 : 1;
  }
  return failures == 0 ? 0 : 1;
}
