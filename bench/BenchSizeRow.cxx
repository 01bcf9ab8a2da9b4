// The child process of a size row (BenchSizes.h): one dataset, one mapper,
// memory from /proc/self/status, the first image and a few timed frames.
#include "BenchDatasets.h"
#include "BenchSizes.h"

#include "RaystageCapture.h"
#include "RaystageFloatFramebuffer.h"
#include "RaystageScene.h"

#include "ExrImageIO.h"
#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkStringOutputWindow.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace raystage_bench
{
namespace
{
namespace toolkit = raystage_toolkit;

// VmRSS and VmHWM of this process, in MiB (-1 when /proc/self/status cannot be read).
void ReadMemory(double& rssMiB, double& peakMiB)
{
  rssMiB = peakMiB = -1.0;
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    std::istringstream fields(line);
    std::string key;
    double kiB = 0.0;
    fields >> key >> kiB;
    if (key == "VmRSS:")
    {
      rssMiB = kiB / 1024.0;
    }
    else if (key == "VmHWM:")
    {
      peakMiB = kiB / 1024.0;
    }
  }
}

double RssMiB()
{
  double rss, peak;
  ReadMemory(rss, peak);
  return rss;
}

// What the child has: its dataset, window and messages.
struct Child
{
  Dataset Data;
  const Options& Opts;
  SizeRow& Row;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkRenderer* Renderer = nullptr;
  vtkSmartPointer<vtkStringOutputWindow> Messages;
};

// The first ERROR that VTK reported since the child started ("" if none), on one line.
std::string FirstError(const Child& child)
{
  const std::string text = child.Messages->GetOutput();
  const std::size_t at = text.find("ERROR");
  if (at == std::string::npos)
  {
    return {};
  }
  std::string message = text.substr(at, text.find("\n\n", at) - at);
  const std::size_t body = message.find("): ");
  message = body == std::string::npos ? message : message.substr(body + 3);
  std::replace(message.begin(), message.end(), '\n', ' ');
  return message;
}

// The mapper of the row at one sample per voxel, no jittering, rays ended at 1 - 1/255.
vtkSmartPointer<vtkVolumeMapper> MakeMapper(const std::string& name, vtkImageData* image)
{
  if (name == "vtk-gpu")
  {
    auto stock = toolkit::MakeStockMapper(image, toolkit::MinimumSpacing(image));
    stock->SetLockSampleDistanceToInputSpacing(0);
    stock->SetUseJittering(0);
    return stock;
  }
  auto raystage = vtkSmartPointer<vtkRaystageMapper>::New();
  raystage->SetInputData(image);
  raystage->SetSamplingRate(1.0);
  raystage->SetEarlyRayTermination(1.0 - 1.0 / 255.0);
  raystage->SetJittering(false);
  return raystage;
}

// Bytes of the volume's 3D texture: Raystage's statistics once they report it, else estimates.
void SetTextureBytes(Child& child, vtkVolumeMapper* mapper)
{
  vtkDataArray* scalars = child.Data.Image->GetPointData()->GetScalars();
  const double voxels = static_cast<double>(scalars->GetNumberOfTuples());
  if (auto* raystage = vtkRaystageMapper::SafeDownCast(mapper))
  {
    // What the mapper holds (bricks left out when empty are not counted).
    child.Row.TextureBytes =
      static_cast<double>(raystage->GetLastFrameStatistics().ResidentTextureBytes);
    child.Row.TextureNote = "";
    return;
  }
  child.Row.TextureBytes = scalars->GetDataTypeSize() * voxels;
  child.Row.TextureNote = "est.";
}

// Times a few frames after the first image: about 4 s of them, 2 to 10.
void TimeFrames(Child& child)
{
  const double probe = toolkit::SecondsToRender(child.Window);
  child.Row.Frames = std::max(2, std::min(10, static_cast<int>(4.0 / std::max(probe, 1e-4))));
  child.Row.MsPerFrame = toolkit::MillisecondsPerFrame(child.Window, child.Row.Frames, false);
}

// Writes the float image of the last frame to the row's EXR; false (and the row's message) if not.
bool WriteImage(Child& child, const raystage::FloatImage& image)
{
  std::string error;
  if (toolkit::CountNonFinite(image) > 0)
  {
    error = "non-finite values in the image";
  }
  else if (raystage::WriteExr(child.Opts.ChildImage, image, &error))
  {
    // Beside it, for looking at: the image over black as 8-bit PNG.
    const std::string& exr = child.Opts.ChildImage;
    toolkit::WritePNG(vtkRaystageReferenceUtilities::ToImageDataRGB8(
                        raystage::ToRGB8(image), image.Width, image.Height),
      exr.substr(0, exr.size() - 4) + ".png");
    return true;
  }
  child.Row.Status = "error";
  child.Row.Message = error;
  return false;
}

// Raystage or the stock mapper: created, the first image, memory, a few frames, the image.
void MeasureMapper(Child& child)
{
  const double before = RssMiB();
  const double start = vtkTimerLog::GetUniversalTime();
  vtkSmartPointer<vtkVolumeMapper> mapper = MakeMapper(child.Opts.ChildMapper, child.Data.Image);
  auto volume = toolkit::MakeVolume(mapper, child.Data.Property);
  child.Renderer->AddVolume(volume);
  toolkit::FrameCamera(child.Renderer, child.Data.Azimuth, child.Data.Elevation);
  child.Window->Render();
  child.Window->WaitForCompletion();
  child.Row.FirstImageSeconds = vtkTimerLog::GetUniversalTime() - start;
  child.Row.GrowthMiB = RssMiB() - before;
  std::string error = FirstError(child);
  if (error.empty())
  {
    TimeFrames(child);
    error = FirstError(child);
  }
  raystage::FloatImage image;
  if (error.empty() && !toolkit::ReadFloatFramebuffer(child.Renderer, image))
  {
    error = "could not read the float framebuffer";
  }
  if (!error.empty())
  {
    child.Row.Status = "error";
    child.Row.Message = "not drawn: " + error;
    return;
  }
  SetTextureBytes(child, mapper); // drawn: the texture is resident
  if (WriteImage(child, image))
  {
    child.Row.Status = "ok";
  }
}

// The CPU reference at a fixed 4 samples per voxel, for the camera the mappers' children frame.
void MeasureReference(Child& child)
{
  const double before = RssMiB();
  vtkSmartPointer<vtkVolumeMapper> mapper = MakeMapper("raystage", child.Data.Image);
  auto volume = toolkit::MakeVolume(mapper, child.Data.Property);
  child.Renderer->AddVolume(volume);
  toolkit::FrameCamera(child.Renderer, child.Data.Azimuth, child.Data.Elevation);
  const double start = vtkTimerLog::GetUniversalTime();
  vtkNew<vtkRaystageReferenceRenderer> reference;
  reference->SetInputData(child.Data.Image);
  reference->SetVolume(volume);
  reference->SetCamera(child.Renderer->GetActiveCamera());
  reference->SetWidth(child.Opts.Width);
  reference->SetHeight(child.Opts.Height);
  reference->SetSamplesPerVoxel(ReferenceSamplesPerVoxel);
  reference->AutomaticConvergenceOff();
  reference->Update();
  child.Row.FirstImageSeconds = vtkTimerLog::GetUniversalTime() - start;
  child.Row.GrowthMiB = RssMiB() - before;
  raystage::FloatImage image;
  if (!vtkRaystageReferenceUtilities::ToFloatImage(reference->GetOutput(), image))
  {
    child.Row.Status = "error";
    child.Row.Message = "the reference renderer produced no image: " + FirstError(child);
    return;
  }
  if (WriteImage(child, image))
  {
    child.Row.Status = "ok";
  }
}

// The dataset and a window whose context exists before any mapper; false (row set) if not.
bool SetUpChild(Child& child)
{
  const double start = vtkTimerLog::GetUniversalTime();
  std::string error;
  // Both cores for making the data only; the mappers then run on VTK's default backend.
  const std::string backend = vtkSMPTools::GetBackend();
  vtkSMPTools::SetBackend("STDThread");
  const bool made =
    MakeBenchDataset(child.Row.Dataset, child.Opts.TransferFunctionFile, child.Data, error);
  vtkSMPTools::SetBackend(backend.c_str());
  if (!made)
  {
    child.Row.Status = "error";
    child.Row.Message = error;
    return false;
  }
  child.Row.TransferFunction = child.Data.TransferFunction;
  std::replace(child.Row.TransferFunction.begin(), child.Row.TransferFunction.end(), '|', '/');
  std::printf("[%s] %s: generated in %.1f s (%.0f MiB resident)\n", child.Row.Dataset.c_str(),
    child.Row.Mapper.c_str(), vtkTimerLog::GetUniversalTime() - start, RssMiB());
  std::fflush(stdout);
  child.Window = toolkit::MakeWindow(child.Opts.Width, child.Opts.Height, &child.Renderer);
  child.Window->SetWindowName("raystage-bench size row");
  toolkit::UseFloatFramebuffer(child.Renderer);
  child.Window->Render(); // the OpenGL context and the float target, counted before the mapper
  child.Window->WaitForCompletion();
  return true;
}
} // namespace

int RunSizeRowChild(const Options& options)
{
  SizeRow row;
  row.Dataset = options.ChildDataset;
  row.Mapper = options.ChildMapper;
  row.Image = options.ChildImage;
  auto messages = vtkSmartPointer<vtkStringOutputWindow>::New();
  vtkOutputWindow::SetInstance(messages);
  Child child{ Dataset(), options, row, nullptr, nullptr, messages };
  if (row.Mapper != "reference" && row.Mapper != "raystage" && row.Mapper != "vtk-gpu")
  {
    row.Status = "error";
    row.Message = "unknown mapper " + row.Mapper;
  }
  else if (SetUpChild(child))
  {
    row.Mapper == "reference" ? MeasureReference(child) : MeasureMapper(child);
  }
  double rss = 0.0;
  ReadMemory(rss, row.PeakMiB);
  std::fprintf(stderr, "%s", messages->GetOutput().c_str());
  std::fflush(stderr);
  std::printf("%s\n", SizeRowLine(row).c_str());
  std::fflush(stdout);
  vtkOutputWindow::SetInstance(nullptr);
  return row.Status == "ok" ? 0 : 1;
}
} // namespace raystage_bench
