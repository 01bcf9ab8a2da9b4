#include "BenchRun.h"

#include "RaystageCapture.h"
#include "RaystageFloatFramebuffer.h"
#include "RaystageScene.h"

#include "ExrImageIO.h"
#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace raystage_bench
{
namespace
{
namespace ref = vtkRaystageReferenceUtilities;
namespace toolkit = raystage_toolkit;

// Raystage and the stock mapper in one float-framebuffer window, one camera.
struct BenchScene
{
  toolkit::ComparedVolumes Volumes;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkRenderer* Renderer = nullptr;
};

// What the rows of one dataset are measured against.
struct Sweep
{
  const Dataset& Data;
  const Options& Opts;
  BenchScene& Scene;
  const raystage::FloatImage& Expected;
  raystage::ReferenceCamera Camera; // of the samples-per-pixel estimate
  glm::dvec3 ToIndex;               // texture coordinates to voxels
  std::vector<Row>& Rows;
};

} // namespace

bool RaystageJittering(const Options& options)
{
  if (options.Jittering >= 0)
  {
    return options.Jittering != 0;
  }
  vtkNew<vtkRaystageMapper> defaults;
  return defaults->GetJittering();
}

namespace
{
BenchScene MakeBenchScene(const Dataset& data, const Options& options)
{
  BenchScene scene;
  // The sampling of both is set for each rate.
  scene.Volumes = toolkit::MakeComparedVolumes(data.Image, data.Property, 1.0);
  // Both renderers stop a ray at the stock mapper's fixed threshold, so the
  // comparison is about sampling, not about when rays give up.
  scene.Volumes.Raystage->SetEarlyRayTermination(1.0 - 1.0 / 255.0);
  // Raystage as a user gets it (jittered by default) unless --jittering says otherwise;
  // the stock mapper at VTK's default, not jittered.
  scene.Volumes.Raystage->SetJittering(RaystageJittering(options));
  scene.Volumes.Stock->SetLockSampleDistanceToInputSpacing(0);
  scene.Volumes.Stock->SetUseJittering(0);
  scene.Window = toolkit::MakeWindow(options.Width, options.Height, &scene.Renderer);
  scene.Window->SetWindowName("raystage-bench");
  toolkit::UseFloatFramebuffer(scene.Renderer);
  scene.Renderer->AddVolume(scene.Volumes.RaystageVolume);
  scene.Renderer->AddVolume(scene.Volumes.StockVolume);
  scene.Volumes.StockVolume->VisibilityOff();
  toolkit::FrameCamera(scene.Renderer, data.Azimuth, data.Elevation);
  return scene;
}

// The share of blocks Raystage classifies empty under the transfer function
// (1D, as its statistics report after a frame with skipping on).
double MeasureEmptyBlockFraction(BenchScene& scene)
{
  vtkRaystageMapper* raystage = scene.Volumes.Raystage;
  raystage->SetClassificationMode(vtkRaystageMapper::TRANSFER_FUNCTION_1D);
  raystage->SetEmptySpaceSkipping(true);
  scene.Window->Render();
  return raystage->GetLastFrameStatistics().EmptyBlockFraction;
}

// The converged CPU reference for the scene's camera and size, written as EXR and PNG.
bool RenderReference(const Dataset& data, const Options& options, BenchScene& scene,
  DatasetSummary& summary, raystage::FloatImage& expected)
{
  const int w = options.Width, h = options.Height;
  vtkNew<vtkRaystageReferenceRenderer> reference;
  reference->SetInputData(data.Image);
  reference->SetVolume(scene.Volumes.RaystageVolume);
  reference->SetCamera(scene.Renderer->GetActiveCamera());
  reference->SetWidth(w);
  reference->SetHeight(h);
  reference->SetSamplesPerVoxel(4.0);
  reference->AutomaticConvergenceOn();
  reference->SetMaximumSamplesPerVoxel(128.0);
  std::printf("[%s] reference %dx%d ...\n", data.Name.c_str(), w, h);
  std::fflush(stdout);
  reference->Update();
  if (!ref::ToFloatImage(reference->GetOutput(), expected))
  {
    std::printf("[%s] the reference renderer produced no image\n", data.Name.c_str());
    return false;
  }
  summary.ReferenceSamplesPerVoxel = reference->GetLastSamplesPerVoxel();
  summary.ReferenceConvergenceRMSE = reference->GetLastConvergenceRMSE();
  summary.ReferenceConverged = reference->GetLastConverged();
  summary.ReferenceSeconds = reference->GetLastRenderSeconds();
  std::printf("[%s] reference: %g samples per voxel, step halving changes it by RMSE %.2g "
              "(%s), %.1f s\n",
    data.Name.c_str(), summary.ReferenceSamplesPerVoxel, summary.ReferenceConvergenceRMSE,
    summary.ReferenceConverged ? "converged" : "NOT converged", summary.ReferenceSeconds);
  std::fflush(stdout);
  std::string error;
  const std::string base = options.Out + "/reference-" + data.Name;
  if (!raystage::WriteExr(base + ".exr", expected, &error))
  {
    std::printf("[%s] could not write %s.exr: %s\n", data.Name.c_str(), base.c_str(),
      error.c_str());
  }
  toolkit::WritePNG(ref::ToImageDataRGB8(raystage::ToRGB8(expected), w, h), base + ".png");
  return true;
}

// Times frames after a warm-up that took `warmUp` seconds: at least 5 (more for
// fast frames, up to a few seconds of timing per row). A probe frame sizes the
// run unless the warm-up already shows that frames are slow.
double TimeFrames(vtkRenderWindow* window, bool quick, double warmUp, int& frames)
{
  const double probe = !quick && warmUp < 2.0 ? toolkit::SecondsToRender(window) : warmUp;
  const double budget = 4.0; // seconds of timed frames per row
  frames = quick ? 5 : std::max(5, std::min(15, static_cast<int>(budget / std::max(probe, 1e-4))));
  return toolkit::MillisecondsPerFrame(window, frames, false); // warmed up already
}

/**
 * Mean volume-texture samples per pixel over all pixels (0 where a ray misses
 * the box), from each pixel's ray segment through the box as the reference
 * computes it: Raystage takes ceil(segment length in voxels * rate) samples
 * (shaders/raycast.glsl), the stock mapper ceil(world length / sample distance).
 * An estimate and an upper bound: early ray termination and skipped space are
 * not counted.
 */
double SamplesPerPixelEstimate(const raystage::ReferenceCamera& camera, const glm::dvec3& toIndex,
  double rate, double stockSampleDistance)
{
  double sum = 0.0;
  for (int y = 0; y < camera.Height; ++y)
  {
    for (int x = 0; x < camera.Width; ++x)
    {
      glm::dvec3 entry, exit;
      if (!raystage::ReferenceRaySegment(camera, x, y, entry, exit))
      {
        continue;
      }
      if (stockSampleDistance > 0.0)
      {
        const double world =
          glm::length(glm::dvec3(camera.TextureToWorld * glm::dvec4(exit - entry, 0.0)));
        sum += std::ceil(world / stockSampleDistance);
      }
      else
      {
        sum += std::min(16384.0, std::ceil(glm::length((exit - entry) * toIndex) * rate));
      }
    }
  }
  return sum / (static_cast<double>(camera.Width) * camera.Height);
}

// A warm-up frame (compiles, uploads; for Raystage with the statistics pass on,
// which counts its texture samples); returns its seconds.
double WarmUp(Sweep& sweep, Row& row)
{
  vtkRaystageMapper* raystage = sweep.Scene.Volumes.Raystage;
  const bool mine = row.Renderer == "raystage";
  raystage->SetCollectStatistics(mine);
  const double seconds = toolkit::SecondsToRender(sweep.Scene.Window);
  if (mine)
  {
    const vtkRaystageFrameStatistics& stats = raystage->GetLastFrameStatistics();
    row.SamplesPerPixel =
      static_cast<double>(stats.TextureSamples) / (static_cast<double>(row.Width) * row.Height);
    row.SamplesMeasured = true;
    row.TakenPerNonEmpty = stats.SamplesInNonEmptyBlocks > 0
      ? static_cast<double>(stats.SamplesTaken) / stats.SamplesInNonEmptyBlocks
      : 0.0;
    raystage->SetCollectStatistics(false);
  }
  return seconds;
}

// The last frame's float image against the reference, into the row's errors.
bool CompareLastFrame(Sweep& sweep, Row& row)
{
  raystage::FloatImage image;
  if (!toolkit::ReadFloatFramebuffer(sweep.Scene.Renderer, image))
  {
    std::printf("[%s] could not read the float framebuffer\n", sweep.Data.Name.c_str());
    return false;
  }
  const long long bad = toolkit::CountNonFinite(image);
  const raystage::ImageComparison cmp = raystage::CompareImages(image, sweep.Expected);
  if (!cmp.Valid || bad)
  {
    std::printf("[%s] %s: %s\n", sweep.Data.Name.c_str(), row.Renderer.c_str(),
      bad ? "non-finite values in the image" : cmp.Error.c_str());
    return false;
  }
  row.RMSE = cmp.RMSE;
  row.MaxAbs = cmp.MaxAbsError;
  row.PSNR = cmp.PSNR;
  return true;
}

// One row: the warm-up, the timed frames, then the errors of the last frame.
bool MeasureRow(Sweep& sweep, const std::string& renderer, const std::string& classification,
  bool ess, double rate, double fullRaySamples, double target = 0.0)
{
  Row row;
  row.ErrorTarget = target;
  row.Renderer = renderer;
  row.Dataset = sweep.Data.Name;
  row.Width = sweep.Opts.Width;
  row.Height = sweep.Opts.Height;
  row.SamplingRate = rate;
  row.Classification = classification;
  row.Ess = ess;
  row.FullRaySamplesPerPixel = fullRaySamples;
  row.SamplesPerPixel = fullRaySamples;
  const double warmUp = WarmUp(sweep, row);
  row.MsPerFrame = TimeFrames(sweep.Scene.Window, sweep.Opts.Quick, warmUp, row.Frames);
  if (!CompareLastFrame(sweep, row))
  {
    return false;
  }
  std::printf("[%s] %-8s %-13s ess=%d %s %-5g %9.2f ms/frame (%2d frames)  RMSE %7.3f/255  "
              "max %7.2f/255  PSNR %6.2f dB  %7.1f samples/pixel (%s)\n",
    row.Dataset.c_str(), renderer.c_str(), classification.c_str(), ess ? 1 : 0,
    target > 0 ? "target" : "rate", target > 0 ? target : rate,
    row.MsPerFrame, row.Frames, 255.0 * row.RMSE, 255.0 * row.MaxAbs, row.PSNR,
    row.SamplesPerPixel, row.SamplesMeasured ? "counted" : "estimate");
  std::fflush(stdout);
  sweep.Rows.push_back(row);
  return true;
}

// Raystage at one rate: each classification, empty-space skipping off and on.
bool MeasureRaystage(Sweep& sweep, double rate)
{
  const struct
  {
    int Mode;
    const char* Name;
  } classifications[] = { { vtkRaystageMapper::TRANSFER_FUNCTION_1D, "tf1d" },
    { vtkRaystageMapper::PRE_INTEGRATED, "preintegrated" } };
  const double samples = SamplesPerPixelEstimate(sweep.Camera, sweep.ToIndex, rate, 0.0);
  toolkit::ComparedVolumes& volumes = sweep.Scene.Volumes;
  volumes.RaystageVolume->VisibilityOn();
  volumes.StockVolume->VisibilityOff();
  volumes.Raystage->SetSamplingRate(rate);
  bool ok = true;
  for (const auto& classification : classifications)
  {
    volumes.Raystage->SetClassificationMode(classification.Mode);
    for (bool ess : { false, true })
    {
      volumes.Raystage->SetEmptySpaceSkipping(ess);
      ok = MeasureRow(sweep, "raystage", classification.Name, ess, rate, samples) && ok;
    }
  }
  return ok;
}

// Raystage at one error target (rate: the finest lattice's): each classification, skipping on.
bool MeasureErrorTarget(Sweep& sweep, double target)
{
  const double rate = 16.0; // vtkRaystageStepLengths::FinestRate: the full ray at the finest step
  const double samples = SamplesPerPixelEstimate(sweep.Camera, sweep.ToIndex, rate, 0.0);
  toolkit::ComparedVolumes& volumes = sweep.Scene.Volumes;
  volumes.RaystageVolume->VisibilityOn();
  volumes.StockVolume->VisibilityOff();
  volumes.Raystage->SetErrorTarget(target);
  volumes.Raystage->SetEmptySpaceSkipping(true);
  bool ok = true;
  for (int mode : { vtkRaystageMapper::TRANSFER_FUNCTION_1D, vtkRaystageMapper::PRE_INTEGRATED })
  {
    volumes.Raystage->SetClassificationMode(mode);
    const char* name = mode == vtkRaystageMapper::PRE_INTEGRATED ? "preintegrated" : "tf1d";
    ok = MeasureRow(sweep, "raystage", name, true, 0.0, samples, target) && ok;
  }
  volumes.Raystage->SetErrorTarget(0.0);
  return ok;
}

// The stock mapper at one rate: the same sample distance along the ray.
bool MeasureStock(Sweep& sweep, double rate)
{
  const double sampleDistance = toolkit::MinimumSpacing(sweep.Data.Image) / rate;
  toolkit::ComparedVolumes& volumes = sweep.Scene.Volumes;
  volumes.Stock->SetSampleDistance(static_cast<float>(sampleDistance));
  volumes.RaystageVolume->VisibilityOff();
  volumes.StockVolume->VisibilityOn();
  return MeasureRow(sweep, "vtk-gpu", "tf1d", false, rate,
    SamplesPerPixelEstimate(sweep.Camera, sweep.ToIndex, rate, sampleDistance));
}

// The sweep's estimate camera (the scene's, in the box's texture coordinates).
void SetUpEstimate(Sweep& sweep)
{
  vtkImageData* image = sweep.Data.Image;
  vtkNew<vtkMatrix4x4> textureToWorld;
  vtkRaystageProxyGeometry::ComputeTextureToData(image, textureToWorld);
  sweep.Camera = ref::MakeCamera(
    sweep.Scene.Renderer->GetActiveCamera(), sweep.Opts.Width, sweep.Opts.Height, textureToWorld);
  int dims[3];
  image->GetDimensions(dims);
  sweep.ToIndex = glm::dvec3(dims[0] - 1, dims[1] - 1, dims[2] - 1);
}
} // namespace

bool BenchDataset(const Dataset& data, const Options& options, const std::vector<double>& rates,
  std::vector<Row>& rows, DatasetSummary& summary)
{
  summary.Data = data;
  BenchScene scene = MakeBenchScene(data, options);
  summary.EmptyBlocks = MeasureEmptyBlockFraction(scene);
  std::printf("[%s] %s\n[%s] transfer function: %s\n[%s] empty 8^3 blocks under it: %.1f%%\n",
    data.Name.c_str(), data.Description.c_str(), data.Name.c_str(), data.TransferFunction.c_str(),
    data.Name.c_str(), 100.0 * summary.EmptyBlocks);
  std::fflush(stdout);

  raystage::FloatImage expected;
  if (!RenderReference(data, options, scene, summary, expected))
  {
    return false;
  }
  Sweep sweep{ data, options, scene, expected, {}, {}, rows };
  SetUpEstimate(sweep);
  bool ok = true;
  for (double rate : rates)
  {
    ok = MeasureRaystage(sweep, rate) && ok;
    ok = MeasureStock(sweep, rate) && ok;
  }
  for (double target : options.ErrorTargets)
  {
    ok = MeasureErrorTarget(sweep, target) && ok;
  }
  return ok;
}
} // namespace raystage_bench
