// A VTK application with no Raystage code linked: what vtkGPUVolumeRayCastMapper::New()
// and vtkSmartVolumeMapper's GPU path make (VTK's object factories decide), and the image
// of each against VTK's stock mapper created by name (vtkOpenGLGPUVolumeRayCastMapper).
//
//   RaystageFactoryProbe <expected class of vtkGPUVolumeRayCastMapper::New()>
//
// ctest runs it with VTK_AUTOLOAD_PATH=<build>/lib/raystage-factory, expecting
// vtkRaystageMapper, and without it, expecting vtkOpenGLGPUVolumeRayCastMapper. The images
// must agree within RMSE 2/255 in both cases.
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
// vtkSmartVolumeMapper keeps its GPU mapper to itself: this shows it.
class SmartMapperProbe : public vtkSmartVolumeMapper
{
public:
  static SmartMapperProbe* New();
  vtkTypeMacro(SmartMapperProbe, vtkSmartVolumeMapper);
  vtkGPUVolumeRayCastMapper* GetGPU() { return this->GPUMapper; }
};
vtkStandardNewMacro(SmartMapperProbe);

vtkSmartPointer<vtkVolumeProperty> MakeProperty()
{
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(40.0, 0.1, 0.2, 0.9);
  colour->AddRGBPoint(160.0, 0.9, 0.9, 0.3);
  colour->AddRGBPoint(280.0, 0.9, 0.1, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(40.0, 0.0);
  opacity->AddPoint(280.0, 0.6);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(2.0);
  property->SetInterpolationTypeToLinear();
  return property;
}

// The window's RGB after rendering `mapper` alone.
vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window, vtkRenderer* renderer,
  vtkVolumeMapper* mapper, vtkVolumeProperty* property)
{
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.0, 1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCamera();
  camera->Azimuth(30.0);
  camera->Elevation(20.0);
  renderer->ResetCameraClippingRange();
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  renderer->RemoveAllViewProps();
  return image;
}

double RMSE255(vtkImageData* a, vtkImageData* b)
{
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!pa || !pb || pa->GetNumberOfValues() != pb->GetNumberOfValues())
  {
    return 1e9;
  }
  double sum = 0.0;
  for (vtkIdType i = 0; i < pa->GetNumberOfValues(); ++i)
  {
    const double d = double(pa->GetValue(i)) - double(pb->GetValue(i));
    sum += d * d;
  }
  return std::sqrt(sum / std::max<vtkIdType>(pa->GetNumberOfValues(), 1));
}

double Content255(vtkImageData* image)
{
  vtkNew<vtkImageData> black;
  black->DeepCopy(image);
  black->GetPointData()->GetScalars()->Fill(0);
  return RMSE255(image, black);
}

// The mappers' class names, where `expected` is not what New() made.
int CheckClasses(const char* expected, vtkGPUVolumeRayCastMapper* made, SmartMapperProbe* smart)
{
  const std::string smartGPU = smart->GetGPU() ? smart->GetGPU()->GetClassName() : "(none)";
  std::printf("vtkGPUVolumeRayCastMapper::New(): %s; vtkSmartVolumeMapper's GPU mapper: %s "
              "(expected %s)\n",
    made->GetClassName(), smartGPU.c_str(), expected);
  return std::strcmp(made->GetClassName(), expected) == 0 && smartGPU == expected ? 0 : 1;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::printf("usage: RaystageFactoryProbe <expected class name>\n");
    return 2;
  }
  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(-24, 24, -24, 24, -24, 24);
  source->Update();
  vtkImageData* image = source->GetOutput();
  auto property = MakeProperty();

  auto made = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::Take(vtkGPUVolumeRayCastMapper::New());
  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> stock;
  for (vtkGPUVolumeRayCastMapper* mapper : { made.Get(), static_cast<vtkGPUVolumeRayCastMapper*>(stock) })
  {
    mapper->SetInputData(image);
    mapper->SetAutoAdjustSampleDistances(0);
    mapper->SetSampleDistance(0.5f);
  }
  vtkNew<SmartMapperProbe> smart;
  smart->SetInputData(image);
  smart->SetRequestedRenderModeToGPU();

  vtkNew<vtkRenderWindow> window;
  window->SetSize(200, 200);
  if (argc > 2)
  {
    window->SetMultiSamples(std::atoi(argv[2]));
  }
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  auto stockImage = Capture(window, renderer, stock, property);
  auto madeImage = Capture(window, renderer, made, property);
  auto smartImage = Capture(window, renderer, smart, property);
  // The smart mapper's still render: sample distance locked to the input spacing.
  stock->SetLockSampleDistanceToInputSpacing(1);
  auto lockedImage = Capture(window, renderer, stock, property);

  int failures = CheckClasses(argv[1], made, smart);
  const double madeRMSE = RMSE255(madeImage, stockImage);
  const double smartRMSE = RMSE255(smartImage, lockedImage);
  const double content = Content255(stockImage);
  std::printf("New()'s mapper vs stock: RMSE %.3f/255; vtkSmartVolumeMapper vs stock (locked "
              "sample distance): RMSE %.3f/255; stock image content %.1f/255\n",
    madeRMSE, smartRMSE, content);
  failures += madeRMSE < 2.0 && smartRMSE < 2.0 && content > 5.0 ? 0 : 1;
  std::printf("%s\n", failures ? "FAILED" : "PASSED");
  return failures ? 1 : 0;
}
