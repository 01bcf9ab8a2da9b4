// Pre-integrated classification is at least as accurate as the plain 1D
// transfer function at every sampling rate of raystage-bench (0.25 to 8 samples
// per voxel), against the converged CPU reference, with the bench's settings
// (float framebuffer, rays end at opacity 1 - 1/255, no jittering), with
// empty-space skipping off and on: on Marschner-Lobb 41^3 (and 128^3, smooth) and, where
// ../shared/data has it, neghip, each under a smooth transfer function (the
// bench's) and a peaked one. 128x128, about 40 s.
//
// Before pre_integrated.glsl split each step at a curvature-corrected middle,
// pre-integration was 1.0-1.9 x TF1D's error on the smooth functions (a straight
// value ramp between samples has about twice the error of TF1D's per-sample
// steps), and rays ended early lost the half step after their last sample.
// Until steps longer than half a voxel read their middle from the volume, it
// was 1.08 x TF1D on neghip (smooth, rate 1) and 1.48 x on Marschner-Lobb 128^3
// (smooth, rate 0.25): the estimated middle cuts peaks of the value.
#include "RaystageFloatFramebuffer.h"
#include "RaystageReferenceView.h"
#include "RaystageTestUtilities.h"

#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <string>
#include <vector>

namespace
{
const std::vector<double> Rates = { 0.25, 0.5, 1.0, 2.0, 4.0, 8.0 };

struct Case
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkVolumeProperty> Property;
};

// The converged reference of the renderer's view.
bool Reference(const Case& c, vtkVolume* volume, vtkRenderer* renderer,
  raystage::FloatImage& expected)
{
  auto reference = raystage_test::MakeReferenceOfView(c.Image, volume, renderer, 8.0);
  reference->SetConvergenceTolerance(2e-5);
  reference->SetMaximumSamplesPerVoxel(512.0);
  reference->Update();
  std::printf("[%s] reference: %g samples per voxel, step halving changes it by RMSE %.2g/255\n",
    c.Name.c_str(), reference->GetLastSamplesPerVoxel(),
    255.0 * reference->GetLastConvergenceRMSE());
  return vtkRaystageReferenceUtilities::ToFloatImage(reference->GetOutput(), expected) &&
    reference->GetLastConverged();
}

// RMSE against `expected` of the mapper's image at one rate and classification.
double RenderError(vtkRaystageMapper* mapper, vtkRenderer* renderer, int mode, bool skipping,
  double rate, const raystage::FloatImage& expected)
{
  mapper->SetClassificationMode(mode);
  mapper->SetEmptySpaceSkipping(skipping);
  mapper->SetSamplingRate(rate);
  raystage::FloatImage rendered;
  if (!raystage_test::RenderFloat(renderer, rendered) || raystage_test::CountNonFinite(rendered))
  {
    return -1.0;
  }
  return raystage::ImageRMSE(rendered, expected);
}

// Sweeps the rates of one case; returns the number of failed checks.
int RunCase(const Case& c)
{
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(c.Image);
  mapper->SetEarlyRayTermination(1.0 - 1.0 / 255.0);
  mapper->SetJittering(false);
  auto volume = raystage_test::MakeVolume(mapper, c.Property);
  vtkRenderer* renderer;
  auto window = raystage_test::MakeFloatScene(volume, 128, 128, 30, 20, &renderer);
  raystage::FloatImage expected;
  if (!Reference(c, volume, renderer, expected))
  {
    std::printf("[%s] FAILED: no converged reference\n", c.Name.c_str());
    return 1;
  }
  int failures = 0;
  std::printf("| %s rate | TF1D | PreIntegrated | skipping on | Pre / TF1D |\n", c.Name.c_str());
  for (double rate : Rates)
  {
    const double tf1d =
      RenderError(mapper, renderer, vtkRaystageMapper::TRANSFER_FUNCTION_1D, false, rate, expected);
    const double pre =
      RenderError(mapper, renderer, vtkRaystageMapper::PRE_INTEGRATED, false, rate, expected);
    const double skipped =
      RenderError(mapper, renderer, vtkRaystageMapper::PRE_INTEGRATED, true, rate, expected);
    std::printf("| %g | %.4f | %.4f | %.4f | %.2f |\n", rate, 255.0 * tf1d, 255.0 * pre,
      255.0 * skipped, pre / tf1d);
    if (tf1d < 0.0 || pre < 0.0 || skipped < 0.0)
    {
      std::printf("[%s] FAILED: no finite float image at rate %g\n", c.Name.c_str(), rate);
      ++failures;
    }
    else if (!(pre <= tf1d) || !(skipped <= tf1d))
    {
      std::printf("[%s] FAILED: pre-integrated (%.4f/255, skipping %.4f/255) less accurate than "
                  "TF1D (%.4f/255) at rate %g\n",
        c.Name.c_str(), 255.0 * pre, 255.0 * skipped, 255.0 * tf1d, rate);
      ++failures;
    }
  }
  return failures;
}

// A narrow opacity peak (0 at centre -/+ halfWidth, 0.9 at the centre) over [lo, hi].
vtkSmartPointer<vtkVolumeProperty> PeakedProperty(
  vtkVolumeProperty* smooth, double lo, double hi, double centre, double halfWidth)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  const double w = hi - lo;
  opacity->AddPoint(lo, 0.0);
  opacity->AddPoint(lo + (centre - halfWidth) * w, 0.0);
  opacity->AddPoint(lo + centre * w, 0.9);
  opacity->AddPoint(lo + (centre + halfWidth) * w, 0.0);
  opacity->AddPoint(hi, 0.0);
  return raystage_test::MakeProperty(
    smooth->GetRGBTransferFunction(0), opacity, smooth->GetScalarOpacityUnitDistance(0));
}

std::vector<Case> MakeCases()
{
  std::vector<Case> cases;
  auto ml = raystage_test::MakeMarschnerLobb(41);
  auto mlSmooth = raystage_test::MakeProperty(0.0, 1.0, 0.1); // the bench's ml41
  cases.push_back({ "ml41 smooth", ml, mlSmooth });
  cases.push_back({ "ml41 peak", ml, PeakedProperty(mlSmooth, 0.0, 1.0, 0.5, 0.05) });
  // About five samples per period of the wave at rate 0.25: the middle must be read.
  cases.push_back({ "ml128 smooth", raystage_test::MakeMarschnerLobb(128), mlSmooth });
  const std::string dir = raystage_test::SharedDataDirectory();
  auto neghip = dir.empty() ? nullptr : raystage_test::ReadVolume(dir + "/neghip.vti");
  if (!neghip)
  {
    std::printf("neghip: skipped (../shared/data/neghip.vti is absent)\n");
    return cases;
  }
  double range[2];
  neghip->GetPointData()->GetScalars()->GetRange(range, 0);
  auto neghipSmooth = raystage_test::MakeParaViewLikeProperty(neghip); // the bench's
  cases.push_back({ "neghip smooth", neghip, neghipSmooth });
  cases.push_back(
    { "neghip peak", neghip, PeakedProperty(neghipSmooth, range[0], range[1], 0.3, 0.03) });
  return cases;
}
} // namespace

int TestRaystagePreIntegrationAccuracy(int, char*[])
{
  int failures = 0;
  for (const Case& c : MakeCases())
  {
    failures += RunCase(c);
  }
  std::printf("(RMSE in units of 1/255)\n%s\n", failures ? "FAILED" : "PASSED");
  return failures == 0 ? 0 : 1;
}
