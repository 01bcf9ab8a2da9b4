// raystage-first-render: host memory and time of Raystage's first render of a
// large generated volume, and the time of its block grids alone.
//
// One process per figure: it generates an n^3 unsigned char volume (a ball of
// blobs, most 8^3 blocks empty), reads VmRSS/VmHWM from /proc/self/status,
// renders once (512x512, empty-space skipping on) and reads them again. Then
// it times the block grid as the mapper builds it from the array (values;
// with --tf2d also the gradient-magnitude grid of the 2D transfer function).
//
//   raystage-first-render [--size N] [--tf2d] [--stock] [--grid-only]
#include "RaystageToolkit.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageScalars.h"
#include "vtkRaystageVisibleBlocks.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace
{
struct Options
{
  int Size = 512;
  bool TransferFunction2D = false;
  bool Stock = false;
  bool GridOnly = false;
};

Options ParseOptions(int argc, char* argv[])
{
  Options options;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
    {
      options.Size = std::atoi(argv[++i]);
    }
    options.TransferFunction2D |= !std::strcmp(argv[i], "--tf2d");
    options.Stock |= !std::strcmp(argv[i], "--stock");
    options.GridOnly |= !std::strcmp(argv[i], "--grid-only");
  }
  return options;
}

/// VmRSS and VmHWM of this process in MiB.
void ReadMemory(double& rss, double& hwm)
{
  std::ifstream status("/proc/self/status");
  std::string key;
  rss = hwm = 0.0;
  while (status >> key)
  {
    double kib = 0.0;
    if (key == "VmRSS:" && status >> kib)
    {
      rss = kib / 1024.0;
    }
    else if (key == "VmHWM:" && status >> kib)
    {
      hwm = kib / 1024.0;
    }
  }
}

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Five blobs in a ball: 0 outside them (most blocks empty), up to 255 at their centres.
vtkSmartPointer<vtkImageData> MakeVolume(int n)
{
  return raystage_toolkit::MakeGrid(n, 1.0, 0.0, "values",
    [n](int i, int j, int k) {
      const double centres[5][3] = { { 0.3, 0.3, 0.3 }, { 0.7, 0.35, 0.5 }, { 0.5, 0.7, 0.3 },
        { 0.35, 0.6, 0.7 }, { 0.65, 0.65, 0.65 } };
      double v = 0.0;
      for (const auto& centre : centres)
      {
        const double dx = i - centre[0] * n, dy = j - centre[1] * n, dz = k - centre[2] * n;
        const double r = std::sqrt(dx * dx + dy * dy + dz * dz) / (0.12 * n);
        v = std::max(v, 255.0 * (1.0 - r));
      }
      return std::max(0.0, std::round(v));
    },
    VTK_UNSIGNED_CHAR);
}

/// A 64 x 64 2D transfer function: opaque above a value of 0.2 and a gradient of 0.02.
vtkSmartPointer<vtkImageData> MakeFunction2D()
{
  return raystage_toolkit::MakeTransferFunction2D(64, 64, [](int i, int j, float rgba[4]) {
    const double a = i > 12 && j > 1 ? 0.3 : 0.0;
    const double tuple[4] = { 1.0, 0.5, 0.2, a };
    std::copy(tuple, tuple + 4, rgba);
  });
}

/// Seconds of the first render; VmRSS/VmHWM read right after it (the scene still alive).
double TimeFirstRender(vtkImageData* image, const Options& options, double& rss, double& hwm)
{
  vtkRenderer* renderer = nullptr;
  auto window = raystage_toolkit::MakeWindow(512, 512, &renderer);
  auto property = raystage_toolkit::MakeProperty(0.0, 255.0, 2.0);
  vtkSmartPointer<vtkVolumeMapper> mapper;
  if (options.Stock)
  {
    mapper = raystage_toolkit::MakeStockMapper(image, 0.5);
  }
  else
  {
    auto raystage = vtkSmartPointer<vtkRaystageMapper>::New();
    raystage->SetInputData(image);
    raystage->EmptySpaceSkippingOn();
    if (options.TransferFunction2D)
    {
      raystage->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_2D);
    }
    mapper = raystage;
  }
  if (options.TransferFunction2D)
  {
    property->SetTransferFunctionModeTo2D();
    property->SetTransferFunction2D(MakeFunction2D());
  }
  auto volume = raystage_toolkit::MakeVolume(mapper, property);
  renderer->AddVolume(volume);
  raystage_toolkit::FrameCamera(renderer, 30.0, 20.0);
  const auto start = std::chrono::steady_clock::now();
  window->Render();
  const double seconds = SecondsSince(start);
  ReadMemory(rss, hwm);
  return seconds;
}

/// The value grid as the mapper builds it after an upload; seconds of its parts in `parts`.
void BuildValueGrid(vtkRaystageVisibleBlocks& blocks, vtkImageData* image, double range[2],
  std::vector<double>& parts)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const auto start = std::chrono::steady_clock::now();
  blocks.SetVolume(scalars, -1, 0, range, image->GetDimensions()); // slabs of the array
  parts.push_back(SecondsSince(start));
}

/// The block grids as the mapper builds them (values; gradients for the 2D function).
void TimeBlockGrid(vtkImageData* image, bool gradient)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  auto start = std::chrono::steady_clock::now();
  double range[2];
  vtkRaystageScalars::FindFiniteRange(scalars, -1, 0, range);
  const double rangeSeconds = SecondsSince(start);
  vtkRaystageVisibleBlocks blocks;
  std::vector<double> parts;
  BuildValueGrid(blocks, image, range, parts);
  double gradientSeconds = 0.0;
  if (gradient)
  {
    const std::vector<float> opacity(64 * 64, 1.0f);
    const double identity[2] = { 1.0, 0.0 };
    const double transform[9] = { 0.5, 0, 0, 0, 0.5, 0, 0, 0, 0.5 };
    start = std::chrono::steady_clock::now();
    blocks.ClassifyBy2D(opacity, 64, 64, identity, identity, transform);
    gradientSeconds = SecondsSince(start);
  }
  std::printf("block grid (range found in %.3f s, the upload's): value grid", rangeSeconds);
  for (double seconds : parts)
  {
    std::printf(" %.3f s", seconds);
  }
  std::printf(", gradient-magnitude grid %.3f s\n", gradientSeconds);
}
} // namespace

int main(int argc, char* argv[])
{
  const Options options = ParseOptions(argc, argv);
  auto image = MakeVolume(options.Size);
  double rss0, hwm0, rss1, hwm1;
  ReadMemory(rss0, hwm0);
  if (options.GridOnly)
  {
    TimeBlockGrid(image, options.TransferFunction2D);
    return 0;
  }
  const double seconds = TimeFirstRender(image, options, rss1, hwm1);
  std::printf("%d^3 unsigned char, %s%s: first render %.2f s; VmRSS %.0f -> %.0f MiB (+%.0f), "
              "VmHWM %.0f -> %.0f MiB (+%.0f)\n",
    options.Size, options.Stock ? "stock" : "Raystage", options.TransferFunction2D ? ", 2D TF" : "",
    seconds, rss0, rss1, rss1 - rss0, hwm0, hwm1, hwm1 - hwm0);
  return 0;
}
