// vtkRaystageGradient: exact on a linear field everywhere (boundary included)
// with non-unit spacing, a non-zero origin and a rotated direction matrix; exact
// in the interior on a quadratic field; uint8 and 2D input; the magnitude array;
// bad input (3 components, empty image, no scalars, cell data only, bit array)
// reported through VTK's error output, the input passed through without a
// gradient array, no crash.
#include "RaystageTestUtilities.h"

#include "vtkBitArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkRaystageGradient.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

namespace
{
int Failures = 0;

void Check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::printf("FAILED: %s\n", what.c_str());
    ++Failures;
  }
}

// An image with the given geometry and a one-component double array "f" (the
// active scalars) holding field(world position).
vtkSmartPointer<vtkImageData> MakeImage(const int extent[6], const double spacing[3],
  const double origin[3], const double direction[9],
  const std::function<double(const double*)>& field)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(const_cast<int*>(extent));
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(origin[0], origin[1], origin[2]);
  image->SetDirectionMatrix(direction);
  vtkNew<vtkDoubleArray> values;
  values->SetName("f");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  vtkIdType p = 0;
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i, ++p)
      {
        double x[3];
        image->TransformIndexToPhysicalPoint(i, j, k, x);
        values->SetValue(p, field(x));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// The largest |computed - expected| over the points (interior only if asked),
// relative to max(1, |expected|).
double MaxError(vtkImageData* output, const char* name,
  const std::function<void(const double*, double*)>& expected, bool interiorOnly)
{
  vtkDataArray* gradient = output->GetPointData()->GetArray(name);
  if (!gradient || gradient->GetNumberOfComponents() != 3 ||
    gradient->GetNumberOfTuples() != output->GetNumberOfPoints())
  {
    return 1e30;
  }
  int extent[6];
  output->GetExtent(extent);
  double worst = 0.0;
  vtkIdType p = 0;
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i, ++p)
      {
        const bool interior = i > extent[0] && i < extent[1] && j > extent[2] && j < extent[3] &&
          k > extent[4] && k < extent[5];
        if (interiorOnly && !interior)
        {
          continue;
        }
        double x[3], e[3], g[3];
        output->TransformIndexToPhysicalPoint(i, j, k, x);
        expected(x, e);
        gradient->GetTuple(p, g);
        const double scale = std::max(1.0, vtkMath::Norm(e));
        for (int a = 0; a < 3; ++a)
        {
          worst = std::max(worst, std::abs(g[a] - e[a]) / scale);
        }
      }
    }
  }
  return worst;
}

// A rotation about a skew axis (row-major 3x3).
void Rotation(double result[9])
{
  double axis[3] = { 1.0, 2.0, -0.5 };
  vtkMath::Normalize(axis);
  const double angle = 0.7;
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const double x = axis[0], y = axis[1], z = axis[2];
  const double m[9] = { t * x * x + c, t * x * y - s * z, t * x * z + s * y, t * x * y + s * z,
    t * y * y + c, t * y * z - s * x, t * x * z - s * y, t * y * z + s * x, t * z * z + c };
  std::copy(m, m + 9, result);
}

struct Run
{
  vtkNew<vtkRaystageGradient> Filter;
  raystage_test::ErrorWatcher Errors;

  Run() { this->Errors.Watch(this->Filter); }

  vtkImageData* Update(vtkImageData* input)
  {
    this->Errors.Reset();
    this->Filter->SetInputData(input);
    this->Filter->Update();
    return this->Filter->GetOutput();
  }
};

// The test image's geometry: non-unit spacing, a non-zero origin, a rotated direction matrix.
struct Geometry
{
  const int Extent[6] = { -2, 7, 1, 9, 0, 6 };
  const double Spacing[3] = { 0.5, 2.0, 0.25 };
  const double Origin[3] = { 1.5, -4.0, 2.25 };
  double Rotated[9];

  Geometry() { Rotation(this->Rotated); }

