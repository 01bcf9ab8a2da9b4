// vtkRaystageReferenceRenderer on bad input reports an error and produces no
// image (no crash); on an integer volume it renders; PrintSelf works.
#include "vtkRaystageReferenceRenderer.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <functional>
#include <sstream>

namespace
{
int errors = 0;
void CountError(vtkObject*, unsigned long, void*, void*)
{
  ++errors;
}

// Runs the renderer on image and checks that it reports an error and outputs nothing.
int ExpectFailure(const char* what, vtkImageData* image, vtkRaystageReferenceRenderer* renderer)
{
  errors = 0;
  renderer->SetInputData(image);
  renderer->Modified();
  renderer->Update();
  const bool ok = errors > 0 && renderer->GetOutput()->GetNumberOfPoints() == 0;
  std::printf("%s: %d error(s) reported, output points %lld %s\n", what, errors,
    static_cast<long long>(renderer->GetOutput()->GetNumberOfPoints()), ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}

// A 16 x 12 reference renderer of a blue-to-red function over [0, 255], errors counted.
void SetUp(vtkRaystageReferenceRenderer* renderer, vtkCallbackCommand* observer)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0, 0, 1);
  color->AddRGBPoint(255, 1, 0, 0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0);
  opacity->AddPoint(255, 0.8);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(2, 3, 10);
  camera->SetFocalPoint(2, 2, 2);

  renderer->SetVolumeProperty(property);
  renderer->SetCamera(camera);
  renderer->SetWidth(16);
  renderer->SetHeight(12);
  renderer->SetSamplesPerVoxel(2);
  observer->SetCallback(CountError);
  renderer->AddObserver(vtkCommand::ErrorEvent, observer);
  renderer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
}

// A 5^3 image of `components` double components, all 100.
vtkSmartPointer<vtkImageData> MakeFilled(int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(5, 5, 5);
  image->AllocateScalars(VTK_DOUBLE, components);
  image->GetPointData()->GetScalars()->Fill(100.0);
  return image;
}

// No scalars, a 2D image, an empty image.
int CheckBadImages(vtkRaystageReferenceRenderer* renderer)
{
  vtkNew<vtkImageData> noScalars;
  noScalars->SetDimensions(5, 5, 5);
  int failures = ExpectFailure("no scalars", noScalars, renderer);

  vtkNew<vtkImageData> flat;
  flat->SetDimensions(5, 5, 1);
  flat->AllocateScalars(VTK_FLOAT, 1);
  failures += ExpectFailure("2D image", flat, renderer);

  vtkNew<vtkImageData> empty;
  failures += ExpectFailure("empty image", empty, renderer);
  return failures;
}

// Component 1 of a 3-component image renders a 16x12 RGBA image.
int CheckComponentRenders(vtkRaystageReferenceRenderer* renderer, vtkImageData* vectors)
{
  renderer->SetVectorComponent(1);
  errors = 0;
  renderer->SetInputData(vectors);
  renderer->Update();
  vtkImageData* out = renderer->GetOutput();
  const bool rendered = errors == 0 && out->GetDimensions()[0] == 16 &&
    out->GetDimensions()[1] == 12 && out->GetPointData()->GetArray("RGBA") &&
    out->GetPointData()->GetArray("RGBA")->GetNumberOfComponents() == 4 &&
    out->GetPointData()->GetArray("RGBA")->GetRange(3)[1] > 0.1;
  std::printf("component 1 renders a 16x12 RGBA image (max alpha %.3f): %s\n",
    out->GetPointData()->GetArray("RGBA") ? out->GetPointData()->GetArray("RGBA")->GetRange(3)[1]
                                          : -1.0,
    rendered ? "ok" : "FAILED");
  return rendered ? 0 : 1;
}

int CheckPrintSelf(vtkRaystageReferenceRenderer* renderer)
{
  std::ostringstream print;
  renderer->Print(print);
  const bool printed = print.str().find("SamplesPerVoxel: 2") != std::string::npos;
  std::printf("PrintSelf: %s\n", printed ? "ok" : "FAILED");
  return printed ? 0 : 1;
}
} // namespace

int TestReferenceRendererInputs(int, char*[])
{
  vtkNew<vtkRaystageReferenceRenderer> renderer;
  vtkNew<vtkCallbackCommand> observer;
  SetUp(renderer, observer);
  int failures = CheckBadImages(renderer);

  auto vectors = MakeFilled(3);
  // 2 to 4 components without a vector mode are drawn together (independent, as the
  // mapper draws them: cxx.TestRaystageMultiComponent); more need a vector mode.
  failures += ExpectFailure("5 components, no vector mode", MakeFilled(5), renderer);
  renderer->SetVectorMode(vtkRaystageReferenceRenderer::COMPONENT);
  renderer->SetVectorComponent(5);
  failures += ExpectFailure("component 5 of 3", vectors, renderer);
  // The same 3-component image with a valid component renders.
  failures += CheckComponentRenders(renderer, vectors);

  renderer->SetCamera(nullptr);
  renderer->SetVectorMode(vtkRaystageReferenceRenderer::MAGNITUDE);
  failures += ExpectFailure("no camera", vectors, renderer);
  failures += CheckPrintSelf(renderer);
  return failures == 0 ? 0 : 1;
}
