// Empty-space skipping is exact and saves samples: on a sparse volume (a few
// blobs in emptiness) every classification and compositing mode that skips
// gives the same image with skipping on and off (RMSE < 0.5/255), takes at most
// 1.25 x the samples that fall in non-empty blocks, and far fewer samples than
// without skipping. The SampleCount view is compared with its baseline.
#include "AnalyticVolumes.h"
#include "RaystageTestUtilities.h"

#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
void UseBlobTransferFunction(vtkVolumeProperty* property)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.3, 0.9);
  color->AddRGBPoint(0.5, 0.3, 0.9, 0.4);
  color->AddRGBPoint(1.0, 1.0, 0.3, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.2, 0.0);
  opacity->AddPoint(0.6, 0.3);
  opacity->AddPoint(1.0, 0.8);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.05);
}
// A 2D function over value [0,1] x normalised gradient magnitude [0,1]
// (ParaView's geometry): opaque orange in the blobs' flat cores, faint green on
// their steep flanks, nothing below value 0.2.
vtkSmartPointer<vtkImageData> MakeBlobTransferFunction2D()
{
  const int n = 32;
  auto function = raystage_test::MakeTransferFunction2D(n, n, [n](int i, int j, float rgba[4]) {
    const double v = (i + 0.5) / n, g = (j + 0.5) / n;
    const float core[4] = { 1.0f, 0.5f, 0.1f, 0.6f }, flank[4] = { 0.2f, 0.9f, 0.3f, 0.1f },
                none[4] = { 0, 0, 0, 0 };
    const float* c = v < 0.2 ? none : (g < 0.3 ? core : flank);
    std::copy(c, c + 4, rgba);
  });
  function->SetSpacing(1.0 / n, 1.0 / n, 1.0);
  return function;
}

struct Mode
{
  const char* Name;
  int Classification;
  int Compositing;
  int Shading;
};
using M = vtkRaystageMapper;
const Mode Modes[] = {
  { "DVR 1D", M::TRANSFER_FUNCTION_1D, M::DVR, M::SHADING_NONE },
  { "DVR 1D Phong", M::TRANSFER_FUNCTION_1D, M::DVR, M::PHONG },
  { "DVR pre-integrated", M::PRE_INTEGRATED, M::DVR, M::SHADING_NONE },
  { "DVR intensity", M::INTENSITY, M::DVR, M::SHADING_NONE },
  { "DVR 2D", M::TRANSFER_FUNCTION_2D, M::DVR, M::SHADING_NONE },
  { "Additive", M::TRANSFER_FUNCTION_1D, M::ADDITIVE, M::SHADING_NONE },
  { "First-hit point", M::TRANSFER_FUNCTION_1D, M::FIRST_HIT_POINT, M::SHADING_NONE },
  { "First-hit normal", M::TRANSFER_FUNCTION_1D, M::FIRST_HIT_NORMAL, M::SHADING_NONE },
};

// A mode with skipping off and on: the same image, at most 1.25 x the samples in
// non-empty blocks, at most half the samples without skipping.
int CheckMode(vtkRenderWindow* window, vtkRaystageMapper* mapper, const Mode& m,
  const double background[3])
{
  mapper->SetClassificationMode(m.Classification);
  mapper->SetCompositingMode(m.Compositing);
  mapper->SetShadingMode(m.Shading);
  const auto frames = raystage_test::CaptureSkippingOffAndOn(window, mapper);
  const vtkRaystageFrameStatistics& statsOff = frames.StatisticsOff;
  const vtkRaystageFrameStatistics& statsOn = frames.StatisticsOn;
  const double rmse = raystage_test::RMSE255(frames.On, frames.Off);
  const double ratio = statsOn.SamplesInNonEmptyBlocks > 0
    ? static_cast<double>(statsOn.SamplesTaken) / statsOn.SamplesInNonEmptyBlocks
    : 0.0;
  const double content = raystage_test::MeanDifferenceFrom(frames.On, background);
  std::printf("%-20s %8.3f %12lld %12lld %12lld %8.3f %7.1f%% %8.2f\n", m.Name, rmse,
    static_cast<long long>(statsOff.SamplesTaken), static_cast<long long>(statsOn.SamplesTaken),
    static_cast<long long>(statsOn.SamplesInNonEmptyBlocks), ratio,
    100.0 * statsOn.EmptyBlockFraction, content);
  if (rmse >= 0.5 || content < 1.0 || !statsOn.EmptySpaceSkipped || statsOff.EmptySpaceSkipped ||
    ratio > 1.25 || statsOn.SamplesTaken * 2 > statsOff.SamplesTaken ||
    statsOn.EmptyBlockFraction < 0.5)
  {
    std::printf("FAILED: %s\n", m.Name);
    return 1;
  }
  return 0;
}

// Modes that read invisible samples never skip.
int CheckModesThatNeverSkip(vtkRenderWindow* window, vtkRaystageMapper* mapper)
{
  int failures = 0;
  mapper->SetClassificationMode(M::TRANSFER_FUNCTION_1D);
  for (int compositing : { M::MIP, M::MINIP, M::AVERAGE, M::ISO, M::MIDA })
  {
    mapper->SetCompositingMode(compositing);
    window->Render();
    if (mapper->GetLastFrameStatistics().EmptySpaceSkipped)
    {
      std::printf("FAILED: compositing mode %d must not skip\n", compositing);
      ++failures;
    }
  }
  return failures;
}

// The SampleCount view against its baseline.
int CheckSampleCountView(vtkRenderWindow* window, vtkRaystageMapper* mapper)
{
  mapper->SetCompositingMode(M::DVR);
  mapper->SetDebugOutput(M::SAMPLE_COUNT);
  mapper->SetJittering(false); // the baseline is of the midpoint lattice (the default before issue 24)
  auto heat = raystage_test::Capture(window);
  const double rmse = raystage_test::CompareWithBaseline(heat, "TestRaystageSampleCount");
  std::printf("sample-count view: RMSE to baseline %.3f/255\n", rmse);
  if (rmse < 0.0 || rmse > 2.0)
  {
    std::printf("FAILED: the sample-count view differs from its baseline\n");
    return 1;
  }
  return 0;
}
} // namespace

int TestRaystageEmptySpaceSkipping(int, char*[])
{
  auto image = raystage_test::MakeAnalyticVolume(96, raystage::ThreeBlobs);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->CollectStatisticsOn();
  auto window = raystage_test::RenderVolumeScene(mapper, image, 200, 30, 20);
  vtkRenderer* ren = window->GetRenderers()->GetFirstRenderer();
  vtkVolume* volume = raystage_test::SceneVolume(window);
  UseBlobTransferFunction(volume->GetProperty());
  volume->GetProperty()->SetAmbient(0.2);
  volume->GetProperty()->SetDiffuse(0.8);
  volume->GetProperty()->SetTransferFunction2D(MakeBlobTransferFunction2D());

  int failures = 0;
  double background[3];
  ren->GetBackground(background);
  std::printf("%-20s %8s %12s %12s %12s %8s %8s %8s\n", "mode", "RMSE", "samples off",
    "samples on", "in non-empty", "on/non", "empty", "content");
  for (const Mode& m : Modes)
  {
    failures += CheckMode(window, mapper, m, background);
  }
  failures += CheckModesThatNeverSkip(window, mapper);
  failures += CheckSampleCountView(window, mapper);
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
