// raystage-demo: renders a volume the project makes itself (Marschner-Lobb,
// 128^3) with Raystage and with VTK's stock GPU ray caster on the same scene,
// writes PNG images of the result and of the intermediate stages, and prints
// ms/frame of both and the RMSE between them.
//
//   raystage-demo [--out DIR] [--size W H] [--n N]
#include "RaystageToolkit.h"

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

namespace
{
namespace toolkit = raystage_toolkit;

struct DemoOptions
{
  std::string Out = ".";
  int Width = 512;
  int Height = 512;
  int N = 128;
};

// False (after printing why) when the arguments are not understood.
bool ParseArguments(int argc, char* argv[], DemoOptions& options)
{
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
    {
      options.Out = argv[++i];
    }
    else if (!std::strcmp(argv[i], "--size") && i + 2 < argc)
    {
      options.Width = std::atoi(argv[++i]);
      options.Height = std::atoi(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--n") && i + 1 < argc)
    {
      options.N = std::atoi(argv[++i]);
    }
    else
    {
      std::fprintf(stderr, "usage: raystage-demo [--out DIR] [--size W H] [--n N]\n");
      return false;
    }
  }
  if (options.Width < 16 || options.Height < 16 || options.N < 4)
  {
    std::fprintf(stderr, "raystage-demo: --size needs at least 16x16 and --n at least 4\n");
    return false;
  }
  return true;
}

// The intermediate stages (entry points, exit points, ray length), then the
// volume cut by a clipped proxy geometry, as PNG images in `out`.
void WriteStages(vtkRenderWindow* window, vtkRaystageMapper* raystage, vtkImageData* image,
  const std::string& out)
{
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
    toolkit::WritePNG(toolkit::Capture(window), out + "/" + stage.File);
  }
  raystage->SetDebugOutput(vtkRaystageMapper::FINAL);

  vtkNew<vtkRaystageProxyGeometry> proxy;
  proxy->SetInputData(image);
  proxy->UseClipPlaneOn();
  proxy->GetClipPlane()->SetOrigin(0.3, 0.3, 0.3);
  proxy->GetClipPlane()->SetNormal(-1, -1, -1);
  raystage->SetProxyGeometryConnection(proxy->GetOutputPort());
  toolkit::WritePNG(toolkit::Capture(window), out + "/raystage-clipped.png");
  raystage->SetProxyGeometryConnection(nullptr);
}
} // namespace

int main(int argc, char* argv[])
{
  DemoOptions options;
  if (!ParseArguments(argc, argv, options))
  {
    return 2;
  }
  const std::string& out = options.Out;
  std::printf("Marschner-Lobb %d^3 (fM = 6, alpha = 0.25) at %dx%d\n", options.N, options.Width,
    options.Height);
  auto image = toolkit::MakeMarschnerLobb(options.N);
  auto property = toolkit::MakeProperty(0.0, 1.0, 0.1);
  const auto volumes = toolkit::MakeComparedVolumes(image, property, 2.0);

  vtkRenderer* ren;
  auto window = toolkit::MakeWindow(options.Width, options.Height, &ren);
  ren->AddVolume(volumes.RaystageVolume);
  toolkit::FrameCamera(ren, 35, 25);
  auto mine = toolkit::Capture(window);
  const double raystageMs = toolkit::MillisecondsPerFrame(window, 5);
  toolkit::WritePNG(mine, out + "/raystage.png");
  WriteStages(window, volumes.Raystage, image, out);

  ren->RemoveVolume(volumes.RaystageVolume);
  ren->AddVolume(volumes.StockVolume);
  auto theirs = toolkit::Capture(window);
  const double stockMs = toolkit::MillisecondsPerFrame(window, 5);
  toolkit::WritePNG(theirs, out + "/stock.png");

  std::printf("Raystage: %.1f ms/frame\n", raystageMs);
  std::printf("stock vtkOpenGLGPUVolumeRayCastMapper: %.1f ms/frame\n", stockMs);
  std::printf("ratio Raystage/stock: %.2f\n", raystageMs / stockMs);
  std::printf("RMSE Raystage vs stock: %.3f/255\n", toolkit::RMSE255(mine, theirs));
  std::printf("images in %s: raystage.png stock.png raystage-clipped.png entry-points.png "
              "exit-points.png ray-length.png\n",
    out.c_str());
  return 0;
}
