// Input types: uint8, int16, uint16 and float32 point scalars render the same
// picture (their transfer functions scaled alike); unsupported input gives a
// clear error through VTK's error output and draws nothing, without crashing.
#include "RaystageTestUtilities.h"

#include "vtkBitArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <string>

namespace
{
const double Background[3] = { 0.1, 0.1, 0.15 };

struct Scene : raystage_test::InputScene
{
  raystage_test::ErrorWatcher Errors;

  Scene() { this->Errors.Watch(this->Mapper); }
};

int ExpectError(Scene& scene, vtkImageData* image, const char* what, const char* expected)
{
  const int before = scene.Errors.Count;
  auto picture = scene.Render(image, 0.0, 1.0);
  const bool reported = scene.Errors.Count > before &&
    scene.Errors.Last.find(expected) != std::string::npos;
  const bool blank = raystage_test::MeanDifferenceFrom(picture, Background) < 0.5;
  std::printf("%s: %s; error \"%s\"\n", what, blank ? "nothing drawn" : "DREW SOMETHING",
    scene.Errors.Last.c_str());
  if (!reported || !blank)
  {
    std::printf("FAILED: %s should report an error containing \"%s\"\n", what, expected);
    return 1;
  }
  return 0;
}

// uint8, int16, uint16, shifted float32 and float64 render as float32 does.
int CheckTypes(Scene& scene, vtkImageData* reference)
{
  struct TypeCase
  {
    int Type;
    const char* Name;
    double Scale, Shift;
  };
  const TypeCase cases[] = { { VTK_UNSIGNED_CHAR, "uint8", 255, 0 },
    { VTK_SHORT, "int16", 30000, -15000 }, { VTK_UNSIGNED_SHORT, "uint16", 65535, 0 },
    { VTK_FLOAT, "float32 (shifted)", 1000, -400 }, { VTK_DOUBLE, "float64", 1, 0 } };
  int failures = 0;
  for (const TypeCase& c : cases)
  {
    auto image = raystage_test::MakeMarschnerLobb(33, c.Type, c.Scale, c.Shift);
    auto picture = scene.Render(image, c.Shift, c.Shift + c.Scale);
    const double rmse = raystage_test::RMSE255(picture, reference);
    std::printf("%s: RMSE against float32 = %.3f/255\n", c.Name, rmse);
    if (!(rmse < 3.0))
    {
      std::printf("FAILED: %s renders differently\n", c.Name);
      ++failures;
    }
  }
  return failures;
}

// A 3-component array renders once a component is chosen, and not before.
int CheckVectors(Scene& scene, vtkImageData* reference)
{
  auto vectors = raystage_test::MakeMarschnerLobb(33, VTK_FLOAT);
  vtkNew<vtkFloatArray> vec;
  vec->SetName("vectors");
  vec->SetNumberOfComponents(3);
  vec->SetNumberOfTuples(vectors->GetNumberOfPoints());
  vtkDataArray* s = vectors->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < vec->GetNumberOfTuples(); ++i)
  {
    vec->SetTuple3(i, 0.5, s->GetComponent(i, 0), 0.25);
  }
  // 2 to 4 components without a vector mode are drawn together as independent
  // components (cxx.TestRaystageMultiComponent); more need a vector mode.
  vectors->GetPointData()->SetScalars(
    raystage_test::MakeConstantArray("five", 5, vectors->GetNumberOfPoints(), 0.5f));
  int failures = ExpectError(scene, vectors, "5-component scalars, no vector mode", "components");
  vectors->GetPointData()->SetScalars(vec);
  scene.Mapper->SetVectorMode(vtkRaystageMapper::COMPONENT);
  scene.Mapper->SetVectorComponent(1);
  const double vectorRmse = raystage_test::RMSE255(scene.Render(vectors, 0.0, 1.0), reference);
  std::printf("component 1 of a vector array: RMSE against float32 = %.3f/255\n", vectorRmse);
  failures += vectorRmse < 1.0 ? 0 : 1;
  scene.Mapper->SetVectorMode(vtkRaystageMapper::NO_VECTOR_MODE);
  return failures;
}

// Cell scalars, an empty image, a 2D image and a bit array: an error each, nothing drawn.
int CheckUnsupportedInputs(Scene& scene)
{
  vtkNew<vtkImageData> cells;
  cells->SetDimensions(10, 10, 10);
  cells->GetCellData()->SetScalars(
    raystage_test::MakeConstantArray(nullptr, 1, cells->GetNumberOfCells(), 0.8f));
  int failures = ExpectError(scene, cells, "cell scalars", "cell data");

  vtkNew<vtkImageData> empty;
  failures += ExpectError(scene, empty, "empty image", "empty");

  auto flat = vtkSmartPointer<vtkImageData>::New();
  flat->SetDimensions(20, 20, 1);
  flat->AllocateScalars(VTK_FLOAT, 1);
  failures += ExpectError(scene, flat, "2D image", "3D images");

  vtkNew<vtkImageData> bits;
  bits->SetDimensions(8, 8, 8);
  vtkNew<vtkBitArray> bitScalars;
  bitScalars->SetNumberOfTuples(bits->GetNumberOfPoints());
  bits->GetPointData()->SetScalars(bitScalars);
  failures += ExpectError(scene, bits, "bit array", "bit arrays");
  return failures;
}

// Absurd property values are clamped, not rendered black or crashed on.
int CheckClampedProperties(Scene& scene)
{
  scene.Mapper->SetSamplingRate(1e9);
  scene.Mapper->SetEarlyRayTermination(5);
  std::printf("clamped: SamplingRate %g, EarlyRayTermination %g\n", scene.Mapper->GetSamplingRate(),
    scene.Mapper->GetEarlyRayTermination());
  auto clamped = scene.Render(raystage_test::MakeMarschnerLobb(33, VTK_FLOAT), 0.0, 1.0);
  return raystage_test::MeanDifferenceFrom(clamped, Background) > 1.0 ? 0 : 1;
}
} // namespace

int TestRaystageInputTypes(int, char*[])
{
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever(); // errors are expected here
  Scene scene;
  auto reference = scene.Render(raystage_test::MakeMarschnerLobb(33, VTK_FLOAT), 0.0, 1.0);
  if (raystage_test::MeanDifferenceFrom(reference, Background) < 5.0)
  {
    std::printf("FAILED: the float32 reference image is blank\n");
    return 1;
  }
  int failures = CheckTypes(scene, reference);
  failures += CheckVectors(scene, reference);
  failures += CheckUnsupportedInputs(scene);
  failures += CheckClampedProperties(scene);
  return failures == 0 ? 0 : 1;
}
