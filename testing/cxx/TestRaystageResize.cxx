// A view that grows or shrinks after its first render draws the whole volume:
// render at 400x250, resize to 400x500, then to 300x200, and each image (and
// the statistics pass's ray count) equals a fresh window of that size (RMSE <
// 0.5/255), with the box provider, the rasteriser drawing the tight hull
// (automatic, with skipping) and the rasteriser drawing the box.
#include "RaystageTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkRaystageEntryExitPoints.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>

namespace
{
vtkSmartPointer<vtkImageData> RenderAt(vtkImageData* image, vtkRenderWindow* window,
  vtkRenderer* ren, int width, int height)
{
  window->SetSize(width, height);
  raystage_test::FrameCameraFromFront(ren, 30, 20);
  return raystage_test::Capture(window);
}

enum Provider
{
  BOX,
  TIGHT_HULL,
  RASTERISED_BOX
};
const char* const ProviderNames[] = { "box", "tight hull", "rasterised box" };

vtkSmartPointer<vtkRaystageMapper> MakeMapper(vtkImageData* image, int provider)
{
  auto mapper = vtkSmartPointer<vtkRaystageMapper>::New();
  mapper->SetInputData(image);
  mapper->CollectStatisticsOn();
  mapper->SetEmptySpaceSkipping(provider == TIGHT_HULL);
  if (provider == RASTERISED_BOX)
  {
    mapper->SetEntryExitProvider(vtkNew<vtkRaystageEntryExitPoints>());
  }
  return mapper;
}
} // namespace

int TestRaystageResize(int, char*[])
{
  auto image = raystage_test::MakeMarschnerLobb(48);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  const int sizes[3][2] = { { 400, 250 }, { 400, 500 }, { 300, 200 } };
  int failures = 0;
  for (int provider : { BOX, TIGHT_HULL, RASTERISED_BOX })
  {
    auto mapper = MakeMapper(image, provider);
    auto volume = raystage_test::MakeVolume(mapper, property);
    vtkRenderer* ren;
    auto window = raystage_test::MakeWindow(sizes[0][0], sizes[0][1], &ren);
    ren->AddVolume(volume);
    for (const auto& size : sizes)
    {
      auto resized = RenderAt(image, window, ren, size[0], size[1]);
      auto freshMapper = MakeMapper(image, provider);
      auto freshVolume = raystage_test::MakeVolume(freshMapper, property);
      vtkRenderer* freshRen;
      auto fresh = raystage_test::MakeWindow(size[0], size[1], &freshRen);
      freshRen->AddVolume(freshVolume);
      auto expected = RenderAt(image, fresh, freshRen, size[0], size[1]);
      const double rmse = raystage_test::RMSE255(resized, expected);
      const vtkIdType rays = mapper->GetLastFrameStatistics().RaysCast;
      const vtkIdType freshRays = freshMapper->GetLastFrameStatistics().RaysCast;
      std::printf("%s (%s), %dx%d after resizing: RMSE to a fresh view %.3f/255, rays %lld "
                  "(fresh %lld)\n",
        ProviderNames[provider], mapper->GetLastEntryExitProvider()->GetClassName(), size[0],
        size[1], rmse, static_cast<long long>(rays), static_cast<long long>(freshRays));
      if (!(rmse < 0.5) || rays != freshRays || rays == 0)
      {
        raystage_test::WritePNG(resized, "Resize-resized.png");
        std::printf("FAILED: the resized view differs from a fresh one\n");
        ++failures;
      }
    }
  }
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
