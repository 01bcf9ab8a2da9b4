// Error-targeted sampling (vtkRaystageMapper::ErrorTarget) is honest: on
// Marschner-Lobb 41^3 and the bench's sparse volume (64^3), jittered, TF1D and
// PreIntegrated, at targets 4, 1 and 0.25 (1/255), the RMSE against the converged
// CPU reference (float framebuffer, 96x96) is at most the target where the finest
// fixed rate (8, in the same run) reaches it; where it does not (on Marschner-Lobb
// 41^3 the error grows past rate 1-2 to about 0.3/255 at rate 8, and the targeted
// lattice is rate 16's), at most 1.3 x that rate's. The samples per pixel (the statistics pass) fall
// as the target grows, and are printed beside those of the cheapest fixed rate
// as accurate (not asserted: that rate takes 0.4-1.0 x the targeted samples with TF1D
// and 0.5-2.9 x with PreIntegrated on these volumes, see the table it prints).
// ErrorTarget 0 is the fixed rate bit for bit: a mapper that had a target and
// went back to 0 draws exactly the image of one that never had one.
//
// Before the property existed this file did not compile; with the step lengths of
// a constant too large (4096 instead of 128, see libraries/Core/ErrorTargetSteps.h)
// the honesty check fails (TF1D target 1: 2.6/255 on Marschner-Lobb).
#include "RaystageFloatFramebuffer.h"
#include "RaystageReferenceView.h"
#include "RaystageTestUtilities.h"

#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkImageData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
const std::vector<double> Rates = { 0.25, 0.5, 1.0, 2.0, 4.0, 8.0 };
const std::vector<double> Targets = { 4.0, 1.0, 0.25 };

struct Case
{
  std::string Name;
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkVolumeProperty> Property;
};

struct Measure
{
  double RMSE = -1.0; // 1/255
  double SamplesPerPixel = 0.0;
};

Measure Render(vtkRaystageMapper* mapper, vtkRenderer* renderer, const raystage::FloatImage& expected)
{
  Measure m;
  raystage::FloatImage rendered;
  if (!raystage_test::RenderFloat(renderer, rendered) || raystage_test::CountNonFinite(rendered))
  {
    return m;
  }
  m.RMSE = 255.0 * raystage::ImageRMSE(rendered, expected);
  const vtkRaystageFrameStatistics& stats = mapper->GetLastFrameStatistics();
  m.SamplesPerPixel = static_cast<double>(stats.SamplesTaken) / (rendered.Width * rendered.Height);
  return m;
}

bool Reference(const Case& c, vtkVolume* volume, vtkRenderer* renderer, raystage::FloatImage& out)
{
  auto reference = raystage_test::MakeReferenceOfView(c.Image, volume, renderer, 8.0);
  reference->SetConvergenceTolerance(1e-5);
  reference->SetMaximumSamplesPerVoxel(512.0);
  reference->Update();
  return vtkRaystageReferenceUtilities::ToFloatImage(reference->GetOutput(), out) &&
    reference->GetLastConverged();
}

// The cheapest fixed rate at least as accurate as `rmse` (the finest one if none is).
Measure CheapestAsAccurate(const std::vector<Measure>& fixed, double rmse)
{
  Measure best = fixed.back();
  for (const Measure& m : fixed)
  {
    if (m.RMSE >= 0.0 && m.RMSE <= rmse && m.SamplesPerPixel < best.SamplesPerPixel)
    {
      best = m;
    }
  }
  return best;
}

