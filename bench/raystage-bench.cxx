// raystage-bench: run time against error, Raystage beside VTK's stock GPU ray
// caster (vtkOpenGLGPUVolumeRayCastMapper), in one process, window and camera.
//
// For each dataset it renders the converged CPU reference (vtkRaystageReferenceRenderer),
// then sweeps the sampling rate (samples per voxel along the ray) for Raystage
// (each classification, with and without empty-space skipping once the mapper has
// it) and for the stock mapper at the same sample distance (min spacing / rate,
// no auto adjustment). Per row: median ms/frame (glFinish before reading the
// clock), RMSE, max abs error and PSNR of the unquantised float RGBA image
// (premultiplied, over transparent black) against the reference, and the mean
// number of volume-texture samples per pixel (counted by Raystage's statistics
// pass; for the stock mapper an estimate from each pixel's ray segment, see
// SamplesPerPixelEstimate).
//
// Writes into --out: results.json, results.csv, results.md, error_vs_time.png
// (log-log RMSE against ms/frame, one chart per dataset) and per dataset
// reference-<name>.exr / .png.
//
//   raystage-bench [--data FILE...] [--datasets NAME,...] [--out DIR] [--size W H] [--quick]
#include "RaystageFloatFramebuffer.h"
#include "RaystageTestUtilities.h"

#include "AnalyticVolumes.h"
#include "ExrImageIO.h"
#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkAxis.h"
#include "vtkCamera.h"
#include "vtkChartMatrix.h"
#include "vtkChartXY.h"
#include "vtkColorTransferFunction.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPNGWriter.h"
#include "vtkPen.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkStructuredPoints.h"
#include "vtkStructuredPointsReader.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkTimerLog.h"
#include "vtkVector.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
namespace ref = vtkRaystageReferenceUtilities;

// ---------------------------------------------------------------------------
// Options

struct Options
{
  std::vector<std::string> DataFiles;
  std::vector<std::string> Datasets; // generated ones by name; empty: the default set
  std::string Out = "bench-output";
  int Width = 512;
  int Height = 512;
  bool SizeGiven = false;
  bool Quick = false;
};

const char* const Usage =
  "usage: raystage-bench [--data FILE...] [--datasets NAME,...] [--out DIR] [--size W H] "
  "[--quick]\n"
  "  --data FILE...     volumes readable by VTK (.vti, .vtk structured points, .mhd/.mha)\n"
  "  --datasets LIST    generated volumes, comma separated: ml41 ml64 ml128 ml256 sparse128\n"
  "                     sparse256 wavelet128 wavelet256 (default: ml41,ml256,sparse256,\n"
  "                     wavelet256; with --quick: ml41,ml128,sparse128,wavelet128)\n"
  "  --out DIR          output folder (default bench-output)\n"
  "  --size W H         image size (default 512 512)\n"
  "  --quick            rates 0.5 1 2 4, smaller volumes, 5 timed frames: a few minutes\n";

bool ParseOptions(int argc, char* argv[], Options& options)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--data")
    {
      while (i + 1 < argc && std::strncmp(argv[i + 1], "--", 2) != 0)
      {
        options.DataFiles.emplace_back(argv[++i]);
      }
      if (options.DataFiles.empty())
      {
        return false;
      }
    }
    else if (arg == "--datasets" && i + 1 < argc)
    {
      std::stringstream list(argv[++i]);
      std::string name;
      while (std::getline(list, name, ','))
      {
        if (!name.empty())
        {
          options.Datasets.push_back(name);
        }
      }
    }
    else if (arg == "--out" && i + 1 < argc)
    {
      options.Out = argv[++i];
    }
    else if (arg == "--size" && i + 2 < argc)
    {
      options.Width = std::atoi(argv[++i]);
      options.Height = std::atoi(argv[++i]);
      options.SizeGiven = true;
    }
    else if (arg == "--quick")
    {
      options.Quick = true;
    }
    else
    {
      return false;
    }
  }
  return options.Width >= 16 && options.Height >= 16 && options.Width <= 8192 &&
    options.Height <= 8192;
}

// ---------------------------------------------------------------------------
// Datasets and their transfer functions

struct Dataset
{
  std::string Name;        // short key: results' "dataset"
  std::string Description; // for the Markdown
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkVolumeProperty> Property;
  std::string TransferFunction; // a sentence for the Markdown
  double Azimuth = 30.0;
  double Elevation = 20.0;
};

// Points of a 3D image with a float scalar array named `name`, filled by f(i, j, k).
vtkSmartPointer<vtkImageData> MakeGrid(int n, double spacing, double origin, const char* name,
  const std::function<float(int, int, int)>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(origin, origin, origin);
  vtkNew<vtkFloatArray> values;
  values->SetName(name);
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  float* out = values->GetPointer(0);
  vtkSMPTools::For(0, n, [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k)
    {
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          out[(static_cast<std::size_t>(k) * n + j) * n + i] = f(i, j, k);
        }
      }
    }
  });
  image->GetPointData()->SetScalars(values);
  return image;
}