  vtkSmartPointer<vtkImageData> Image(const std::function<double(const double*)>& field) const
  {
    return MakeImage(this->Extent, this->Spacing, this->Origin, this->Rotated, field);
  }
};

// The largest error of the gradient array `name` against a constant gradient, everywhere.
double MaxErrorFromConstant(vtkImageData* output, const char* name, double gx, double gy, double gz)
{
  return MaxError(
    output, name,
    [gx, gy, gz](const double*, double* g) {
      g[0] = gx;
      g[1] = gy;
      g[2] = gz;
    },
    false);
}

// The magnitude array holds |gradient| of the linear field.
void CheckLinearMagnitude(vtkImageData* output)
{
  vtkDataArray* magnitude = output->GetPointData()->GetArray("GradientMagnitude");
  Check(magnitude && magnitude->GetNumberOfComponents() == 1, "no GradientMagnitude array");
  if (magnitude)
  {
    double range[2];
    magnitude->GetRange(range);
    const double expected = std::sqrt(4.0 + 9.0 + 0.25);
    Check(std::abs(range[0] - expected) < 1e-5 && std::abs(range[1] - expected) < 1e-5,
      "GradientMagnitude is not |gradient|");
  }
}

// 1. Linear field: exact everywhere (one-sided differences are exact too).
void CheckLinearField(const Geometry& geometry)
{
  Run run;
  auto image =
    geometry.Image([](const double* x) { return 2.0 * x[0] - 3.0 * x[1] + 0.5 * x[2]; });
  run.Filter->ComputeMagnitudeOn();
  vtkImageData* output = run.Update(image);
  const double error = MaxErrorFromConstant(output, "Gradient", 2.0, -3.0, 0.5);
  std::printf("linear, rotated: max error %g\n", error);
  Check(run.Errors.Count == 0, "linear field: unexpected error " + run.Errors.Last);
  Check(error < 1e-5, "linear field gradient not exact");
  Check(output->GetPointData()->GetScalars() &&
      std::string(output->GetPointData()->GetScalars()->GetName()) == "f",
    "the input scalars are not passed through as the active scalars");
  vtkDataArray* gradient = output->GetPointData()->GetArray("Gradient");
  Check(gradient && gradient->GetDataType() == VTK_FLOAT, "the gradient is not a float array");
  CheckLinearMagnitude(output);
  Check(image->GetPointData()->GetArray("Gradient") == nullptr, "the input was modified");

  // Without ComputeMagnitude, with another name.
  run.Filter->ComputeMagnitudeOff();
  run.Filter->SetResultArrayName("Grad");
  output = run.Update(image);
  Check(output->GetPointData()->GetArray("Grad") != nullptr, "ResultArrayName is not used");
  Check(output->GetPointData()->GetArray("GradientMagnitude") == nullptr,
    "GradientMagnitude without ComputeMagnitude");
}

// 2. Quadratic field: central differences are exact in the interior.
void CheckQuadraticField(const Geometry& geometry)
{
  Run run;
  auto image = geometry.Image([](const double* x) {
    return x[0] * x[0] + 2.0 * x[1] * x[1] - x[2] * x[2] + x[0] * x[1] - 3.0 * x[1] * x[2] + x[0];
  });
  vtkImageData* output = run.Update(image);
  const auto expected = [](const double* x, double* g) {
    g[0] = 2.0 * x[0] + x[1] + 1.0;
    g[1] = 4.0 * x[1] + x[0] - 3.0 * x[2];
    g[2] = -2.0 * x[2] - 3.0 * x[1];
  };
  const double interior = MaxError(output, "Gradient", expected, true);
  const double everywhere = MaxError(output, "Gradient", expected, false);
  std::printf("quadratic, rotated: interior max error %g (everywhere %g)\n", interior, everywhere);
  Check(run.Errors.Count == 0, "quadratic field: unexpected error " + run.Errors.Last);
  Check(interior < 1e-5, "quadratic field interior gradient not exact");
  Check(everywhere > 1e-3, "boundary unexpectedly exact on a quadratic: one-sided differences?");
}

