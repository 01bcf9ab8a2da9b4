// Convergence against the CPU reference on Marschner-Lobb 41^3 (128x128, float
// framebuffer, early ray termination and jittering off, empty-space skipping
// off): RMSE at sampling rates 0.5, 1, 2, 4 and 8 samples per voxel, and the
// least-squares slope of log RMSE against log rate, for two transfer functions:
//
//   smooth  the tests' MakeProperty(0, 1) (piecewise linear, gentle slopes);
//   peak    one narrow opacity peak (0 at 0.45, 0.9 at 0.5, 0 at 0.55): a thin
//           shell, the case pre-integration exists for.
//
// What is asserted, and why it holds:
//  1. TF1D on the smooth function: slope between -2.5 and -0.8. The Riemann sum
//     with opacity correction is first order in general ("about -1"); Raystage
//     samples at step midpoints and corrects each step's opacity exactly, which
//     makes it the composite midpoint rule, second order for smooth integrands
//     (measured about -2). -0.8 is the first-order bound with a margin.
//  2. PreIntegrated, on both functions: slope <= -1.3. The table integrates the
//     transfer function exactly along the linear value ramp between two samples,
//     so what is left is the value's curvature along the ray, O(h^2): second
//     order, with a margin of 0.7 for the pre-asymptotic range.
//  3. PreIntegrated on the peak: RMSE <= 0.7 x TF1D's at every rate. A Riemann
//     sum's error grows with the transfer function's curvature (here ~1/width^2)
//     while pre-integration's does not depend on it.
// The stock vtkOpenGLGPUVolumeRayCastMapper's slope on the smooth function is
// printed beside (not asserted): its samples start at the entry point, a
// first-order Riemann sum.
//
// Pre-integration is second order only if the partial segments at both ends
// of a ray (entry to first sample, last sample to exit) are integrated with
// their own lengths, as dvr.glsl does with rs_classifyStep / rs_classifyTail.
#include "RaystageFloatFramebuffer.h"
#include "RaystageReferenceView.h"
#include "RaystageTestUtilities.h"

#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkImageData.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <functional>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
const std::vector<double> Rates = { 0.5, 1.0, 2.0, 4.0, 8.0 };

// Least-squares slope of log(y) against log(x).
double LogLogSlope(const std::vector<double>& x, const std::vector<double>& y)
{
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

struct Sweeps
{
  std::vector<double> TF1D, Pre, Stock;
};

// The converged reference of the renderer's view.
bool Reference(vtkImageData* image, vtkVolume* volume, vtkRenderer* renderer,
  raystage::FloatImage& expected)
{
  auto reference = raystage_test::MakeReferenceOfView(image, volume, renderer, 8.0);
  reference->SetConvergenceTolerance(1e-5); // well below the smallest error measured
  reference->SetMaximumSamplesPerVoxel(512.0);
  reference->Update();
  std::printf("reference: %g samples per voxel, step halving changes it by RMSE %.2g\n",
    reference->GetLastSamplesPerVoxel(), reference->GetLastConvergenceRMSE());
  return vtkRaystageReferenceUtilities::ToFloatImage(reference->GetOutput(), expected) &&
    reference->GetLastConverged();
}

// RMSE against `expected` at each rate, set(rate) before each render; false if a render fails.
bool Sweep(vtkRenderer* renderer, const raystage::FloatImage& expected,
  const std::function<void(double)>& set, std::vector<double>& rmse)
{
  for (double rate : Rates)
  {
    set(rate);
    raystage::FloatImage rendered;
    if (!raystage_test::RenderFloat(renderer, rendered))
    {
      return false;
    }
    rmse.push_back(raystage::ImageRMSE(rendered, expected));
  }
  return true;
}

// The table of the sweeps and their log-log slopes.
void PrintSweeps(const Sweeps& out, bool withStock)
{
  std::printf("| rate | TF1D | PreIntegrated | Pre / TF1D |%s\n", withStock ? " (stock) |" : "");
  std::printf("|---:|---:|---:|---:|%s\n", withStock ? "---:|" : "");
  for (std::size_t i = 0; i < Rates.size(); ++i)
  {
    std::printf("| %g | %.4f | %.4f | %.2f |", Rates[i], 255.0 * out.TF1D[i], 255.0 * out.Pre[i],
      out.Pre[i] / out.TF1D[i]);
    if (withStock)
    {
      std::printf(" %.4f |", 255.0 * out.Stock[i]);
    }
    std::printf("\n");
  }
  std::printf("(RMSE in units of 1/255) log-log slopes: TF1D %.2f, PreIntegrated %.2f",
    LogLogSlope(Rates, out.TF1D), LogLogSlope(Rates, out.Pre));
  if (withStock)
  {
    std::printf(", stock %.2f", LogLogSlope(Rates, out.Stock));
  }
  std::printf("\n");
}

bool Run(const std::string& name, vtkVolumeProperty* property, bool withStock, Sweeps& out)
{
  std::printf("== %s transfer function\n", name.c_str());
  auto image = raystage_test::MakeMarschnerLobb(41);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetEarlyRayTermination(1.0);
  mapper->SetJittering(false);
  mapper->SetEmptySpaceSkipping(false);
  auto volume = raystage_test::MakeVolume(mapper, property);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
  stock->SetInputData(image);
  stock->SetAutoAdjustSampleDistances(0);
  auto stockVolume = raystage_test::MakeVolume(stock, property);
  vtkRenderer* renderer;
  auto window = raystage_test::MakeFloatScene(volume, 128, 128, 30, 20, &renderer);
  raystage::FloatImage expected;
  if (!Reference(image, volume, renderer, expected))
  {
    std::printf("FAILED: no converged reference\n");
    return false;
  }
  auto raystageAt = [&](double rate) { mapper->SetSamplingRate(rate); };
  mapper->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_1D);
  bool ok = Sweep(renderer, expected, raystageAt, out.TF1D);
  mapper->SetClassificationMode(vtkRaystageMapper::PRE_INTEGRATED);
  ok = ok && Sweep(renderer, expected, raystageAt, out.Pre);
  if (withStock && ok)
  {
    renderer->RemoveVolume(volume);
    renderer->AddVolume(stockVolume);
    const double spacing = image->GetSpacing()[0];
    ok = Sweep(renderer, expected,
      [&](double rate) { stock->SetSampleDistance(static_cast<float>(spacing / rate)); },
      out.Stock);
  }
  if (!ok)
  {
    std::printf("FAILED: no float image\n");
    return false;
  }
  PrintSweeps(out, withStock);
  return true;
}

