// Issue 12, the stage capture behind the Raystage Inspector
// (vtkRaystageMapper::CaptureStages): each captured stage checked against
// something computed independently of it.
// - Before any capture there are no images; names are stable; the count grows per capture.
// - The normal program's text is byte-identical with and without a capture, and a
//   render without a request builds nothing.
// - final_colour equals the float framebuffer readback of the normal frame
//   (RaystageFloatFramebuffer) within 1e-5; accumulated_opacity is its alpha.
// - entry_points / exit_points equal the DebugOutput EntryPoints / ExitPoints
//   frames (float readback) within 1e-5; ray_length is |exit - entry| and at most sqrt(3).
// - proxy_geometry: where a ray starts from outside, the nearest front face's
//   texture coordinate is the entry point (box, tight hull, cropped proxy).
// - sample_count sums to GetLastFrameStatistics().SamplesTaken (and the
//   non-empty-block samples, texture samples and rays to theirs).
// - skipped_fraction is 0 with skipping off and > 0 (at most 1) on a sparse volume with it on.
// - depth (WriteDepth off) is within one step of the reference's threshold
//   crossing (raystage::ReferenceOpacityCrossing, as cxx.TestRaystageDepth), and
//   (WriteDepth on) equals the depth buffer the frame wrote.
// - WriteStages writes 9 EXR + 9 PNG files; the EXR reads back equal.
#include "RaystageChecks.h"
#include "RaystageReferenceView.h"
#include "RaystageTestUtilities.h"
#include "vtkRaystageReferenceUtilities.h"
#include "vtkRaystageStageFiles.h"

#include "ExrImageIO.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRaystageEntryExitProvider.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
namespace ref = vtkRaystageReferenceUtilities;
using Mapper = vtkRaystageMapper;

constexpr int Width = 160;
constexpr int Height = 128;

const float* Texels(vtkRaystageMapper* mapper, int stage)
{
  vtkImageData* image = mapper->GetStageImage(stage);
  auto* rgba = image ? vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("RGBA")) : nullptr;
  return rgba && rgba->GetNumberOfComponents() == 4 ? rgba->GetPointer(0) : nullptr;
}

size_t Pixels(vtkRaystageMapper* mapper)
{
  int dims[3];
  mapper->GetStageImage(0)->GetDimensions(dims);
  return static_cast<size_t>(dims[0]) * dims[1];
}

using raystage_checks::Fail;

int CheckNamesAndEmpty(vtkRaystageMapper* mapper)
{
  const char* expected[] = { "proxy_geometry", "entry_points", "exit_points", "ray_length",
    "sample_count", "skipped_fraction", "accumulated_opacity", "depth", "final_colour" };
  int failures = 0;
  for (int s = 0; s < Mapper::NUMBER_OF_STAGES; ++s)
  {
    failures += std::string(Mapper::GetStageName(s)) == expected[s] ? 0 : Fail("stage name");
    failures += mapper->GetStageImage(s) ? Fail("an image before any capture") : 0;
  }
  failures += Mapper::GetStageName(-1) || Mapper::GetStageName(9) ? Fail("name out of range") : 0;
  failures += mapper->GetStageImage(9) || mapper->GetStageCaptureCount() != 0
    ? Fail("image out of range or count before a capture")
    : 0;
  return failures;
}

// Max abs difference of the stage's channels [c0, c1) from a float readback, where mask A > 0.5.
double MaxDifference(const float* stage, const raystage::FloatImage& frame, size_t pixels, int c0,
  int c1, const float* mask)
{
  double d = 0.0;
  for (size_t p = 0; p < pixels; ++p)
  {
    for (int c = c0; c < c1 && (!mask || mask[4 * p + 3] > 0.5f); ++c)
    {
      d = std::max(d, static_cast<double>(std::abs(stage[4 * p + c] - frame.Pixels[4 * p + c])));
    }
  }
  return d;
}