int RunMode(const Case& c, vtkRaystageMapper* mapper, vtkRenderer* renderer,
  const raystage::FloatImage& expected, int mode, const char* modeName)
{
  mapper->SetClassificationMode(mode);
  mapper->SetErrorTarget(0.0);
  std::vector<Measure> fixed;
  for (double rate : Rates)
  {
    mapper->SetSamplingRate(rate);
    fixed.push_back(Render(mapper, renderer, expected));
    std::printf("| %s | %s | rate %g | %.4f | %.1f |\n", c.Name.c_str(), modeName, rate,
      fixed.back().RMSE, fixed.back().SamplesPerPixel);
  }
  // What the lattice reaches: the finest fixed rate's RMSE (the targeted lattice is finer
  // still; on Marschner-Lobb the error grows past rate 1-2, to about 0.3/255 at rate 8).
  const double floor = fixed.back().RMSE;
  int failures = 0;
  std::vector<double> samples;
  for (double target : Targets)
  {
    mapper->SetErrorTarget(target);
    const Measure m = Render(mapper, renderer, expected);
    const Measure same = CheapestAsAccurate(fixed, m.RMSE);
    const double allowed = target >= floor ? target : 1.3 * floor;
    const bool honest = m.RMSE >= 0.0 && m.RMSE <= allowed;
    std::printf("| %s | %s | target %g | %.4f | %.1f | fixed as accurate: %.1f (%.4f): %.2fx the "
                "samples |%s%s\n",
      c.Name.c_str(), modeName, target, m.RMSE, m.SamplesPerPixel, same.SamplesPerPixel, same.RMSE,
      same.SamplesPerPixel / std::max(m.SamplesPerPixel, 1e-9),
      target >= floor ? "" : " (below the finest rate's RMSE: 1.3 x that allowed)",
      honest ? "" : " FAILED: RMSE above what is allowed");
    failures += honest ? 0 : 1;
    samples.push_back(m.SamplesPerPixel);
  }
  if (!(samples.front() < samples.back()))
  {
    std::printf("[%s %s] FAILED: target %g takes no fewer samples than %g\n", c.Name.c_str(),
      modeName, Targets.front(), Targets.back());
    ++failures;
  }
  mapper->SetErrorTarget(0.0);
  return failures;
}

int RunCase(const Case& c)
{
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(c.Image);
  mapper->SetEarlyRayTermination(1.0 - 1.0 / 255.0);
  mapper->SetCollectStatistics(true);
  auto volume = raystage_test::MakeVolume(mapper, c.Property);
  vtkRenderer* renderer;
  auto window = raystage_test::MakeFloatScene(volume, 96, 96, 30, 20, &renderer);
  raystage::FloatImage expected;
  if (!Reference(c, volume, renderer, expected))
  {
    std::printf("[%s] FAILED: no converged reference\n", c.Name.c_str());
    return 1;
  }
  return RunMode(c, mapper, renderer, expected, vtkRaystageMapper::TRANSFER_FUNCTION_1D, "TF1D") +
    RunMode(c, mapper, renderer, expected, vtkRaystageMapper::PRE_INTEGRATED, "PreIntegrated");
}

// ErrorTarget 0 after a target draws the never-targeted image, bit for bit.
int CheckOffIsFixedRate(const Case& c)
{
  raystage::FloatImage images[2];
  for (int targeted = 0; targeted < 2; ++targeted)
  {
    vtkNew<vtkRaystageMapper> mapper;
    mapper->SetInputData(c.Image);
    auto volume = raystage_test::MakeVolume(mapper, c.Property);
    vtkRenderer* renderer;
    auto window = raystage_test::MakeFloatScene(volume, 96, 96, 30, 20, &renderer);
    raystage::FloatImage ignored;
    if (targeted)
    {
      mapper->SetErrorTarget(1.0);
      raystage_test::RenderFloat(renderer, ignored);
      mapper->SetErrorTarget(0.0);
    }
    raystage_test::RenderFloat(renderer, images[targeted]);
  }
  const bool same = images[0].Width > 0 && images[0].Pixels == images[1].Pixels;
  std::printf("[%s] ErrorTarget 0 after 1 equals never set, bit for bit: %s\n", c.Name.c_str(),
    same ? "ok" : "FAILED");
  return same ? 0 : 1;
}
} // namespace

int TestRaystageErrorTarget(int, char*[])
{
  const std::vector<Case> cases = {
    { "ml41", raystage_test::MakeMarschnerLobb(41), raystage_test::MakeProperty(0.0, 1.0, 0.1) },
    { "sparse64", raystage_test::MakeSparseVolume(64), raystage_test::MakeSparseProperty(64) },
  };
  int failures = CheckOffIsFixedRate(cases[0]);
  std::printf("| volume | classification | rate or target | RMSE (1/255) | samples per pixel |\n");
  for (const Case& c : cases)
  {
    failures += RunCase(c);
  }
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures == 0 ? 0 : 1;
}