// Check 2 and 3 on one set of pre-integrated errors; prints what fails.
int CheckPreIntegrated(const char* what, const Sweeps& smooth, const Sweeps& peak,
  const std::vector<double>& preSmooth, const std::vector<double>& prePeak, bool report)
{
  int failures = 0;
  for (const auto& c : { std::make_pair("smooth", &preSmooth), std::make_pair("peak", &prePeak) })
  {
    const double slope = LogLogSlope(Rates, *c.second);
    if (!(slope <= -1.3))
    {
      if (report)
      {
        std::printf("FAILED: %s on the %s function converges at slope %.2f, not second order "
                    "(<= -1.3)\n",
          what, c.first, slope);
      }
      ++failures;
    }
  }
  for (std::size_t i = 0; i < Rates.size(); ++i)
  {
    if (!(prePeak[i] <= 0.7 * peak.TF1D[i]))
    {
      if (report)
      {
        std::printf("FAILED: %s on the peak is not clearly more accurate than TF1D at rate %g "
                    "(%.3f/255 vs %.3f/255, must be <= 0.7x)\n",
          what, Rates[i], 255.0 * prePeak[i], 255.0 * peak.TF1D[i]);
      }
      ++failures;
    }
  }
  (void)smooth;
  return failures;
}
} // namespace

int TestRaystageConvergence(int, char*[])
{
  Sweeps smooth, peak;
  if (!Run("smooth", raystage_test::MakeProperty(0.0, 1.0, 0.1), true, smooth))
  {
    return 1;
  }
  auto peakProperty = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.45, 0.0);
  opacity->AddPoint(0.5, 0.9);
  opacity->AddPoint(0.55, 0.0);
  opacity->AddPoint(1.0, 0.0);
  peakProperty->SetScalarOpacity(opacity);
  if (!Run("peak", peakProperty, false, peak))
  {
    return 1;
  }

  int failures = 0;
  const double slopeTF = LogLogSlope(Rates, smooth.TF1D);
  if (!(slopeTF >= -2.5 && slopeTF <= -0.8))
  {
    std::printf("FAILED: TF1D on the smooth function: slope %.2f outside [-2.5, -0.8]\n", slopeTF);
    ++failures;
  }
  failures += CheckPreIntegrated("PreIntegrated", smooth, peak, smooth.Pre, peak.Pre, true);
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures == 0 ? 0 : 1;
}