// A 6 x 7 x nz uint8 ramp 3i + 5j + 7k, spacing (1, 0.5, 2).
vtkSmartPointer<vtkImageData> MakeUInt8Ramp(int nz)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(6, 7, nz);
  image->SetSpacing(1.0, 0.5, 2.0);
  vtkNew<vtkUnsignedCharArray> values;
  values->SetName("u8");
  values->SetNumberOfTuples(image->GetNumberOfPoints());
  vtkIdType p = 0;
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < 7; ++j)
    {
      for (int i = 0; i < 6; ++i, ++p)
      {
        values->SetValue(p, static_cast<unsigned char>(3 * i + 5 * j + 7 * k));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// 3. uint8 input, axis-aligned; and a 2D image (zero along the flat axis).
void CheckUInt8Input()
{
  Run run;
  for (const int nz : { 5, 1 })
  {
    auto image = MakeUInt8Ramp(nz);
    vtkImageData* output = run.Update(image);
    const double gz = nz > 1 ? 3.5 : 0.0;
    const double error = MaxErrorFromConstant(output, "Gradient", 3.0, 10.0, gz);
    std::printf("uint8, %s: max error %g\n", nz > 1 ? "3D" : "2D", error);
    Check(run.Errors.Count == 0, "uint8 input: unexpected error " + run.Errors.Last);
    Check(error < 1e-5, nz > 1 ? "uint8 gradient wrong" : "2D uint8 gradient wrong");
  }
}

// 4. A named, non-active array chosen with SetInputArrayToProcess.
void CheckNamedArray(const Geometry& geometry)
{
  Run run;
  auto image = geometry.Image([](const double*) { return 1.0; });
  vtkNew<vtkFloatArray> other;
  other->SetName("other");
  other->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    other->SetValue(p, static_cast<float>(-x[0] + 4.0 * x[2]));
  }
  image->GetPointData()->AddArray(other);
  run.Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "other");
  vtkImageData* output = run.Update(image);
  const double error = MaxErrorFromConstant(output, "Gradient", -1.0, 0.0, 4.0);
  std::printf("named float array: max error %g\n", error);
  Check(run.Errors.Count == 0, "named array: unexpected error " + run.Errors.Last);
  Check(error < 1e-4, "gradient of the named array wrong");
}

// 5. An empty array name (ParaView's value before it knows the arrays) means
//    the active point scalars.
void CheckEmptyArrayName(const Geometry& geometry)
{
  Run run;
  auto image = geometry.Image([](const double* x) { return x[1]; });
  run.Filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
  vtkImageData* output = run.Update(image);
  const double error = MaxErrorFromConstant(output, "Gradient", 0.0, 1.0, 0.0);
  Check(run.Errors.Count == 0, "empty array name: unexpected error " + run.Errors.Last);
  Check(error < 1e-5, "empty array name: not the gradient of the active scalars");
}

// The largest difference of the gradients of a and b over the points of the extent sub.
double MaxGradientDifference(vtkImageData* a, vtkImageData* b, const int sub[6])
{
  vtkDataArray* ga = a->GetPointData()->GetArray("Gradient");
  vtkDataArray* gb = b->GetPointData()->GetArray("Gradient");
  double worst = ga && gb ? 0.0 : 1e30;
  for (int k = sub[4]; ga && gb && k <= sub[5]; ++k)
  {
    for (int j = sub[2]; j <= sub[3]; ++j)
    {
      for (int i = sub[0]; i <= sub[1]; ++i)
      {
        int ijk[3] = { i, j, k };
        const vtkIdType pa = a->ComputePointId(ijk), pb = b->ComputePointId(ijk);
        for (int c = 0; c < 3; ++c)
        {
          worst = std::max(worst, std::abs(ga->GetComponent(pa, c) - gb->GetComponent(pb, c)));
        }
      }
    }
  }
  return worst;
}

