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
} // namespace

int TestReferenceRendererInputs(int, char*[])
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

  vtkNew<vtkRaystageReferenceRenderer> renderer;
  renderer->SetVolumeProperty(property);
  renderer->SetCamera(camera);
  renderer->SetWidth(16);
  renderer->SetHeight(12);
  renderer->SetSamplesPerVoxel(2);
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(CountError);
  renderer->AddObserver(vtkCommand::ErrorEvent, observer);
  renderer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);

  int failures = 0;
  vtkNew<vtkImageData> noScalars;
  noScalars->SetDimensions(5, 5, 5);
  failures += ExpectFailure("no scalars", noScalars, renderer);

  vtkNew<vtkImageData> flat;
  flat->SetDimensions(5, 5, 1);
  flat->AllocateScalars(VTK_FLOAT, 1);
  failures += ExpectFailure("2D image", flat, renderer);

  vtkNew<vtkImageData> empty;
  failures += ExpectFailure("empty image", empty, renderer);

  vtkNew<vtkImageData> vectors;
  vectors->SetDimensions(5, 5, 5);
  vectors->AllocateScalars(VTK_DOUBLE, 3);
  vectors->GetPointData()->GetScalars()->Fill(100.0);
  // 2 to 4 components without a vector mode are drawn together (independent, as the
  // mapper draws them: cxx.TestRaystageMultiComponent); more need a vector mode.
  vtkNew<vtkImageData> five;
  five->SetDimensions(5, 5, 5);
  five->AllocateScalars(VTK_DOUBLE, 5);
  five->GetPointData()->GetScalars()->Fill(100.0);
  failures += ExpectFailure("5 components, no vector mode", five, renderer);
  renderer->SetVectorMode(vtkRaystageReferenceRenderer::COMPONENT);
  renderer->SetVectorComponent(5);
  failures += ExpectFailure("component 5 of 3", vectors, renderer);

  // The same 3-component image with a valid component renders.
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
  failures += rendered ? 0 : 1;

  renderer->SetCamera(nullptr);
  renderer->SetVectorMode(vtkRaystageReferenceRenderer::MAGNITUDE);
  failures += ExpectFailure("no camera", vectors, renderer);

  std::ostringstream print;
  renderer->Print(print);
  const bool printed = print.str().find("SamplesPerVoxel: 2") != std::string::npos;
  std::printf("PrintSelf: %s\n", printed ? "ok" : "FAILED");
  failures += printed ? 0 : 1;
  return failures == 0 ? 0 : 1;
}