vtkSmartPointer<vtkVolumeProperty> MakePropertyFrom(
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity, double unitDistance)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(unitDistance);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

// ParaView's defaults for a new volume: "Cool to Warm" colours, a linear opacity
// ramp from 0 to 1 over the range, and the approximate cell length
// (diagonal / cube root of the number of cells) as scalar opacity unit distance.
vtkSmartPointer<vtkVolumeProperty> MakeParaViewLikeProperty(vtkImageData* image, std::string& text)
{
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range, 0);
  if (!(range[1] > range[0]))
  {
    range[1] = range[0] + 1.0;
  }
  vtkNew<vtkColorTransferFunction> color;
  color->SetColorSpaceToDiverging();
  color->AddRGBPoint(range[0], 0.231, 0.298, 0.753);
  color->AddRGBPoint(0.5 * (range[0] + range[1]), 0.865, 0.865, 0.865);
  color->AddRGBPoint(range[1], 0.706, 0.016, 0.150);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0], 0.0);
  opacity->AddPoint(range[1], 1.0);
  double bounds[6];
  image->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double cells = std::max<double>(1.0, static_cast<double>(image->GetNumberOfCells()));
  const double unitDistance = diagonal > 0 ? diagonal / std::cbrt(cells) : 1.0;
  std::ostringstream s;
  s << "ParaView-like default: Cool to Warm over [" << range[0] << ", " << range[1]
    << "], opacity ramp 0 to 1, unit distance " << unitDistance << " (approximate cell length)";
  text = s.str();
  return MakePropertyFrom(color, opacity, unitDistance);
}

Dataset MakeMarschnerLobbDataset(int n)
{
  Dataset d;
  d.Name = "ml" + std::to_string(n);
  d.Description = "Marschner-Lobb (fM = 6, alpha = 0.25) on [-1,1]^3, " + std::to_string(n) +
    "^3 float";
  const double spacing = 2.0 / (n - 1);
  d.Image = MakeGrid(n, spacing, -1.0, "MarschnerLobb", [=](int i, int j, int k) {
    return static_cast<float>(
      raystage::MarschnerLobb(-1 + i * spacing, -1 + j * spacing, -1 + k * spacing));
  });
  d.Property = raystage_test::MakeProperty(0.0, 1.0, 0.1);
  d.TransferFunction = "the tests' MakeProperty(0, 1): blue-green-yellow-red, opacity 0 below "
                       "0.3 rising to 0.9 at 1, unit distance 0.1";
  return d;
}

// A few Gaussian blobs and a thin spherical shell in an otherwise empty 256^3 box
// (spacing 1): most 8^3 blocks are empty under the transfer function.
Dataset MakeSparseDataset(int n)
{
  Dataset d;
  d.Name = "sparse" + std::to_string(n);
  d.Description = "generated sparse volume, " + std::to_string(n) +
    "^3 float: 7 Gaussian blobs and a thin spherical shell, empty elsewhere";
  const double s = n / 256.0; // the shapes scale with the grid
  struct Blob
  {
    double X, Y, Z, Sigma, Peak;
  };
  const Blob blobs[] = { { 0.30, 0.30, 0.30, 9, 1.0 }, { 0.70, 0.35, 0.60, 7, 0.9 },
    { 0.50, 0.50, 0.50, 11, 1.0 }, { 0.25, 0.72, 0.55, 6, 0.8 }, { 0.62, 0.68, 0.28, 8, 1.0 },
    { 0.82, 0.80, 0.80, 6, 0.9 }, { 0.15, 0.20, 0.85, 7, 1.0 } };
  const double c = 0.5 * (n - 1), shellRadius = 0.36 * n, shellSigma = 1.5 * s;
  d.Image = MakeGrid(n, 1.0, 0.0, "Sparse", [&](int i, int j, int k) {
    double v = 0.0;
    for (const Blob& b : blobs)
    {
      const double dx = i - b.X * (n - 1), dy = j - b.Y * (n - 1), dz = k - b.Z * (n - 1);
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double sigma = b.Sigma * s;
      if (r2 < 25.0 * sigma * sigma)
      {
        v = std::max(v, b.Peak * std::exp(-0.5 * r2 / (sigma * sigma)));
      }
    }
    const double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c));
    const double shell = (r - shellRadius) / shellSigma;
    if (std::abs(shell) < 5.0)
    {
      v = std::max(v, 0.45 * std::exp(-0.5 * shell * shell));
    }
    return static_cast<float>(v);
  });
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.3, 0.9);
  color->AddRGBPoint(0.45, 0.3, 0.7, 1.0);
  color->AddRGBPoint(0.7, 1.0, 0.7, 0.2);
  color->AddRGBPoint(1.0, 1.0, 0.25, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.1, 0.0);
  opacity->AddPoint(0.45, 0.12);
  opacity->AddPoint(1.0, 0.7);
  d.Property = MakePropertyFrom(color, opacity, 2.0 * s);
  d.TransferFunction = "opacity 0 below 0.1, 0.12 at the shell's peak (0.45), 0.7 at 1; blue "
                       "shell, orange blobs; unit distance 2 voxels";
  d.Azimuth = 25.0;
  d.Elevation = 15.0;
  return d;
}