// 6. A piece: the requested extent is grown by one point, so the points of a
//    sub-extent get the same (central) differences as in the whole image.
void CheckPiece()
{
  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(-8, 8, -8, 8, -8, 8);
  vtkNew<vtkRaystageGradient> whole;
  whole->SetInputConnection(source->GetOutputPort());
  whole->Update();
  vtkNew<vtkRTAnalyticSource> pieceSource; // its own, so it makes only the requested piece
  pieceSource->SetWholeExtent(-8, 8, -8, 8, -8, 8);
  vtkNew<vtkRaystageGradient> piece;
  piece->SetInputConnection(pieceSource->GetOutputPort());
  const int sub[6] = { -2, 3, 0, 8, -8, -4 };
  piece->UpdateExtent(sub);
  const double worst = MaxGradientDifference(whole->GetOutput(), piece->GetOutput(), sub);
  const int* got = piece->GetOutput()->GetExtent();
  std::printf("sub-extent vs whole: max difference %g (piece extent %d %d %d %d %d %d)\n", worst,
    got[0], got[1], got[2], got[3], got[4], got[5]);
  Check(got[1] - got[0] < 16, "the piece was not streamed: whole extent produced");
  Check(worst < 1e-4, "a sub-extent's gradient differs from the whole image's");
}

// 7. Bad input: an error, no gradient array, no crash, the input passed through.
void ExpectError(vtkImageData* image, const char* what)
{
  Run run;
  vtkImageData* output = run.Update(image);
  std::printf("%s: %d error(s): %s\n", what, run.Errors.Count, run.Errors.Last.c_str());
  Check(run.Errors.Count >= 1, std::string(what) + ": no error reported");
  Check(!output || output->GetPointData()->GetArray("Gradient") == nullptr,
    std::string(what) + ": a gradient array was produced");
  Check(output && output->GetNumberOfPoints() == image->GetNumberOfPoints() &&
      output->GetPointData()->GetNumberOfArrays() == image->GetPointData()->GetNumberOfArrays(),
    std::string(what) + ": the input is not passed through");
}

// A 4^3 image with no scalars yet.
vtkSmartPointer<vtkImageData> MakeImage4()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(4, 4, 4);
  return image;
}

void CheckBadInputs()
{
  auto vectorImage = MakeImage4();
  vectorImage->GetPointData()->SetScalars(
    raystage_test::MakeConstantArray("v", 3, vectorImage->GetNumberOfPoints(), 1.0f));
  ExpectError(vectorImage, "3-component scalars");

  vtkNew<vtkImageData> empty;
  ExpectError(empty, "empty image");
  ExpectError(MakeImage4(), "no scalars");

  auto cellImage = MakeImage4();
  cellImage->GetCellData()->SetScalars(
    raystage_test::MakeConstantArray("c", 1, cellImage->GetNumberOfCells(), 2.0f));
  ExpectError(cellImage, "cell data only");

  auto bitImage = MakeImage4();
  vtkNew<vtkBitArray> bits;
  bits->SetName("b");
  bits->SetNumberOfTuples(bitImage->GetNumberOfPoints());
  for (vtkIdType p = 0; p < bitImage->GetNumberOfPoints(); ++p)
  {
    bits->SetValue(p, static_cast<int>(p % 2));
  }
  bitImage->GetPointData()->SetScalars(bits);
  ExpectError(bitImage, "bit array");
}
} // namespace

int TestRaystageGradient(int, char*[])
{
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever(); // errors are expected here

  const Geometry geometry;
  CheckLinearField(geometry);
  CheckQuadraticField(geometry);
  CheckUInt8Input();
  CheckNamedArray(geometry);
  CheckEmptyArrayName(geometry);
  CheckPiece();
  CheckBadInputs();

  if (Failures)
  {
    std::printf("TestRaystageGradient: %d failure(s)\n", Failures);
    return EXIT_FAILURE;
  }
  std::printf("TestRaystageGradient: passed\n");
  return EXIT_SUCCESS;
}