int CheckFinal(vtkRaystageMapper* mapper, const raystage::FloatImage& frame)
{
  const float* final = Texels(mapper, Mapper::STAGE_FINAL_COLOUR);
  const float* opacity = Texels(mapper, Mapper::STAGE_ACCUMULATED_OPACITY);
  if (!final || !opacity || frame.Pixels.size() != 4 * Pixels(mapper))
  {
    return Fail("final colour / accumulated opacity stage missing or not viewport-sized");
  }
  const size_t n = Pixels(mapper);
  const double d = MaxDifference(final, frame, n, 0, 4, nullptr);
  double opacityError = 0.0, alphaSum = 0.0;
  for (size_t p = 0; p < n; ++p)
  {
    for (int c = 0; c < 4; ++c)
    {
      opacityError = std::max(opacityError, static_cast<double>(std::abs(opacity[4 * p + c] - frame.Pixels[4 * p + 3])));
    }
    alphaSum += frame.Pixels[4 * p + 3];
  }
  std::printf("final_colour vs float framebuffer: max abs %.3g (mean alpha %.3f); "
              "accumulated_opacity vs its alpha: max abs %.3g\n",
    d, alphaSum / n, opacityError);
  return d <= 1e-5 && opacityError <= 1e-5 && alphaSum / n > 0.01 ? 0 : Fail("final colour");
}

int CheckEntryExit(vtkRaystageMapper* mapper, vtkRenderer* ren)
{
  const float* entry = Texels(mapper, Mapper::STAGE_ENTRY_POINTS);
  const float* exit = Texels(mapper, Mapper::STAGE_EXIT_POINTS);
  const float* length = Texels(mapper, Mapper::STAGE_RAY_LENGTH);
  const size_t n = Pixels(mapper);
  raystage::FloatImage entryFrame, exitFrame;
  mapper->SetDebugOutput(Mapper::ENTRY_POINTS);
  raystage_test::RenderFloat(ren, entryFrame);
  mapper->SetDebugOutput(Mapper::EXIT_POINTS);
  raystage_test::RenderFloat(ren, exitFrame);
  mapper->SetDebugOutput(Mapper::FINAL);
  const double dEntry = MaxDifference(entry, entryFrame, n, 0, 4, nullptr);
  const double dExit = MaxDifference(exit, exitFrame, n, 0, 4, nullptr);
  double lengthError = 0.0, longest = 0.0;
  size_t rays = 0;
  for (size_t p = 0; p < n; ++p)
  {
    const float* a = entry + 4 * p;
    const float* b = exit + 4 * p;
    const double l = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
      (b[2] - a[2]) * (b[2] - a[2]));
    const bool ray = a[3] > 0.5f;
    rays += ray ? 1 : 0;
    lengthError = std::max(lengthError, std::abs((ray ? l : 0.0) - length[4 * p]) +
        std::abs((ray ? 1.0 : 0.0) - length[4 * p + 3]));
    longest = std::max(longest, static_cast<double>(length[4 * p]));
  }
  std::printf("entry_points vs the EntryPoints frame: max abs %.3g; exit_points vs ExitPoints: %.3g; "
              "%zu rays; ray_length vs |exit - entry|: %.3g, longest %.4f\n",
    dEntry, dExit, rays, lengthError, longest);
  return dEntry <= 1e-5 && dExit <= 1e-5 && rays > n / 10 && lengthError <= 1e-5 &&
      longest <= std::sqrt(3.0) + 1e-4 && longest > 0.5
    ? 0
    : Fail("entry / exit / ray length");
}

// Where a ray starts and a front face covers the pixel, they are the same point.
int CheckProxy(vtkRaystageMapper* mapper, const char* name)
{
  const float* proxy = Texels(mapper, Mapper::STAGE_PROXY_GEOMETRY);
  const float* entry = Texels(mapper, Mapper::STAGE_ENTRY_POINTS);
  const size_t n = Pixels(mapper);
  size_t covered = 0, rays = 0, both = 0, far = 0;
  double maxError = 0.0;
  for (size_t p = 0; p < n; ++p)
  {
    const bool c = proxy[4 * p + 3] > 0.5f, r = entry[4 * p + 3] > 0.5f;
    covered += c ? 1 : 0;
    rays += r ? 1 : 0;
    if (c && r)
    {
      ++both;
      double e = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        e = std::max(e, static_cast<double>(std::abs(proxy[4 * p + k] - entry[4 * p + k])));
      }
      maxError = std::max(maxError, e);
      far += e > 2e-3 ? 1 : 0;
    }
  }
  std::printf("%s: proxy_geometry covers %zu pixels, %zu rays start, %zu both; entry vs front "
              "face: max %.3g, %zu beyond 2e-3\n",
    name, covered, rays, both, maxError, far);
  const size_t differ = covered + rays - 2 * both;
  return both > n / 10 && differ <= both / 50 && far <= both / 200 ? 0 : Fail("proxy geometry");
}