// ParaView's Wavelet source (vtkRTAnalyticSource) at n^3: dense everywhere.
Dataset MakeWaveletDataset(int n)
{
  Dataset d;
  d.Name = "wavelet" + std::to_string(n);
  d.Description = "ParaView's Wavelet (vtkRTAnalyticSource, default parameters) at " +
    std::to_string(n) + "^3 float: dense";
  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(-n / 2, n - 1 - n / 2, -n / 2, n - 1 - n / 2, -n / 2, n - 1 - n / 2);
  source->Update();
  d.Image = vtkSmartPointer<vtkImageData>::New();
  d.Image->ShallowCopy(source->GetOutput());
  d.Property = MakeParaViewLikeProperty(d.Image, d.TransferFunction);
  return d;
}

bool MakeGeneratedDataset(const std::string& name, Dataset& d)
{
  const std::map<std::string, std::function<Dataset()>> makers = {
    { "ml41", [] { return MakeMarschnerLobbDataset(41); } },
    { "ml64", [] { return MakeMarschnerLobbDataset(64); } },
    { "ml128", [] { return MakeMarschnerLobbDataset(128); } },
    { "ml256", [] { return MakeMarschnerLobbDataset(256); } },
    { "sparse128", [] { return MakeSparseDataset(128); } },
    { "sparse256", [] { return MakeSparseDataset(256); } },
    { "wavelet128", [] { return MakeWaveletDataset(128); } },
    { "wavelet256", [] { return MakeWaveletDataset(256); } },
  };
  auto it = makers.find(name);
  if (it == makers.end())
  {
    return false;
  }
  d = it->second();
  return true;
}

bool ReadDataset(const std::string& path, Dataset& d, std::string& error)
{
  const std::string ext = vtksys::SystemTools::LowerCase(
    vtksys::SystemTools::GetFilenameLastExtension(path));
  vtkSmartPointer<vtkImageData> image;
  if (!vtksys::SystemTools::FileExists(path))
  {
    error = "no such file";
    return false;
  }
  if (ext == ".vti")
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    image = reader->GetOutput();
  }
  else if (ext == ".vtk")
  {
    vtkNew<vtkStructuredPointsReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    image = reader->GetOutput();
  }
  else if (ext == ".mhd" || ext == ".mha")
  {
    vtkNew<vtkMetaImageReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    image = reader->GetOutput();
  }
  else
  {
    error = "unknown extension " + ext + " (.vti, .vtk, .mhd, .mha)";
    return false;
  }
  int dims[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dims);
  }
  if (!image || dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    error = "not a 3D image";
    return false;
  }
  vtkPointData* pd = image->GetPointData();
  if (!pd->GetScalars() && pd->GetNumberOfArrays() > 0)
  {
    pd->SetScalars(pd->GetArray(0));
  }
  if (!pd->GetScalars() || pd->GetScalars()->GetNumberOfComponents() != 1)
  {
    error = "needs a one-component point scalar array";
    return false;
  }
  d.Image = vtkSmartPointer<vtkImageData>::New();
  d.Image->ShallowCopy(image);
  d.Name = vtksys::SystemTools::GetFilenameWithoutLastExtension(path);
  const double* spacing = d.Image->GetSpacing();
  std::ostringstream s;
  s << vtksys::SystemTools::GetFilenameName(path) << ": " << dims[0] << "x" << dims[1] << "x"
    << dims[2] << " " << pd->GetScalars()->GetDataTypeAsString() << ", spacing " << spacing[0]
    << " " << spacing[1] << " " << spacing[2];
  d.Description = s.str();
  d.Property = MakeParaViewLikeProperty(d.Image, d.TransferFunction);
  return true;
}

