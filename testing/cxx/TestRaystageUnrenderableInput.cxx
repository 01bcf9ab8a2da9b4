// Input with nothing numeric to render (issue 21): a vtkStringArray as the only
// point array, and 0 x 0 x 0 images (SetDimensions(0, 0, 0); an empty extent
// with an allocated array). Each must give exactly one clear Raystage error
// through VTK's error output (raystage_test::ErrorWatcher on the mapper), the
// error naming what is wrong, draw nothing and not crash; rendering again
// repeats no message. Each case is rendered in a fresh scene with the camera
// aimed at the origin and with the camera reset on the input's bounds (which
// are not valid for an empty image), the image given as data and through a
// pipeline connection. Prints every message.
#include "RaystageTestUtilities.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTrivialProducer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <functional>
#include <string>

namespace
{
const double Background[3] = { 0.1, 0.1, 0.15 };

struct Case
{
  const char* Name;
  std::function<vtkSmartPointer<vtkImageData>()> Make;
  const char* Words; // the error must hold these
};

vtkSmartPointer<vtkImageData> StringArrayOnly()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(17, 17, 17);
  vtkNew<vtkStringArray> names;
  names->SetName("names");
  names->SetNumberOfValues(image->GetNumberOfPoints());
  image->GetPointData()->AddArray(names);
  return image;
}

vtkSmartPointer<vtkImageData> ZeroDimensions()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(0, 0, 0);
  return image;
}

vtkSmartPointer<vtkImageData> EmptyExtentWithArray()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(0, -1, 0, -1, 0, -1);
  image->AllocateScalars(VTK_FLOAT, 1);
  image->GetPointData()->GetScalars()->SetName("values");
  return image;
}

// Renders the case twice in a fresh scene; 0 when it said one clear error and drew nothing.
int RenderCase(const Case& c, bool resetCamera, bool pipeline)
{
  vtkRenderer* renderer = nullptr;
  auto window = raystage_test::MakeWindow(120, 120, &renderer);
  vtkNew<vtkRaystageMapper> mapper;
  raystage_test::ErrorWatcher errors; // errors and warnings alike
  errors.Watch(mapper);
  errors.WatchWarnings(mapper);
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(c.Make());
  pipeline ? mapper->SetInputConnection(producer->GetOutputPort())
           : mapper->SetInputData(vtkImageData::SafeDownCast(producer->GetOutputDataObject(0)));
  auto volume = raystage_test::MakeVolume(mapper, raystage_test::MakeProperty(0.0, 1.0, 0.1));
  renderer->AddVolume(volume);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 5);
  camera->SetFocalPoint(0, 0, 0);
  resetCamera ? renderer->ResetCamera() : renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
  auto first = raystage_test::Capture(window);
  auto second = raystage_test::Capture(window);
  const int count = errors.Count;
  const std::string message = errors.All;
  const bool blank = raystage_test::MeanDifferenceFrom(first, Background) < 0.5 &&
    raystage_test::MeanDifferenceFrom(second, Background) < 0.5;
  std::printf("%s (%s, %s): %d message(s), %s; \"%s\"\n", c.Name,
    resetCamera ? "camera reset" : "camera at the origin", pipeline ? "pipeline" : "data", count,
    blank ? "nothing drawn" : "DREW SOMETHING", message.c_str());
  if (count != 1 || message.find("Raystage") == std::string::npos ||
    message.find(c.Words) == std::string::npos || !blank)
  {
    std::printf("FAILED: %s must give one Raystage error holding \"%s\" and draw nothing\n",
      c.Name, c.Words);
    return 1;
  }
  return 0;
}
} // namespace

int TestRaystageUnrenderableInput(int, char*[])
{
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever(); // errors are expected here
  const Case cases[] = {
    { "a vtkStringArray as the only point array", StringArrayOnly, "'names' (vtkStringArray)" },
    { "SetDimensions(0, 0, 0)", ZeroDimensions, "0 x 0 x 0" },
    { "an empty extent with an array", EmptyExtentWithArray, "0 x 0 x 0" },
  };
  int failures = 0;
  for (const Case& c : cases)
  {
    for (bool pipeline : { false, true })
    {
      failures += RenderCase(c, false, pipeline);
      failures += RenderCase(c, true, pipeline);
    }
  }
  return failures == 0 ? 0 : 1;
}