int CheckSampleCount(vtkRaystageMapper* mapper, const char* name)
{
  const float* counts = Texels(mapper, Mapper::STAGE_SAMPLE_COUNT);
  double sums[4] = { 0, 0, 0, 0 };
  for (size_t p = 0; p < Pixels(mapper); ++p)
  {
    for (int c = 0; c < 4; ++c)
    {
      sums[c] += counts[4 * p + c];
    }
  }
  const vtkRaystageFrameStatistics& stats = mapper->GetLastFrameStatistics();
  std::printf("%s: sample_count sums %.0f samples, %.0f in non-empty blocks, %.0f texture reads, "
              "%.0f rays; statistics %lld, %lld, %lld, %lld\n",
    name, sums[0], sums[1], sums[2], sums[3], static_cast<long long>(stats.SamplesTaken),
    static_cast<long long>(stats.SamplesInNonEmptyBlocks),
    static_cast<long long>(stats.TextureSamples), static_cast<long long>(stats.RaysCast));
  return sums[0] == stats.SamplesTaken && sums[1] == stats.SamplesInNonEmptyBlocks &&
      sums[2] == stats.TextureSamples && sums[3] == stats.RaysCast && sums[0] > 0
    ? 0
    : Fail("sample count");
}

int CheckSkipped(vtkRaystageMapper* mapper, const char* name, bool expectSkipping)
{
  const float* skipped = Texels(mapper, Mapper::STAGE_SKIPPED_FRACTION);
  const float* entry = Texels(mapper, Mapper::STAGE_ENTRY_POINTS);
  double largest = 0.0, sum = 0.0;
  size_t rays = 0, alphaWrong = 0;
  for (size_t p = 0; p < Pixels(mapper); ++p)
  {
    largest = std::max(largest, static_cast<double>(skipped[4 * p]));
    const bool ray = entry[4 * p + 3] > 0.5f;
    rays += ray ? 1 : 0;
    sum += ray ? skipped[4 * p] : 0.0;
    alphaWrong += (skipped[4 * p + 3] > 0.5f) != ray ? 1 : 0;
  }
  std::printf("%s: skipped_fraction max %.4f, mean over %zu rays %.6f (skipping %s)\n", name,
    largest, rays, rays ? sum / rays : 0.0, expectSkipping ? "on" : "off");
  const bool ok = alphaWrong == 0 && largest <= 1.0 && (expectSkipping ? largest > 0.0 : largest == 0.0);
  return ok ? 0 : Fail("skipped fraction");
}

// The depth stage against the reference's crossing of the mapper's threshold, in sample steps.
int CheckDepthAgainstReference(vtkRaystageMapper* mapper, vtkImageData* image, vtkVolume* volume,
  vtkCamera* camera, int size)
{
  raystage::ReferenceTransferFunction tf;
  std::string error;
  if (!ref::MakeTransferFunction(volume->GetProperty(), tf, error))
  {
    return Fail(("reference transfer function: " + error).c_str());
  }
  const raystage_test::ReferenceView view =
    raystage_test::MakeReferenceView(image, camera, size, size);
  const double stepVoxels = 1.0 / mapper->GetSamplingRate();
  const float* depth = Texels(mapper, Mapper::STAGE_DEPTH);
  int both = 0, disagree = 0, beyondStep = 0;
  double maxSteps = 0.0;
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      const float* d = depth + 4 * (static_cast<size_t>(y) * size + x);
      glm::dvec3 expected;
      const bool cpu = raystage::ReferenceOpacityCrossing(view.Values, tf, view.Camera, x, y,
        mapper->GetDepthThreshold(), 16.0, expected);
      const bool gpu = d[3] > 0.5f;
      disagree += gpu != cpu ? 1 : 0;
      if (gpu && cpu)
      {
        const double steps = view.Steps(view.DepthToTexture(x, y, d[0]), expected, stepVoxels);
        ++both;
        maxSteps = std::max(maxSteps, steps);
        beyondStep += steps > 1.0 ? 1 : 0;
      }
    }
  }
  std::printf("depth (WriteDepth off) vs reference crossing at %.2f: %d pixels both, max %.4f "
              "steps, %d beyond one step, %d disagree on crossing\n",
    mapper->GetDepthThreshold(), both, maxSteps, beyondStep, disagree);
  return both > 1000 && beyondStep == 0 && disagree <= both / 100 ? 0 : Fail("depth vs reference");
}