// Share of the 8^3 blocks (each with its boundary points) where the transfer
// function's opacity is 0 at every point.
double EmptyBlockFraction(vtkImageData* image, vtkVolumeProperty* property)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  const int nb[3] = { std::max(1, (dims[0] - 1 + 7) / 8), std::max(1, (dims[1] - 1 + 7) / 8),
    std::max(1, (dims[2] - 1 + 7) / 8) };
  std::vector<double> hi(static_cast<std::size_t>(nb[0]) * nb[1] * nb[2],
    -std::numeric_limits<double>::infinity());
  std::vector<double> lo(hi.size(), std::numeric_limits<double>::infinity());
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const double v =
          scalars->GetComponent((static_cast<vtkIdType>(k) * dims[1] + j) * dims[0] + i, 0);
        // A point on a block boundary belongs to both blocks.
        for (int bk = std::max(0, (k - 1) / 8); bk <= std::min(nb[2] - 1, k / 8); ++bk)
          for (int bj = std::max(0, (j - 1) / 8); bj <= std::min(nb[1] - 1, j / 8); ++bj)
            for (int bi = std::max(0, (i - 1) / 8); bi <= std::min(nb[0] - 1, i / 8); ++bi)
            {
              const std::size_t b = (static_cast<std::size_t>(bk) * nb[1] + bj) * nb[0] + bi;
              lo[b] = std::min(lo[b], v);
              hi[b] = std::max(hi[b], v);
            }
      }
    }
  }
  // Empty when the opacity function is 0 over the block's whole value range.
  const int n = 1024;
  const double* range = opacity->GetRange();
  std::vector<double> table(n);
  opacity->GetTable(range[0], range[1], n, table.data());
  auto maxOpacity = [&](double a, double b) {
    double m = std::max(opacity->GetValue(a), opacity->GetValue(b));
    const double step = (range[1] - range[0]) / (n - 1);
    for (int t = 0; t < n; ++t)
    {
      const double x = range[0] + t * step;
      if (x >= a - step && x <= b + step)
      {
        m = std::max(m, table[t]);
      }
    }
    return m;
  };
  std::size_t empty = 0;
  for (std::size_t b = 0; b < hi.size(); ++b)
  {
    empty += maxOpacity(lo[b], hi[b]) <= 0.0 ? 1 : 0;
  }
  return static_cast<double>(empty) / static_cast<double>(hi.size());
}

// ---------------------------------------------------------------------------
// Measurements

struct Row
{
  std::string Renderer; // "raystage" or "vtk-gpu"
  std::string Dataset;
  int Width = 0;
  int Height = 0;
  double SamplingRate = 0.0;
  std::string Classification; // "tf1d", "preintegrated"
  bool Ess = false;
  double MsPerFrame = 0.0;
  int Frames = 0;
  double RMSE = 0.0;
  double MaxAbs = 0.0;
  double PSNR = 0.0;
  double SamplesPerPixel = 0.0; // measured (Raystage statistics) or estimated (stock)
  double FullRaySamplesPerPixel = 0.0; // the estimate for both (SamplesPerPixelEstimate)
  bool SamplesMeasured = false;
  // Raystage: ray samples taken / ray samples in blocks that can be visible (0: not known).
  double TakenPerNonEmpty = 0.0;
};

