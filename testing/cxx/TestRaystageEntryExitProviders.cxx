// Stage 2 is a seam: the box provider (entry and exit computed in the ray
// traversal, no passes) and the rasterising one (entry/exit textures from the
// proxy) give the same image from outside, from inside the volume and with an
// opaque sphere in it. The mapper picks the box where no proxy, clip or tight
// hull applies and the rasteriser otherwise; a provider set by the user is used
// as it is. Prints the Raystage ms/frame with each provider while the camera moves
// (every frame redraws the rasteriser's passes).
#include "RaystageChecks.h"
#include "RaystageTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkRaystageBoxEntryExit.h"
#include "vtkRaystageEntryExitPoints.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"

#include <cstdio>
#include <string>

namespace
{
// Median ms per frame over frames that each orbit the camera a little.
double MovingMilliseconds(vtkRenderWindow* window, vtkRenderer* ren, int frames)
{
  window->Render();
  const double start = vtkTimerLog::GetUniversalTime();
  for (int i = 0; i < frames; ++i)
  {
    ren->GetActiveCamera()->Azimuth(1.0);
    window->Render();
  }
  return 1000.0 * (vtkTimerLog::GetUniversalTime() - start) / frames;
}

const char* ProviderName(vtkRaystageMapper* mapper)
{
  return mapper->GetLastEntryExitProvider() ? mapper->GetLastEntryExitProvider()->GetClassName()
                                            : "(none)";
}

// The automatic provider (the box) against the rasteriser in the current view.
int CompareProviders(vtkRenderWindow* window, vtkRaystageMapper* mapper,
  vtkRaystageEntryExitPoints* rasteriser, const char* name)
{
  mapper->SetEntryExitProvider(nullptr);
  auto automatic = raystage_test::Capture(window);
  const std::string chosen = ProviderName(mapper);
  mapper->SetEntryExitProvider(rasteriser);
  auto rasterised = raystage_test::Capture(window);
  const double rmse = raystage_test::RMSE255(automatic, rasterised);
  const double background[3] = { 0.1, 0.1, 0.15 };
  const double content = raystage_test::MeanDifferenceFrom(automatic, background);
  std::printf("%s: automatic provider %s; RMSE box vs rasterised %.3f/255 (content %.1f/255)\n",
    name, chosen.c_str(), rmse, content);
  raystage_test::WritePNG(automatic, std::string("Providers-box-") + name + ".png");
  if (chosen != "vtkRaystageBoxEntryExit" || !(rmse < 0.5) || content < 2.0)
  {
    std::printf("FAILED: %s\n", name);
    return 1;
  }
  return 0;
}

// Outside, inside and with an opaque sphere in the volume.
int CompareProvidersInThreeViews(
  vtkRenderWindow* window, vtkRaystageMapper* mapper, vtkRaystageEntryExitPoints* rasteriser)
{
  vtkRenderer* ren = window->GetRenderers()->GetFirstRenderer();
  auto sphere = raystage_test::MakeSphereActor(0.2, 0.1, 0.85, 0.5, 48);
  int failures = 0;
  for (int view = 0; view < 3; ++view)
  {
    const char* names[] = { "outside", "inside", "with-opaque-sphere" };
    if (view == 1)
    {
      raystage_test::PlaceCameraInside(ren);
    }
    if (view == 2)
    {
      raystage_test::FrameCamera(ren, 30, 20);
      ren->AddActor(sphere);
    }
    failures += CompareProviders(window, mapper, rasteriser, names[view]);
  }
  ren->RemoveActor(sphere);
  raystage_test::FrameCamera(ren, 30, 20);
  return failures;
}

// A connected (clipped) proxy needs the rasteriser.
int CheckCroppedProxy(vtkRenderWindow* window, vtkRaystageMapper* mapper, vtkImageData* image)
{
  mapper->SetEntryExitProvider(nullptr);
  vtkNew<vtkRaystageProxyGeometry> proxy;
  proxy->SetInputData(image);
  proxy->SetCropBox(0, 1, 0, 1, 0, 0.6);
  mapper->SetProxyGeometryConnection(proxy->GetOutputPort());
  window->Render();
  std::printf("with a cropped proxy: %s\n", ProviderName(mapper));
  return std::string(ProviderName(mapper)) == "vtkRaystageEntryExitPoints"
    ? 0
    : raystage_checks::Fail("a connected proxy must be rasterised");
}
} // namespace

int TestRaystageEntryExitProviders(int, char*[])
{
  auto image = raystage_test::MakeMarschnerLobb(64);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetEmptySpaceSkipping(false); // no tight hull: the box provider applies
  auto window = raystage_test::RenderVolumeScene(mapper, image, 256, 30, 20);
  vtkRenderer* ren = window->GetRenderers()->GetFirstRenderer();
  vtkNew<vtkRaystageEntryExitPoints> rasteriser;
  int failures = CompareProvidersInThreeViews(window, mapper, rasteriser);

  mapper->SetEntryExitProvider(nullptr);
  const double boxMs = MovingMilliseconds(window, ren, 10);
  mapper->SetEntryExitProvider(rasteriser);
  const double rasterMs = MovingMilliseconds(window, ren, 10);
  std::printf("moving camera, 256x256: box %.1f ms/frame, rasterised %.1f ms/frame\n", boxMs,
    rasterMs);

  failures += CheckCroppedProxy(window, mapper, image);
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
