#include "RaystageTestUtilities.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPropCollection.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"
#include "vtksys/SystemTools.hxx"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace raystage_test
{
ErrorWatcher::ErrorWatcher()
{
  this->Callback->SetCallback(&ErrorWatcher::OnError);
  this->Callback->SetClientData(this);
}

ErrorWatcher::ErrorWatcher(vtkObject* object)
  : ErrorWatcher()
{
  this->Watch(object);
}

// The watched objects keep the callback after the watcher is gone: it must not
// count into a dead watcher (a later one at the same address would count twice).
ErrorWatcher::~ErrorWatcher()
{
  this->Callback->SetClientData(nullptr);
}

void ErrorWatcher::Watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
}

void ErrorWatcher::WatchWarnings(vtkObject* object)
{
  object->AddObserver(vtkCommand::WarningEvent, this->Callback);
}

void ErrorWatcher::Reset()
{
  this->Count = 0;
  this->Last.clear();
  this->All.clear();
}

void ErrorWatcher::OnError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* self = static_cast<ErrorWatcher*>(clientData);
  if (!self)
  {
    return;
  }
  ++self->Count;
  self->Last = callData ? static_cast<const char*>(callData) : "";
  self->All += self->Last;
}

vtkVolume* SceneVolume(vtkRenderWindow* window)
{
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  return vtkVolume::SafeDownCast(renderer->GetViewProps()->GetLastProp());
}

void PlaceCameraInside(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.2, -0.3, 0.6);
  camera->SetFocalPoint(0.0, 0.2, -1.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(60);
  camera->SetClippingRange(0.01, 10.0);
}

vtkSmartPointer<vtkRenderWindow> RenderVolumeScene(
  vtkVolumeMapper* mapper, vtkImageData* image, int size, double azimuth, double elevation)
{
  mapper->SetInputData(image);
  vtkRenderer* renderer;
  auto window = MakeWindow(size, size, &renderer);
  renderer->AddVolume(MakeVolume(mapper, MakeProperty(0.0, 1.0, 0.1)));
  FrameCamera(renderer, azimuth, elevation);
  window->Render();
  return window;
}

double CompareWithBaseline(vtkImageData* capture, const std::string& name)
{
  WritePNG(capture, name + ".png");
  const std::string path = std::string(RAYSTAGE_SOURCE_DIR) + "/testing/baselines/" + name + ".png";
  if (!vtksys::SystemTools::FileExists(path))
  {
    return -1.0;
  }
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* baseline = reader->GetOutput();
  int a[3], b[3];
  capture->GetDimensions(a);
  baseline->GetDimensions(b);
  if (a[0] != b[0] || a[1] != b[1] ||
    baseline->GetNumberOfScalarComponents() != capture->GetNumberOfScalarComponents())
  {
    return -1.0;
  }
  return RMSE255(capture, baseline);
}

std::vector<SharedVolume> LoadSharedVolumes(const std::string& directory)
{
  std::vector<SharedVolume> volumes;
  for (const char* file :
    { "neghip.vti", "bolt.vti", "ironProt.vtk", "HeadMRVolume.mhd", "hydrogen.vti" })
  {
    std::string error;
    auto image = ReadVolume(directory + "/" + file, &error);
    if (!image)
    {
      std::printf("%s: %s, skipped\n", file, error == "no such file" ? "absent" : error.c_str());
      continue;
    }
    double range[2];
    image->GetPointData()->GetScalars()->GetRange(range);
    volumes.push_back({ file, image, MakeProperty(range[0], range[1], 2.0 * MinimumSpacing(image)) });
  }
  return volumes;
}

std::string ReadTestShader(const std::string& name)
{
  std::ifstream file(std::string(RAYSTAGE_SOURCE_DIR) + "/testing/glsl/" + name);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

RaystageVolume MakeMarschnerLobbVolume(int n, double unitDistance)
{
  RaystageVolume v;
  v.Image = MakeMarschnerLobb(n);
  v.Property = MakeProperty(0.0, 1.0, unitDistance);
  v.Mapper = vtkSmartPointer<vtkRaystageMapper>::New();
  v.Mapper->SetInputData(v.Image);
  v.Volume = MakeVolume(v.Mapper, v.Property);
  return v;
}

vtkSmartPointer<vtkRenderWindow> MakeFloatScene(vtkVolume* volume, int width, int height,
  double azimuth, double elevation, vtkRenderer** renderer)
{
  auto window = MakeWindow(width, height, renderer);
  UseFloatFramebuffer(*renderer);
  (*renderer)->AddVolume(volume);
  FrameCamera(*renderer, azimuth, elevation);
  return window;
}

vtkSmartPointer<vtkImageData> CaptureAlone(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkVolume* volume)
{
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);
  FrameCameraFromFront(renderer, 30, 20);
  return Capture(window);
}

SkippingOffAndOn CaptureSkippingOffAndOn(vtkRenderWindow* window, vtkRaystageMapper* mapper)
{
  SkippingOffAndOn frames;
  mapper->EmptySpaceSkippingOff();
  frames.Off = Capture(window);
  frames.StatisticsOff = mapper->GetLastFrameStatistics();
  mapper->EmptySpaceSkippingOn();
  frames.On = Capture(window);
  frames.StatisticsOn = mapper->GetLastFrameStatistics();
  return frames;
}

WatchedScene::WatchedScene(int n, int size)
  : Errors(this->Mapper)
{
  this->Window = RenderVolumeScene(this->Mapper, MakeMarschnerLobb(n), size, 30, 20);
}

InputScene::InputScene()
{
  this->Window = MakeWindow(200, 200, &this->Renderer);
}

vtkSmartPointer<vtkImageData> InputScene::Render(vtkImageData* image, double lo, double hi)
{
  this->Mapper->SetInputData(image);
  this->Volume = MakeVolume(this->Mapper, MakeProperty(lo, hi, 0.1));
  this->Renderer->RemoveAllViewProps();
  this->Renderer->AddVolume(this->Volume);
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 5);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->Azimuth(25);
  camera->Elevation(15);
  this->Renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
  return Capture(this->Window);
}

vtkSmartPointer<vtkFloatArray> MakeConstantArray(
  const char* name, int components, vtkIdType tuples, float value)
{
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetName(name);
  values->SetNumberOfComponents(components);
  values->SetNumberOfTuples(tuples);
  values->FillValue(value);
  return values;
}

vtkSmartPointer<vtkActor> MakeSphereActor(
  double x, double y, double z, double radius, int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(x, y, z);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}
} // namespace raystage_test