// With WriteDepth on the stage is what the frame wrote into the depth buffer (1 elsewhere).
int CheckDepthAgainstBuffer(vtkRaystageMapper* mapper, vtkRenderWindow* window, int size)
{
  std::vector<float> buffer(static_cast<size_t>(size) * size, -1.0f);
  window->GetZbufferData(0, 0, size - 1, size - 1, buffer.data());
  const float* depth = Texels(mapper, Mapper::STAGE_DEPTH);
  double maxError = 0.0;
  size_t written = 0, wrongUnwritten = 0;
  for (size_t p = 0; p < buffer.size(); ++p)
  {
    if (depth[4 * p + 3] > 0.5f)
    {
      ++written;
      maxError = std::max(maxError, static_cast<double>(std::abs(depth[4 * p] - buffer[p])));
    }
    else
    {
      wrongUnwritten += buffer[p] != 1.0f ? 1 : 0;
    }
  }
  std::printf("depth (WriteDepth on) vs the depth buffer: %zu written pixels, max abs %.3g; %zu "
              "unwritten pixels not at the far plane\n",
    written, maxError, wrongUnwritten);
  return written > 1000 && maxError <= 1e-5 && wrongUnwritten == 0 ? 0 : Fail("depth vs buffer");
}

int CheckDepth()
{
  constexpr int size = 200;
  const auto ml = raystage_test::MakeMarschnerLobbVolume(41, 0.3);
  vtkRaystageMapper* mapper = ml.Mapper;
  vtkRenderer* ren;
  auto window = raystage_test::MakeWindow(size, size, &ren);
  ren->SetBackground(0, 0, 0);
  ren->AddVolume(ml.Volume);
  raystage_test::FrameCamera(ren, 30, 20);
  mapper->CaptureStages();
  window->Render();
  int failures = CheckDepthAgainstReference(
    mapper, ml.Image, ml.Volume, ren->GetActiveCamera(), size);
  mapper->WriteDepthOn();
  mapper->CaptureStages();
  window->Render();
  failures += CheckDepthAgainstBuffer(mapper, window, size);
  // MIP writes no depth: the stage is empty.
  mapper->SetCompositingMode(Mapper::MIP);
  mapper->CaptureStages();
  window->Render();
  const float* depth = Texels(mapper, Mapper::STAGE_DEPTH);
  double most = 0.0;
  for (size_t i = 0; i < 4 * static_cast<size_t>(size) * size; ++i)
  {
    most = std::max(most, static_cast<double>(depth[i]));
  }
  std::printf("depth with MIP compositing: max value %.3g (no depth)\n", most);
  return failures + (most == 0.0 ? 0 : Fail("MIP has a depth stage"));
}

int CheckFiles(vtkRaystageMapper* mapper)
{
  const std::string folder = "stages-test";
  vtksys::SystemTools::RemoveADirectory(folder);
  std::string error;
  if (!raystage_toolkit::WriteStages(mapper, folder, error))
  {
    return Fail(("WriteStages: " + error).c_str());
  }
  int files = 0, equal = 0;
  for (int s = 0; s < Mapper::NUMBER_OF_STAGES; ++s)
  {
    const std::string base = folder + "/" + Mapper::GetStageName(s);
    files += vtksys::SystemTools::FileExists(base + ".exr", true) ? 1 : 0;
    files += vtksys::SystemTools::FileExists(base + ".png", true) ? 1 : 0;
    raystage::FloatImage read;
    const float* texels = Texels(mapper, s);
    if (raystage::ReadExr(base + ".exr", read, &error) &&
      read.Pixels.size() == 4 * Pixels(mapper) &&
      std::equal(read.Pixels.begin(), read.Pixels.end(), texels))
    {
      ++equal;
    }
  }
  std::printf("WriteStages: %d of 18 files, %d of 9 EXR files read back equal\n", files, equal);
  vtkNew<vtkRaystageMapper> none;
  const bool refused = !raystage_toolkit::WriteStages(none, folder, error);
  std::printf("WriteStages before a capture: %s (%s)\n", refused ? "refused" : "wrote", error.c_str());
  return files == 18 && equal == 9 && refused ? 0 : Fail("stage files");
}

