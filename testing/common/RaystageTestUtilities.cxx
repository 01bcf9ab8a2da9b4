#include "RaystageTestUtilities.h"

#include "AnalyticVolumes.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDataSetReader.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPropCollection.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkRenderWindow.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

namespace raystage_test
{
vtkSmartPointer<vtkImageData> MakeMarschnerLobb(
  int n, int scalarType, double valueScale, double valueShift)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  const double spacing = 2.0 / (n - 1);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(-1, -1, -1);
  image->AllocateScalars(scalarType, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->SetName("MarschnerLobb");
  const bool integral = scalarType != VTK_FLOAT && scalarType != VTK_DOUBLE;
  vtkIdType id = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i, ++id)
      {
        const double v = raystage::MarschnerLobb(-1 + i * spacing, -1 + j * spacing, -1 + k * spacing);
        const double value = v * valueScale + valueShift;
        scalars->SetComponent(id, 0, integral ? std::round(value) : value);
      }
    }
  }
  return image;
}

vtkSmartPointer<vtkImageData> MakeAnalyticVolume(int n, const std::function<double(const double x[3])>& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->SetOrigin(-1, -1, -1);
  const double h = 2.0 / (n - 1);
  image->SetSpacing(h, h, h);
  vtkNew<vtkFloatArray> values;
  values->SetName("values");
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    double x[3];
    image->GetPoint(i, x);
    values->SetValue(i, static_cast<float>(f(x)));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

vtkSmartPointer<vtkVolumeProperty> MakeProperty(double lo, double hi, double unitDistance)
{
  auto at = [&](double f) { return lo + f * (hi - lo); };
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(at(0.0), 0.1, 0.2, 0.8);
  color->AddRGBPoint(at(0.45), 0.2, 0.8, 0.3);
  color->AddRGBPoint(at(0.7), 0.9, 0.8, 0.2);
  color->AddRGBPoint(at(1.0), 0.9, 0.1, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(at(0.0), 0.0);
  opacity->AddPoint(at(0.3), 0.0);
  opacity->AddPoint(at(0.5), 0.3);
  opacity->AddPoint(at(0.75), 0.6);
  opacity->AddPoint(at(1.0), 0.9);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(unitDistance);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

vtkSmartPointer<vtkRenderWindow> MakeWindow(int width, int height, vtkRenderer** renderer)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0.1, 0.1, 0.15);
  window->AddRenderer(ren);
  if (renderer)
  {
    *renderer = ren;
  }
  return window;
}

vtkSmartPointer<vtkVolume> MakeVolume(vtkVolumeMapper* mapper, vtkVolumeProperty* property)
{
  auto volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  return volume;
}

void FrameCamera(vtkRenderer* renderer, double azimuth, double elevation)
{
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(azimuth);
  renderer->GetActiveCamera()->Elevation(elevation);
  renderer->ResetCameraClippingRange();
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

vtkSmartPointer<vtkVolumeMapper> MakeStockMapper(vtkImageData* image, double sampleDistance)
{
  auto stock = vtkSmartPointer<vtkOpenGLGPUVolumeRayCastMapper>::New();
  stock->SetInputData(image);
  stock->SetAutoAdjustSampleDistances(0);
  stock->SetSampleDistance(sampleDistance);
  return stock;
}

ComparedVolumes MakeComparedVolumes(
  vtkImageData* image, vtkVolumeProperty* property, double samplesPerVoxel)
{
  ComparedVolumes volumes;
  volumes.Raystage = vtkSmartPointer<vtkRaystageMapper>::New();
  volumes.Raystage->SetInputData(image);
  volumes.Raystage->SetSamplingRate(samplesPerVoxel);
  const double* spacing = image->GetSpacing();
  const double minSpacing = std::min(spacing[0], std::min(spacing[1], spacing[2]));
  volumes.RaystageVolume = MakeVolume(volumes.Raystage, property);
  volumes.StockVolume = MakeVolume(MakeStockMapper(image, minSpacing / samplesPerVoxel), property);
  return volumes;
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

vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

double RMSE255(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* pa = a->GetPointData()->GetScalars();
  vtkDataArray* pb = b->GetPointData()->GetScalars();
  if (!pa || !pb || pa->GetNumberOfValues() != pb->GetNumberOfValues())
  {
    return 1e9;
  }
  double sum = 0.0;
  const vtkIdType n = pa->GetNumberOfValues();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double d = pa->GetVariantValue(i).ToDouble() - pb->GetVariantValue(i).ToDouble();
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

void CenterPixel(vtkImageData* image, double rgb[3])
{
  int dims[3];
  image->GetDimensions(dims);
  const vtkIdType id = (dims[1] / 2) * dims[0] + dims[0] / 2;
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = image->GetPointData()->GetScalars()->GetComponent(id, c);
  }
}

double MeanDifferenceFrom(vtkImageData* image, const double rgb[3])
{
  vtkDataArray* p = image->GetPointData()->GetScalars();
  double sum = 0.0;
  for (vtkIdType t = 0; t < p->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      sum += std::abs(p->GetComponent(t, c) - 255.0 * rgb[c]);
    }
  }
  return sum / (3.0 * static_cast<double>(p->GetNumberOfTuples()));
}

double MillisecondsPerFrame(vtkRenderWindow* window, int frames, bool warmUp)
{
  if (warmUp)
  {
    window->Render();
    window->WaitForCompletion();
  }
  std::vector<double> times;
  for (int i = 0; i < frames; ++i)
  {
    const double start = vtkTimerLog::GetUniversalTime();
    window->Render();
    window->WaitForCompletion();
    times.push_back(1000.0 * (vtkTimerLog::GetUniversalTime() - start));
  }
  std::sort(times.begin(), times.end());
  const std::size_t m = times.size() / 2;
  return times.size() % 2 ? times[m] : 0.5 * (times[m - 1] + times[m]);
}

void WritePNG(vtkImageData* image, const std::string& path)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
}

std::string SharedDataDirectory()
{
  const std::string dir = std::string(RAYSTAGE_SOURCE_DIR) + "/../shared/data";
  return vtksys::SystemTools::FileIsDirectory(dir) ? dir : std::string();
}
ErrorWatcher::ErrorWatcher()
{
  this->Callback->SetCallback(&ErrorWatcher::OnError);
  this->Callback->SetClientData(this);
}

ErrorWatcher::~ErrorWatcher() = default;

void ErrorWatcher::Watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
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
  ++self->Count;
  self->Last = callData ? static_cast<const char*>(callData) : "";
  self->All += self->Last;
}