// Times frames after a warm-up that took `warmUp` seconds: at least 5 (more for
// fast frames, up to a few seconds of timing per row). A probe frame sizes the
// run unless the warm-up already shows that frames are slow.
double TimeFrames(vtkRenderWindow* window, bool quick, double warmUp, int& frames)
{
  double probe = warmUp;
  if (!quick && warmUp < 2.0)
  {
    const double start = vtkTimerLog::GetUniversalTime();
    window->Render();
    window->WaitForCompletion();
    probe = vtkTimerLog::GetUniversalTime() - start;
  }
  const double budget = 4.0; // seconds of timed frames per row
  frames = quick ? 5 : std::max(5, std::min(15, static_cast<int>(budget / std::max(probe, 1e-4))));
  return raystage_test::MillisecondsPerFrame(window, frames, false); // warmed up already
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

std::string Format(const char* format, double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

// A JSON number (finite), or null.
std::string JsonNumber(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  return Format("%.9g", value);
}

void WritePNG(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
}

struct DatasetSummary
{
  Dataset Data;
  double ReferenceSamplesPerVoxel = 0.0;
  double ReferenceConvergenceRMSE = 0.0;
  bool ReferenceConverged = false;
  double ReferenceSeconds = 0.0;
  double EmptyBlocks = 0.0;
};

// ---------------------------------------------------------------------------
// One dataset: the reference, then the sweep.

bool BenchDataset(const Dataset& data, const Options& options, const std::vector<double>& rates,
  std::vector<Row>& rows, DatasetSummary& summary)
{
  const int w = options.Width, h = options.Height;
  int dims[3];
  data.Image->GetDimensions(dims);
  const double* spacing = data.Image->GetSpacing();
  const double minSpacing = std::min(spacing[0], std::min(spacing[1], spacing[2]));
  summary.Data = data;
  summary.EmptyBlocks = EmptyBlockFraction(data.Image, data.Property);
  std::printf("[%s] %s\n[%s] transfer function: %s\n[%s] empty 8^3 blocks under it: %.1f%%\n",
    data.Name.c_str(), data.Description.c_str(), data.Name.c_str(), data.TransferFunction.c_str(),
    data.Name.c_str(), 100.0 * summary.EmptyBlocks);
  std::fflush(stdout);

  vtkNew<vtkRaystageMapper> raystage;
  raystage->SetInputData(data.Image);
  // Both renderers stop a ray at the stock mapper's fixed threshold, so the
  // comparison is about sampling, not about when rays give up.
  raystage->SetEarlyRayTermination(1.0 - 1.0 / 255.0);
  raystage->SetJittering(false);
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
  stock->SetInputData(data.Image);
  stock->SetAutoAdjustSampleDistances(0);
  stock->SetLockSampleDistanceToInputSpacing(0);
  stock->SetUseJittering(0);
  auto raystageVolume = raystage_test::MakeVolume(raystage, data.Property);
  auto stockVolume = raystage_test::MakeVolume(stock, data.Property);

  vtkRenderer* renderer;
  auto window = raystage_test::MakeWindow(w, h, &renderer);
  window->SetWindowName("raystage-bench");
  raystage_test::UseFloatFramebuffer(renderer);
  renderer->AddVolume(raystageVolume);
  renderer->AddVolume(stockVolume);
  stockVolume->VisibilityOff();
  raystage_test::FrameCamera(renderer, data.Azimuth, data.Elevation);

  // The reference for this camera and size.
  vtkNew<vtkRaystageReferenceRenderer> reference;
  reference->SetInputData(data.Image);
  reference->SetVolume(raystageVolume);
  reference->SetCamera(renderer->GetActiveCamera());
  reference->SetWidth(w);
  reference->SetHeight(h);
  reference->SetSamplesPerVoxel(4.0);
  reference->AutomaticConvergenceOn();
  reference->SetMaximumSamplesPerVoxel(128.0);
  std::printf("[%s] reference %dx%d ...\n", data.Name.c_str(), w, h);
  std::fflush(stdout);
  reference->Update();
  raystage::FloatImage expected;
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
  WritePNG(ref::ToImageDataRGB8(raystage::ToRGB8(expected), w, h), base + ".png");

  // The camera of the samples-per-pixel estimate.
  vtkNew<vtkMatrix4x4> textureToWorld;
  vtkRaystageProxyGeometry::ComputeTextureToData(data.Image, textureToWorld);
  const raystage::ReferenceCamera camera =
    ref::MakeCamera(renderer->GetActiveCamera(), w, h, textureToWorld);
  const glm::dvec3 toIndex(dims[0] - 1, dims[1] - 1, dims[2] - 1);

  // One row: a warm-up frame (compiles, uploads; for Raystage with the
  // statistics pass on, which counts its texture samples), the timed frames,
  // then the last frame's float image against the reference.
  auto measure = [&](const std::string& renderer_, const std::string& classification, bool ess,
                   double rate, double fullRaySamples) {
    Row row;
    row.Renderer = renderer_;
    row.Dataset = data.Name;
    row.Width = w;
    row.Height = h;
    row.SamplingRate = rate;
    row.Classification = classification;
    row.Ess = ess;
    row.FullRaySamplesPerPixel = fullRaySamples;
    row.SamplesPerPixel = fullRaySamples;
    const bool mine = renderer_ == "raystage";
    raystage->SetCollectStatistics(mine);
    const double start = vtkTimerLog::GetUniversalTime();
    window->Render();
    window->WaitForCompletion();
    const double warmUp = vtkTimerLog::GetUniversalTime() - start;
    if (mine)
    {
      const vtkRaystageFrameStatistics& stats = raystage->GetLastFrameStatistics();
      row.SamplesPerPixel =
        static_cast<double>(stats.TextureSamples) / (static_cast<double>(w) * h);
      row.SamplesMeasured = true;
      row.TakenPerNonEmpty = stats.SamplesInNonEmptyBlocks > 0
        ? static_cast<double>(stats.SamplesTaken) / stats.SamplesInNonEmptyBlocks
        : 0.0;
      raystage->SetCollectStatistics(false);
    }
    row.MsPerFrame = TimeFrames(window, options.Quick, warmUp, row.Frames);
    raystage::FloatImage image;
    if (!raystage_test::ReadFloatFramebuffer(renderer, image))
    {
      std::printf("[%s] could not read the float framebuffer\n", data.Name.c_str());
      return false;
    }
    const long long bad = raystage_test::CountNonFinite(image);
    const raystage::ImageComparison cmp = raystage::CompareImages(image, expected);
    if (!cmp.Valid || bad)
    {
      std::printf("[%s] %s: %s\n", data.Name.c_str(), renderer_.c_str(),
        bad ? "non-finite values in the image" : cmp.Error.c_str());
      return false;
    }
    row.RMSE = cmp.RMSE;
    row.MaxAbs = cmp.MaxAbsError;
    row.PSNR = cmp.PSNR;
    std::printf("[%s] %-8s %-13s ess=%d rate %-5g %9.2f ms/frame (%2d frames)  RMSE %7.3f/255  "
                "max %7.2f/255  PSNR %6.2f dB  %7.1f samples/pixel (%s)\n",
      data.Name.c_str(), renderer_.c_str(), classification.c_str(), ess ? 1 : 0, rate,
      row.MsPerFrame, row.Frames, 255.0 * row.RMSE, 255.0 * row.MaxAbs, row.PSNR,
      row.SamplesPerPixel, row.SamplesMeasured ? "counted" : "estimate");
    std::fflush(stdout);
    rows.push_back(row);
    return true;
  };

  // Raystage: each classification, each empty-space-skipping setting it supports.
  const struct
  {
    int Mode;
    const char* Name;
  } classifications[] = { { vtkRaystageMapper::TRANSFER_FUNCTION_1D, "tf1d" },
    { vtkRaystageMapper::PRE_INTEGRATED, "preintegrated" } };
  const bool essModes[] = { false, true }; // empty-space skipping off and on
  bool ok = true;
  for (double rate : rates)
  {
    const double raystageSamples = SamplesPerPixelEstimate(camera, toIndex, rate, 0.0);
    raystageVolume->VisibilityOn();
    stockVolume->VisibilityOff();
    raystage->SetSamplingRate(rate);
    for (const auto& classification : classifications)
    {
      raystage->SetClassificationMode(classification.Mode);
      for (bool ess : essModes)
      {
        raystage->SetEmptySpaceSkipping(ess);
        ok = measure("raystage", classification.Name, ess, rate, raystageSamples) && ok;
      }
    }

    // The stock mapper at the same sample distance along the ray.
    const double sampleDistance = minSpacing / rate;
    stock->SetSampleDistance(static_cast<float>(sampleDistance));
    raystageVolume->VisibilityOff();
    stockVolume->VisibilityOn();
    ok = measure("vtk-gpu", "tf1d", false, rate,
           SamplesPerPixelEstimate(camera, toIndex, rate, sampleDistance)) &&
      ok;
  }
  return ok;
}

// ---------------------------------------------------------------------------
// Outputs

bool WriteJson(const std::string& path, const std::vector<Row>& rows)
{
  std::ofstream out(path);
  out << "[\n";
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    const Row& r = rows[i];
    out << "  {\"renderer\": \"" << r.Renderer << "\", \"dataset\": \"" << r.Dataset
        << "\", \"width\": " << r.Width << ", \"height\": " << r.Height
        << ", \"sampling_rate\": " << JsonNumber(r.SamplingRate) << ", \"classification\": \""
        << r.Classification << "\", \"ess\": " << (r.Ess ? "true" : "false")
        << ", \"ms_per_frame\": " << JsonNumber(r.MsPerFrame) << ", \"rmse\": "
        << JsonNumber(r.RMSE) << ", \"max_abs\": " << JsonNumber(r.MaxAbs)
        << ", \"psnr\": " << JsonNumber(r.PSNR) << ", \"samples_per_pixel\": "
        << JsonNumber(r.SamplesPerPixel) << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
  }
  out << "]\n";
  return static_cast<bool>(out);
}

bool WriteCsv(const std::string& path, const std::vector<Row>& rows)
{
  std::ofstream out(path);
  out << "renderer,dataset,width,height,sampling_rate,classification,ess,ms_per_frame,rmse,"
         "max_abs,psnr,samples_per_pixel\n";
  for (const Row& r : rows)
  {
    out << r.Renderer << "," << r.Dataset << "," << r.Width << "," << r.Height << ","
        << JsonNumber(r.SamplingRate) << "," << r.Classification << ","
        << (r.Ess ? "true" : "false") << "," << JsonNumber(r.MsPerFrame) << ","
        << JsonNumber(r.RMSE) << "," << JsonNumber(r.MaxAbs) << "," << JsonNumber(r.PSNR) << ","
        << JsonNumber(r.SamplesPerPixel) << "\n";
  }
  return static_cast<bool>(out);
}

std::string RowLabel(const Row& r)
{
  if (r.Renderer == "vtk-gpu")
  {
    return "vtk-gpu";
  }
  return "raystage " + r.Classification + (r.Ess ? " +ess" : "");
}

bool WriteMarkdown(const std::string& path, const std::vector<Row>& rows,
  const std::vector<DatasetSummary>& summaries, const Options& options, double seconds)
{
  std::ofstream out(path);
  out << "# raystage-bench results\n\n";
  out << options.Width << "x" << options.Height << " pixels"
      << (options.Quick ? ", --quick" : "") << "; total " << Format("%.0f", seconds)
      << " s. Errors are against the CPU reference on premultiplied linear RGBA in [0,1] over "
         "transparent black, read unquantised from a float framebuffer; RMSE and max abs are "
         "given in units of 1/255. Both renderers end a ray at opacity 1 - 1/255 (the stock "
         "mapper's fixed threshold); no jittering; the stock mapper samples every min spacing / "
         "rate world units (AutoAdjustSampleDistances off). ms/frame: median of the timed "
         "frames (count in the table) after a warm-up, glFinish before reading the clock. "
         "Samples/pixel: volume-texture reads per pixel, averaged over all pixels. For Raystage they "
         "are **counted** by the mapper's statistics pass (vtkRaystageMapper::"
         "GetLastFrameStatistics().TextureSamples, so early termination and skipped space show); "
         "the stock mapper has no counter, so its figure is an **estimate**: the samples a full "
         "ray segment through the box takes, ceil(world length / sample distance), without early "
         "termination. The column *full-ray est.* gives that estimate for both (ceil(voxels * "
         "rate) for Raystage). *taken / in non-empty blocks*: Raystage's ray samples over those "
         "of them that fall in 8^3 blocks that can be visible (1: nothing sampled in empty "
         "space).\n\n";
  for (const DatasetSummary& s : summaries)
  {
    const std::string& name = s.Data.Name;
    out << "## " << name << "\n\n" << s.Data.Description << ". Transfer function: "
        << s.Data.TransferFunction << ". Empty 8^3 blocks under it: "
        << Format("%.1f", 100.0 * s.EmptyBlocks) << "%. Reference: "
        << Format("%g", s.ReferenceSamplesPerVoxel) << " samples per voxel, step halving changes "
        << "it by RMSE " << Format("%.2g", s.ReferenceConvergenceRMSE)
        << (s.ReferenceConverged ? " (converged, < 1e-4)" : " (**not converged**)") << ", "
        << Format("%.1f", s.ReferenceSeconds) << " s (`reference-" << name << ".exr`).\n\n";
    out << "| renderer | classification | ess | rate | ms/frame | frames | RMSE (1/255) | max abs "
           "(1/255) | PSNR (dB) | samples/pixel | full-ray est. | taken / in non-empty blocks |\n";
    out << "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const Row& r : rows)
    {
      if (r.Dataset != name)
      {
        continue;
      }
      out << "| " << r.Renderer << " | " << r.Classification << " | " << (r.Ess ? "on" : "off")
          << " | " << Format("%g", r.SamplingRate) << " | " << Format("%.1f", r.MsPerFrame)
          << " | " << r.Frames << " | " << Format("%.3f", 255.0 * r.RMSE) << " | "
          << Format("%.2f", 255.0 * r.MaxAbs) << " | " << Format("%.2f", r.PSNR) << " | "
          << Format("%.1f", r.SamplesPerPixel) << (r.SamplesMeasured ? "" : " (est.)") << " | "
          << Format("%.1f", r.FullRaySamplesPerPixel) << " | "
          << (r.TakenPerNonEmpty > 0 ? Format("%.3f", r.TakenPerNonEmpty) : std::string("-"))
          << " |\n";
    }
    // Raystage / stock ms at equal rate, per Raystage configuration.
    std::vector<std::string> labels;
    for (const Row& r : rows)
    {
      if (r.Dataset == name && r.Renderer == "raystage" &&
        std::find(labels.begin(), labels.end(), RowLabel(r)) == labels.end())
      {
        labels.push_back(RowLabel(r));
      }
    }
    out << "\nRaystage ms / stock ms at equal rate (below 1: Raystage is faster):\n\n| rate |";
    for (const std::string& l : labels)
    {
      out << " " << l << " |";
    }
    out << "\n|---:|";
    for (std::size_t i = 0; i < labels.size(); ++i)
    {
      out << "---:|";
    }
    out << "\n";
    for (const Row& stockRow : rows)
    {
      if (stockRow.Dataset != name || stockRow.Renderer != "vtk-gpu")
      {
        continue;
      }
      out << "| " << Format("%g", stockRow.SamplingRate) << " |";
      for (const std::string& l : labels)
      {
        std::string cell = " - |";
        for (const Row& r : rows)
        {
          if (r.Dataset == name && r.Renderer == "raystage" && RowLabel(r) == l &&
            r.SamplingRate == stockRow.SamplingRate)
          {
            cell = " " + Format("%.2f", r.MsPerFrame / stockRow.MsPerFrame) + " |";
          }
        }
        out << cell;
      }
      out << "\n";
    }
    out << "\n";
  }
  return static_cast<bool>(out);
}

// RMSE against ms/frame, log-log, one chart per dataset, one line per series
// (renderer and classification, with and without skipping), a mark per rate.
bool WritePlot(const std::string& path, const std::vector<Row>& rows,
  const std::vector<DatasetSummary>& summaries)
{
  if (summaries.empty())
  {
    return false;
  }
  const int count = static_cast<int>(summaries.size());
  const int columns = count > 1 ? 2 : 1;
  const int rowsOfCharts = (count + columns - 1) / columns;
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(560 * columns, 420 * rowsOfCharts);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkChartMatrix> matrix;
  matrix->SetSize(vtkVector2i(columns, rowsOfCharts));
  matrix->SetGutter(vtkVector2f(70.0f, 70.0f));
  matrix->SetBorders(70, 60, 20, 40);
  view->GetScene()->AddItem(matrix);
  const unsigned char colors[][3] = { { 31, 119, 180 }, { 255, 127, 14 }, { 44, 160, 44 },
    { 214, 39, 40 }, { 148, 103, 189 }, { 140, 86, 75 } };
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (int d = 0; d < count; ++d)
  {
    const std::string& name = summaries[d].Data.Name;
    // Top-left first: the matrix counts rows from the bottom.
    auto* chart = vtkChartXY::SafeDownCast(
      matrix->GetChart(vtkVector2i(d % columns, rowsOfCharts - 1 - d / columns)));
    if (!chart)
    {
      continue;
    }
    chart->SetTitle(name);
    chart->SetShowLegend(true);
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("ms per frame");
    chart->GetAxis(vtkAxis::LEFT)->SetTitle("RMSE vs reference");
    chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
    chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
    std::vector<std::string> labels;
    for (const Row& r : rows)
    {
      if (r.Dataset == name && std::find(labels.begin(), labels.end(), RowLabel(r)) == labels.end())
      {
        labels.push_back(RowLabel(r));
      }
    }
    for (std::size_t l = 0; l < labels.size(); ++l)
    {
      auto table = vtkSmartPointer<vtkTable>::New();
      vtkNew<vtkFloatArray> ms, rmse;
      ms->SetName("ms per frame");
      rmse->SetName(labels[l].c_str());
      for (const Row& r : rows)
      {
        if (r.Dataset == name && RowLabel(r) == labels[l] && r.RMSE > 0 && r.MsPerFrame > 0)
        {
          ms->InsertNextValue(static_cast<float>(r.MsPerFrame));
          rmse->InsertNextValue(static_cast<float>(r.RMSE));
        }
      }
      table->AddColumn(ms);
      table->AddColumn(rmse);
      tables.push_back(table);
      vtkPlot* line = chart->AddPlot(vtkChart::LINE);
      line->SetInputData(table, 0, 1);
      const unsigned char* c = colors[l % 6];
      line->SetColor(c[0], c[1], c[2], 255);
      line->SetWidth(2.0f);
      if (auto* points = vtkPlotPoints::SafeDownCast(line))
      {
        points->SetMarkerStyle(vtkPlotPoints::CIRCLE); // one mark per sampling rate
        points->SetMarkerSize(6.0f);
      }
    }
  }
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  WritePNG(grab->GetOutput(), path);
  return vtksys::SystemTools::FileExists(path);
}
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  if (!ParseOptions(argc, argv, options))
  {
    std::fprintf(stderr, "%s", Usage);
    return 2;
  }
  const double start = vtkTimerLog::GetUniversalTime();
  if (!vtksys::SystemTools::MakeDirectory(options.Out))
  {
    std::fprintf(stderr, "raystage-bench: cannot create %s\n", options.Out.c_str());
    return 1;
  }
  const std::vector<double> rates = options.Quick
    ? std::vector<double>{ 0.5, 1.0, 2.0, 4.0 }
    : std::vector<double>{ 0.25, 0.5, 1.0, 2.0, 4.0, 8.0 };
  std::vector<std::string> generated = options.Datasets;
  if (generated.empty() && options.DataFiles.empty())
  {
    generated = options.Quick
      ? std::vector<std::string>{ "ml41", "ml128", "sparse128", "wavelet128" }
      : std::vector<std::string>{ "ml41", "ml256", "sparse256", "wavelet256" };
  }
  std::printf("raystage-bench: %dx%d, rates", options.Width, options.Height);
  for (double r : rates)
  {
    std::printf(" %g", r);
  }
  std::printf("; output %s\n", options.Out.c_str());
  std::fflush(stdout);

  std::vector<Row> rows;
  std::vector<DatasetSummary> summaries;
  int failures = 0;
  auto run = [&](const Dataset& d) {
    DatasetSummary summary;
    const double t0 = vtkTimerLog::GetUniversalTime();
    if (!BenchDataset(d, options, rates, rows, summary))
    {
      ++failures;
    }
    summaries.push_back(summary);
    std::printf("[%s] done in %.0f s\n", d.Name.c_str(), vtkTimerLog::GetUniversalTime() - t0);
    std::fflush(stdout);
  };
  for (const std::string& name : generated)
  {
    Dataset d;
    std::printf("[%s] generating ...\n", name.c_str());
    std::fflush(stdout);
    if (!MakeGeneratedDataset(name, d))
    {
      std::fprintf(stderr, "raystage-bench: unknown dataset %s\n%s", name.c_str(), Usage);
      return 2;
    }
    run(d);
  }
  for (const std::string& file : options.DataFiles)
  {
    Dataset d;
    std::string error;
    if (!ReadDataset(file, d, error))
    {
      std::fprintf(stderr, "raystage-bench: %s: %s\n", file.c_str(), error.c_str());
      ++failures;
      continue;
    }
    run(d);
  }

  const double seconds = vtkTimerLog::GetUniversalTime() - start;
  bool written = WriteJson(options.Out + "/results.json", rows);
  written = WriteCsv(options.Out + "/results.csv", rows) && written;
  written = WriteMarkdown(options.Out + "/results.md", rows, summaries, options, seconds) && written;
  if (!WritePlot(options.Out + "/error_vs_time.png", rows, summaries))
  {
    std::printf("could not write the plot\n");
    written = false;
  }
  std::printf("raystage-bench: %zu rows, %.0f s; wrote %s/results.{json,csv,md}, "
              "error_vs_time.png, reference-*.{exr,png}\n",
    rows.size(), seconds, options.Out.c_str());
  return failures == 0 && written ? 0 : 1;
}
