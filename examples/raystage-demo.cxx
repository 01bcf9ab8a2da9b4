// raystage-demo: renders a volume the project makes itself (Marschner-Lobb,
// 128^3) with Raystage and with VTK's stock GPU ray caster on the same scene,
// writes PNG images of the result and of the intermediate stages, and prints
// ms/frame of both and the RMSE between them.
//
//   raystage-demo [--out DIR] [--size W H] [--n N]
#include "RaystageTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkPlane.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int argc, char* argv[])
{
  std::string out = ".";
  int width = 512, height = 512, n = 128;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
    {
      out = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--size") && i + 2 < argc)
    {
      width = std::atoi(argv[++i]);
      height = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--n") && i + 1 < argc)
    {
      n = std::atoi(argv[++i]);
    }
    else
    {
      std::fprintf(stderr, "usage: raystage-demo [--out DIR] [--size W H] [--n N]\n");
      return 2;
    }
  }
  if (width < 16 || height < 16 || n < 4)
  {
    std::fprintf(stderr, "raystage-demo: --size needs at least 16x16 and --n at least 4\n");
    return 2;
  }

  std::printf("Marschner-Lobb %d^3 (fM = 6, alpha = 0.25) at %dx%d\n", n, width, height);
  auto image = raystage_test::MakeMarschnerLobb(n);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.1);

  vtkNew<vtkRaystageProxyGeometry> proxy;
  proxy->SetInputData(image);
  proxy->UseClipPlaneOn();
  proxy->GetClipPlane()->SetOrigin(0.3, 0.3, 0.3);
  proxy->GetClipPlane()->SetNormal(-1, -1, -1);
  const auto volumes = raystage_test::MakeComparedVolumes(image, property, 2.0);
  vtkRaystageMapper* raystage = volumes.Raystage;
  vtkVolume* raystageVolume = volumes.RaystageVolume;
  vtkVolume* stockVolume = volumes.StockVolume;

  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(width, height, &ren);
  ren->AddVolume(raystageVolume);
  raystage_test::FrameCamera(ren, 35, 25);

  auto mine = raystage_test::Capture(window);
  const double raystageMs = raystage_test::MillisecondsPerFrame(window, 5);
  raystage_test::WritePNG(mine, out + "/raystage.png");
  const struct
  {
    int Output;
    const char* File;
  } stages[] = { { vtkRaystageMapper::ENTRY_POINTS, "entry-points.png" },
    { vtkRaystageMapper::EXIT_POINTS, "exit-points.png" },
    { vtkRaystageMapper::RAY_LENGTH, "ray-length.png" } };
  for (const auto& stage : stages)
  {
    raystage->SetDebugOutput(stage.Output);
    raystage_test::WritePNG(raystage_test::Capture(window), out + "/" + stage.File);
  }
  raystage->SetDebugOutput(vtkRaystageMapper::FINAL);
  raystage->SetProxyGeometryConnection(proxy->GetOutputPort());
  raystage_test::WritePNG(raystage_test::Capture(window), out + "/raystage-clipped.png");
  raystage->SetProxyGeometryConnection(nullptr);

  ren->RemoveVolume(raystageVolume);
  ren->AddVolume(stockVolume);
  auto theirs = raystage_test::Capture(window);
  const double stockMs = raystage_test::MillisecondsPerFrame(window, 5);
  raystage_test::WritePNG(theirs, out + "/stock.png");

  std::printf("Raystage: %.1f ms/frame\n", raystageMs);
  std::printf("stock vtkOpenGLGPUVolumeRayCastMapper: %.1f ms/frame\n", stockMs);
  std::printf("ratio Raystage/stock: %.2f\n", raystageMs / stockMs);
  std::printf("RMSE Raystage vs stock: %.3f/255\n", raystage_test::RMSE255(mine, theirs));
  std::printf("images in %s: raystage.png stock.png raystage-clipped.png entry-points.png "
              "exit-points.png ray-length.png\n",
    out.c_str());
  return 0;
}