vtkVolume* SceneVolume(vtkRenderWindow* window)
{
  vtkRenderer* renderer = window->GetRenderers()->GetFirstRenderer();
  return vtkVolume::SafeDownCast(renderer->GetViewProps()->GetLastProp());
}

std::vector<SharedVolume> LoadSharedVolumes(const std::string& directory)
{
  std::vector<SharedVolume> volumes;
  for (const char* file :
    { "neghip.vti", "bolt.vti", "ironProt.vtk", "HeadMRVolume.mhd", "hydrogen.vti" })
  {
    const std::string path = directory + "/" + file;
    if (!vtksys::SystemTools::FileExists(path))
    {
      std::printf("%s: absent, skipped\n", file);
      continue;
    }
    auto image = ReadVolume(path);
    double range[2];
    image->GetPointData()->GetScalars()->GetRange(range);
    const double* spacing = image->GetSpacing();
    const double minSpacing = std::min(spacing[0], std::min(spacing[1], spacing[2]));
    volumes.push_back({ file, image, MakeProperty(range[0], range[1], 2.0 * minSpacing) });
  }
  return volumes;
}

vtkSmartPointer<vtkImageData> ReadVolume(const std::string& path)
{
  const std::string ext = vtksys::SystemTools::GetFilenameLastExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (ext == ".vti")
  {
    auto xml = vtkSmartPointer<vtkXMLImageDataReader>::New();
    xml->SetFileName(path.c_str());
    reader = xml;
  }
  else if (ext == ".mhd")
  {
    auto meta = vtkSmartPointer<vtkMetaImageReader>::New();
    meta->SetFileName(path.c_str());
    reader = meta;
  }
  else
  {
    auto legacy = vtkSmartPointer<vtkDataSetReader>::New();
    legacy->SetFileName(path.c_str());
    reader = legacy;
  }
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  if (auto* read = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0)))
  {
    image->ShallowCopy(read);
  }
  return image;
}

std::string ReadTestShader(const std::string& name)
{
  std::ifstream file(std::string(RAYSTAGE_SOURCE_DIR) + "/testing/glsl/" + name);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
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
} // namespace raystage_test