// The Marschner-Lobb scene, skipping off: every check but the sparse ones.
int CheckDenseScene()
{
  auto image = raystage_test::MakeMarschnerLobb(41);
  auto property = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(image);
  mapper->EmptySpaceSkippingOff();
  mapper->CollectStatisticsOn();
  auto volume = raystage_test::MakeVolume(mapper, property);
  vtkRenderer* ren;
  auto window = raystage_test::MakeFloatScene(volume, Width, Height, 30, 20, &ren);
  int failures = CheckNamesAndEmpty(mapper);
  raystage::FloatImage frame;
  raystage_test::RenderFloat(ren, frame);
  const std::string normal = mapper->GetFragmentShaderSource();
  const int builds = mapper->GetNumberOfProgramBuilds();
  raystage_test::RenderFloat(ren, frame);
  failures += mapper->GetNumberOfProgramBuilds() == builds ? 0 : Fail("a render without capture built");
  mapper->CaptureStages();
  raystage_test::RenderFloat(ren, frame);
  const int captureBuilds = mapper->GetNumberOfProgramBuilds() - builds;
  const bool same = mapper->GetFragmentShaderSource() == normal;
  std::printf("capture: count %d, %d programs built for it, pending %d; normal program %zu bytes, "
              "byte-identical after the capture: %s\n",
    mapper->GetStageCaptureCount(), captureBuilds, mapper->IsStageCapturePending() ? 1 : 0,
    normal.size(), same ? "yes" : "no");
  failures += same && mapper->GetStageCaptureCount() == 1 && !mapper->IsStageCapturePending()
    ? 0
    : Fail("capture count or normal program changed");
  int dims[3];
  mapper->GetStageImage(0)->GetDimensions(dims);
  failures += dims[0] == Width && dims[1] == Height ? 0 : Fail("stage image size");
  failures += CheckFinal(mapper, frame);
  failures += CheckSampleCount(mapper, "ml41");
  failures += CheckSkipped(mapper, "ml41", false);
  failures += CheckProxy(mapper, "ml41 box");
  failures += CheckFiles(mapper);
  failures += CheckEntryExit(mapper, ren);
  // A second capture compiles nothing new and counts.
  const int before = mapper->GetNumberOfProgramBuilds();
  mapper->CaptureStages();
  raystage_test::RenderFloat(ren, frame);
  std::printf("second capture: count %d, %d programs built\n", mapper->GetStageCaptureCount(),
    mapper->GetNumberOfProgramBuilds() - before);
  failures += mapper->GetStageCaptureCount() == 2 && mapper->GetNumberOfProgramBuilds() == before
    ? 0
    : Fail("second capture");
  return failures;
}

// A sparse volume with skipping on: the tight hull (rasterised provider) and skipped steps.
int CheckSparseScene()
{
  auto image = raystage_test::MakeSparseVolume(64);
  auto property = raystage_test::MakeSparseProperty(64);
  vtkNew<vtkRaystageMapper> mapper;
  mapper->SetInputData(image);
  mapper->CollectStatisticsOn();
  auto volume = raystage_test::MakeVolume(mapper, property);
  vtkRenderer* ren;
  auto window = raystage_test::MakeFloatScene(volume, Width, Height, 30, 20, &ren);
  mapper->CaptureStages();
  raystage::FloatImage frame;
  raystage_test::RenderFloat(ren, frame);
  std::printf("sparse64: skipped %d, empty block fraction %.3f, provider %s\n",
    mapper->GetLastFrameStatistics().EmptySpaceSkipped ? 1 : 0,
    mapper->GetLastFrameStatistics().EmptyBlockFraction,
    mapper->GetLastEntryExitProvider()->GetClassName());
  int failures = mapper->GetStageCaptureCount() == 1 ? 0 : Fail("sparse capture");
  failures += CheckFinal(mapper, frame);
  failures += CheckSampleCount(mapper, "sparse64");
  failures += CheckSkipped(mapper, "sparse64", true);
  failures += CheckProxy(mapper, "sparse64 tight hull");
  // A connected, cropped proxy: rasterised by the entry/exit points provider.
  vtkNew<vtkRaystageProxyGeometry> proxy;
  proxy->SetInputData(image);
  proxy->SetCropBox(0.1, 0.9, 0, 1, 0, 0.7);
  mapper->SetProxyGeometryConnection(proxy->GetOutputPort());
  mapper->CaptureStages();
  raystage_test::RenderFloat(ren, frame);
  std::printf("sparse64 cropped proxy: provider %s\n",
    mapper->GetLastEntryExitProvider()->GetClassName());
  failures += mapper->GetStageCaptureCount() == 2 ? 0 : Fail("proxy capture");
  failures += CheckFinal(mapper, frame);
  failures += CheckProxy(mapper, "sparse64 cropped proxy");
  failures += CheckSkipped(mapper, "sparse64 cropped proxy", true);
  return failures;
}
} // namespace

int TestRaystageStages(int, char*[])
{
  return raystage_checks::RunTest(
    { CheckDenseScene, CheckSparseScene, CheckDepth }, "all stage checks passed");
}
