// Hostile input data: degenerate and huge dimensions, every scalar type, arrays
// that cannot be volumes, NaN/Inf, large offsets and tiny ranges, and data that
// changes between renders.
#include "StressHarness.h"

#include "RaystageToolkit.h"

#include "vtkBitArray.h"
#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"
#include "vtkCharArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLongLongArray.h"
#include "vtkPointData.h"
#include "vtkCellData.h"
#include "vtkRaystageMapper.h"
#include "vtkRenderer.h"
#include "vtkVolumeProperty.h"
#include "vtkStringArray.h"
#include "vtkUnsignedLongLongArray.h"
#include "vtkUnsignedShortArray.h"

#include <algorithm>
#include <cmath>
#include <limits>

using namespace stress;

namespace
{
Outcome Dims(int nx, int ny, int nz, Expect expect, const char* words = "",
  double minCoverage = 0.01)
{
  auto image = MakeBlob(nx, ny, nz);
  Scene scene = MakeScene(image);
  Check check;
  check.MustSay = words;
  check.MinCoverage = minCoverage;
  return Judge(scene, expect, check);
}

Frame ReferenceFrame();

// Marschner-Lobb of a scalar type with values lo + [0,1] * (hi - lo): the image of
// the data in [0,1], and (where it can) the stock mapper's.
Outcome Type(int type, double lo, double hi, bool stock = true)
{
  const Frame reference = ReferenceFrame();
  auto image = raystage_toolkit::MakeMarschnerLobb(33, type, hi - lo, lo);
  Scene scene = MakeScene(image, lo, hi);
  Check check;
  check.Reference = &reference;
  check.ReferenceTolerance = 3.0;
  check.CompareStock = stock;
  return Judge(scene, Expect::Image, check);
}

// Sets every `stride`-th value of the image's scalars to `value`.
void Poison(vtkImageData* image, int stride, double value)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); i += stride)
  {
    scalars->SetTuple1(i, value);
  }
  scalars->Modified();
}

// A reference scene of Marschner-Lobb in [0,1], for inputs that must look the same.
Frame ReferenceFrame()
{
  Scene reference = MakeScene(MakeVolume());
  return Render(reference);
}

// Marschner-Lobb times `scale` plus `shift` in a scalar type, the transfer function over
// [shift, shift + scale]: the image of the data in [0,1].
Outcome Offset(int type, double scale, double shift)
{
  const Frame reference = ReferenceFrame();
  auto image = raystage_toolkit::MakeMarschnerLobb(33, type, scale, shift);
  Scene scene = MakeScene(image, shift, shift + scale);
  return Judge(scene, Expect::Image, AgainstReference(reference));
}

// A blob of nx x ny x nz points spaced to a cube (max(n) / n along each axis): the
// extreme shape is in the lattice, not the view.
Outcome SpacedToCube(
  int nx, int ny, int nz, double unitDistance, Expect expect, const Check& check)
{
  auto image = MakeBlob(nx, ny, nz);
  const double longest = std::max({ nx, ny, nz });
  image->SetSpacing(longest / nx, longest / ny, longest / nz);
  Scene scene = MakeScene(image);
  scene.Property->SetScalarOpacityUnitDistance(unitDistance);
  return Judge(scene, expect, check);
}

// The scene of the image, judged.
Outcome JudgeImage(vtkImageData* image, Expect expect)
{
  Scene scene = MakeScene(image);
  return Judge(scene, expect);
}

// An empty 16^3 image, with `components` float components (not filled) if any.
vtkSmartPointer<vtkImageData> Cube16(int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(16, 16, 16);
  if (components > 0)
  {
    image->AllocateScalars(VTK_FLOAT, components);
  }
  return image;
}

// A new array of type T named `name`, a value (not set) per point of the image.
template <typename T>
vtkSmartPointer<T> PointArray(vtkImageData* image, const char* name)
{
  auto array = vtkSmartPointer<T>::New();
  array->SetName(name);
  array->SetNumberOfValues(image->GetNumberOfPoints());
  return array;
}

// A 16^3 image of `components` float components, every value `value`.
vtkSmartPointer<vtkImageData> FilledCube16(int components, double value)
{
  auto image = Cube16(components);
  image->GetPointData()->GetScalars()->Fill(value);
  return image;
}

// Rendered once, `change` applied, rendered again: must equal a fresh scene of the result.
Outcome AfterChange(vtkImageData* image, const std::function<vtkImageData*(Scene&)>& change,
  double lo = 0.0, double hi = 1.0)
{
  Scene scene = MakeScene(image, lo, hi);
  Render(scene);
  vtkImageData* changed = change(scene);
  const Frame frame = Render(scene);
  Scene fresh = MakeScene(changed, lo, hi);
  return JudgeAgainstFresh(scene, frame, fresh);
}

// Marschner-Lobb's integers in [0, 1000] plus `base`, in a 64-bit array of type Array.
template <typename Array, typename T>
vtkSmartPointer<vtkImageData> OffsetIntegers(vtkImageData* shifted, T base)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->CopyStructure(shifted);
  vtkDataArray* from = shifted->GetPointData()->GetScalars();
  vtkNew<Array> values;
  values->SetName("values");
  values->SetNumberOfTuples(from->GetNumberOfTuples());
  for (vtkIdType i = 0; i < from->GetNumberOfTuples(); ++i)
  {
    values->SetValue(i, base + static_cast<T>(from->GetTuple1(i)));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

// The function's nodes moved from fractions of [lo, hi] to the same fractions of [to0, to1].
void MoveNodes(vtkVolumeProperty* from, vtkVolumeProperty* to, double lo, double hi,
  double to0, double to1)
{
  auto move = [&](double x) { return to0 + (x - lo) / (hi - lo) * (to1 - to0); };
  vtkColorTransferFunction* color = from->GetRGBTransferFunction();
  vtkPiecewiseFunction* opacity = from->GetScalarOpacity();
  to->GetRGBTransferFunction()->RemoveAllPoints();
  to->GetScalarOpacity()->RemoveAllPoints();
  for (int i = 0; i < color->GetSize(); ++i)
  {
    double n[6];
    color->GetNodeValue(i, n);
    to->GetRGBTransferFunction()->AddRGBPoint(move(n[0]), n[1], n[2], n[3], n[4], n[5]);
  }
  for (int i = 0; i < opacity->GetSize(); ++i)
  {
    double n[4];
    opacity->GetNodeValue(i, n);
    to->GetScalarOpacity()->AddPoint(move(n[0]), n[1], n[2], n[3]);
  }
}

// 64-bit integers past 2^53 must draw what the same integers shifted to [0, 1000] draw,
// the transfer function over each one's range (its points where the doubles put them).
Outcome OffsetInteger64(vtkImageData* image)
{
  auto shifted = raystage_toolkit::MakeMarschnerLobb(33, VTK_LONG_LONG, 1000, 0);
  double range[2], to[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  shifted->GetPointData()->GetScalars()->GetRange(to);
  range[1] = range[1] > range[0] ? range[1] : std::nextafter(range[0], 2 * range[0] + 1);
  Scene scene = MakeScene(image, range[0], range[1]);
  Scene reference = MakeScene(shifted);
  MoveNodes(scene.Property, reference.Property, range[0], range[1], to[0], to[1]);
  const Frame expected = Render(reference);
  Check check;
  check.Reference = &expected;
  check.ReferenceTolerance = 0.5;
  return Judge(scene, Expect::Image, check);
}
} // namespace

// Degenerate and huge dimensions.
STRESS_CASE(dims, 1x1x1) { return Dims(1, 1, 1, Expect::Error); }
STRESS_CASE(dims, 1x32x32_2d) { return Dims(1, 32, 32, Expect::Error, "3D"); }
STRESS_CASE(dims, 32x32x1_2d) { return Dims(32, 32, 1, Expect::Error, "3D"); }
STRESS_CASE(dims, 1x1x4096_line) { return Dims(1, 1, 4096, Expect::Error); }
STRESS_CASE(dims, 4096x2x2_past_texture_limit)
{
  // Past GL_MAX_3D_TEXTURE_SIZE (2048 on llvmpipe): bricked. Spaced to a cube as
  // 2x2x2000 below, since a 4096:1 stick is thinner than a pixel in any view.
  return SpacedToCube(4096, 2, 2, 200, Expect::Image, Check());
}
STRESS_CASE(dims, 2x2x2_smallest) { return Dims(2, 2, 2, Expect::Image); }
STRESS_CASE(dims, 2x2x2000_square_box)
{
  return SpacedToCube(2, 2, 2000, 100, Expect::ImageOrError, AgainstStock());
}
STRESS_CASE(dims, 96x3x64_thin)
{
  auto image = MakeBlob(96, 3, 64);
  Scene scene = MakeScene(image);
  return Judge(scene, Expect::Image, AgainstStock());
}
STRESS_CASE(dims, empty_image)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  return JudgeImage(image, Expect::Error);
}
STRESS_CASE(dims, empty_extent_with_array)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(0, -1, 0, -1, 0, -1);
  vtkNew<vtkFloatArray> values;
  values->SetName("values");
  image->GetPointData()->SetScalars(values);
  return JudgeImage(image, Expect::Error);
}
STRESS_CASE(dims, negative_extent)
{
  auto image = MakeVolume();
  image->SetExtent(-16, 16, -20, 12, 100, 132);
  Scene scene = MakeScene(image);
  return Judge(scene, Expect::Image, AgainstStock());
}
STRESS_SLOW_CASE(dims, 256_cubed)
{
  auto image = MakeBlob(256, 256, 256, VTK_UNSIGNED_CHAR);
  image->GetPointData()->GetScalars()->SetName("values");
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    const int x = i % 256, y = (i / 256) % 256, z = static_cast<int>(i / 65536);
    scalars->SetTuple1(i, (std::abs(x - 128) + std::abs(y - 128) + std::abs(z - 128)) % 256);
  }
  Scene scene = MakeScene(image, 0, 255);
  // Opacity per tenth of the volume, as the smaller cases have it (their unit
  // distance 0.1 spans a tenth of [-1,1]): at 0.1 of this spacing-1 volume
  // every sample would be opaque and the image a thresholded first hit, where
  // the two mappers' sample phases alone differ by 12.8/255.
  scene.Property->SetScalarOpacityUnitDistance(25.6);
  return Judge(scene, Expect::Image, AgainstStock());
}

// Every scalar type, against stock.
STRESS_CASE(type, char) { return Type(VTK_CHAR, -100, 100); }
STRESS_CASE(type, signed_char) { return Type(VTK_SIGNED_CHAR, -100, 100); }
STRESS_CASE(type, unsigned_char) { return Type(VTK_UNSIGNED_CHAR, 0, 255); }
STRESS_CASE(type, short) { return Type(VTK_SHORT, -30000, 30000); }
STRESS_CASE(type, unsigned_short) { return Type(VTK_UNSIGNED_SHORT, 0, 65535); }
STRESS_CASE(type, int) { return Type(VTK_INT, -2e9, 2e9); }
STRESS_CASE(type, unsigned_int) { return Type(VTK_UNSIGNED_INT, 0, 4e9); }
STRESS_CASE(type, long_long) { return Type(VTK_LONG_LONG, -1e15, 1e15); }
STRESS_CASE(type, unsigned_long_long) { return Type(VTK_UNSIGNED_LONG_LONG, 0, 1e15); }
STRESS_CASE(type, float) { return Type(VTK_FLOAT, -1e30, 1e30); }
STRESS_CASE(type, double) { return Type(VTK_DOUBLE, -1e300, 1e300, false); }
STRESS_CASE(type, string_array_only)
{
  // The only point array holds text: nothing numeric to render.
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(17, 17, 17);
  vtkNew<vtkStringArray> names;
  names->SetName("names");
  names->SetNumberOfValues(image->GetNumberOfPoints());
  image->GetPointData()->AddArray(names);
  Scene scene = MakeScene(image);
  Check check;
  check.MustSay = "names";
  return Judge(scene, Expect::Error, check);
}
STRESS_CASE(dims, 0x0x0)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(0, 0, 0);
  Scene scene = MakeScene(image);
  Check check;
  check.MustSay = "empty";
  return Judge(scene, Expect::Error, check);
}
STRESS_CASE(type, string_array)
{
  auto image = MakeVolume(17);
  image->GetPointData()->AddArray(PointArray<vtkStringArray>(image, "names"));
  Scene scene = MakeScene(image);
  scene.Mapper->SetScalarModeToUsePointFieldData();
  scene.Mapper->SelectScalarArray("names");
  Check check;
  check.MustSay = "vtkStringArray";
  return Judge(scene, Expect::Error, check);
}
STRESS_CASE(type, bit_array)
{
  auto image = Cube16(0);
  image->GetPointData()->SetScalars(PointArray<vtkBitArray>(image, "bits"));
  return JudgeImage(image, Expect::Error);
}
STRESS_CASE(type, cell_data_only)
{
  auto image = Cube16(0);
  vtkNew<vtkFloatArray> values;
  values->SetName("cells");
  values->SetNumberOfValues(image->GetNumberOfCells());
  values->Fill(0.5);
  image->GetCellData()->SetScalars(values);
  return JudgeImage(image, Expect::Error);
}
STRESS_CASE(type, no_scalars) { return JudgeImage(Cube16(0), Expect::Error); }
// 2 to 4 components without a vector mode are drawn as independent components.
STRESS_CASE(type, three_components_without_mode)
{
  return JudgeImage(FilledCube16(3, 0.8), Expect::ImageOrError);
}
STRESS_CASE(type, five_components_without_mode) { return JudgeImage(Cube16(5), Expect::Error); }
STRESS_CASE(type, vector_component_past_end)
{
  Scene scene = MakeScene(FilledCube16(2, 0.8));
  scene.Mapper->SetVectorMode(vtkRaystageMapper::COMPONENT);
  scene.Mapper->SetVectorComponent(3);
  return Judge(scene, Expect::ImageOrError);
}

// NaN and Inf in the scalars.
STRESS_CASE(nan, some_nan_voxels)
{
  auto image = MakeVolume();
  Poison(image, 7, std::numeric_limits<double>::quiet_NaN());
  return JudgeImage(image, Expect::Image);
}
STRESS_CASE(nan, some_inf_voxels)
{
  auto image = MakeVolume();
  Poison(image, 11, std::numeric_limits<double>::infinity());
  Poison(image, 13, -std::numeric_limits<double>::infinity());
  return JudgeImage(image, Expect::Image);
}
STRESS_CASE(nan, all_nan)
{
  auto image = MakeVolume(17);
  Poison(image, 1, std::numeric_limits<double>::quiet_NaN());
  return JudgeImage(image, Expect::Error);
}
STRESS_CASE(nan, nan_in_double)
{
  auto image = MakeVolume(33, VTK_DOUBLE);
  Poison(image, 5, std::numeric_limits<double>::quiet_NaN());
  return JudgeImage(image, Expect::Image);
}
STRESS_CASE(nan, constant_volume)
{
  // A flat data range: every voxel is 0.8, so it must draw what a transfer function that is
  // constant at its value for 0.8 draws on any data.
  auto image = MakeBlob(17, 17, 17);
  Poison(image, 1, 0.8);
  Scene scene = MakeScene(image);
  auto reference = MakeBlob(17, 17, 17);
  Scene constant = MakeScene(reference);
  double rgb[3];
  scene.Property->GetRGBTransferFunction()->GetColor(0.8, rgb);
  const double alpha = scene.Property->GetScalarOpacity()->GetValue(0.8);
  constant.Property->GetRGBTransferFunction()->RemoveAllPoints();
  constant.Property->GetRGBTransferFunction()->AddRGBPoint(0, rgb[0], rgb[1], rgb[2]);
  constant.Property->GetRGBTransferFunction()->AddRGBPoint(1, rgb[0], rgb[1], rgb[2]);
  constant.Property->GetScalarOpacity()->RemoveAllPoints();
  constant.Property->GetScalarOpacity()->AddPoint(0, alpha);
  constant.Property->GetScalarOpacity()->AddPoint(1, alpha);
  const Frame expected = Render(constant);
  Check check;
  check.Reference = &expected;
  check.CompareStock = true; // reported, not held against Raystage
  check.StockTolerance = 1e9;
  return Judge(scene, Expect::Image, check);
}

// Large offsets, tiny ranges: must look like the same data in [0,1].
STRESS_CASE(offset, float64_1e6_plus_1em3) { return Offset(VTK_DOUBLE, 1e-3, 1e6); }
STRESS_CASE(offset, int64_1e15_plus_1000) { return Offset(VTK_LONG_LONG, 1000, 1e15); }
STRESS_CASE(offset, int64_2e18_plus_1000)
{
  auto shifted = raystage_toolkit::MakeMarschnerLobb(33, VTK_LONG_LONG, 1000, 0);
  return OffsetInteger64(OffsetIntegers<vtkLongLongArray>(shifted, 2000000000000000000LL));
}
STRESS_CASE(offset, uint64_2e64_minus_1001_plus_1000)
{
  auto shifted = raystage_toolkit::MakeMarschnerLobb(33, VTK_LONG_LONG, 1000, 0);
  return OffsetInteger64(OffsetIntegers<vtkUnsignedLongLongArray>(
    shifted, std::numeric_limits<unsigned long long>::max() - 1000));
}
STRESS_CASE(offset, int64_min_plus_1000)
{
  auto shifted = raystage_toolkit::MakeMarschnerLobb(33, VTK_LONG_LONG, 1000, 0);
  return OffsetInteger64(
    OffsetIntegers<vtkLongLongArray>(shifted, std::numeric_limits<long long>::lowest()));
}
STRESS_CASE(offset, float32_tiny_range_1em30) { return Offset(VTK_FLOAT, 1e-30, 0); }
// float32 holds 1e4 + [0,1] to about 1e-3: the image must stay close to [0,1]'s.
STRESS_CASE(offset, float32_1e4_plus_1) { return Offset(VTK_FLOAT, 1, 1e4); }

// Changes between renders.
STRESS_CASE(change, dimensions)
{
  return AfterChange(MakeVolume(33), [](Scene& scene) {
    auto* image = vtkImageData::SafeDownCast(scene.Mapper->GetInputDataObject(0, 0));
    auto smaller = MakeVolume(20);
    image->ShallowCopy(smaller);
    return image;
  });
}
STRESS_CASE(change, scalar_type)
{
  return AfterChange(MakeVolume(33), [](Scene& scene) {
    auto* image = vtkImageData::SafeDownCast(scene.Mapper->GetInputDataObject(0, 0));
    auto bytes = raystage_toolkit::MakeMarschnerLobb(33, VTK_UNSIGNED_SHORT, 1000, 0);
    image->GetPointData()->SetScalars(bytes->GetPointData()->GetScalars());
    scene.Property->DeepCopy(raystage_toolkit::MakeProperty(0, 1000, 0.1));
    return image;
  }, 0, 1000);
}
STRESS_CASE(change, array_name)
{
  auto image = MakeVolume(33);
  auto other = MakeBlob(33, 33, 33);
  other->GetPointData()->GetScalars()->SetName("blob");
  image->GetPointData()->AddArray(other->GetPointData()->GetScalars());
  return AfterChange(image, [](Scene& scene) {
    auto* input = vtkImageData::SafeDownCast(scene.Mapper->GetInputDataObject(0, 0));
    input->GetPointData()->SetActiveScalars("blob");
    return input;
  });
}
STRESS_CASE(change, new_input_object)
{
  return AfterChange(MakeVolume(33), [](Scene& scene) {
    auto blob = MakeBlob(40, 30, 20);
    scene.Mapper->SetInputData(blob);
    scene.Renderer->ResetCamera();
    return blob.GetPointer();
  });
}
STRESS_CASE(change, values_in_place)
{
  return AfterChange(MakeVolume(33), [](Scene& scene) {
    auto* image = vtkImageData::SafeDownCast(scene.Mapper->GetInputDataObject(0, 0));
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    {
      scalars->SetTuple1(i, 1.0 - scalars->GetTuple1(i));
    }
    scalars->Modified();
    return image;
  });
}
STRESS_CASE(change, to_2d_and_back)
{
  auto image = MakeVolume(33);
  Scene scene = MakeScene(image);
  const Frame before = Render(scene);
  auto flat = MakeBlob(33, 33, 1);
  scene.Mapper->SetInputData(flat);
  Render(scene);
  const bool said2D = !Errors().empty();
  const std::string message = FirstMessage();
  scene.Mapper->SetInputData(image);
  ClearMessages();
  const Frame after = Render(scene);
  if (!said2D)
  {
    return Fail("BLACK", "the 2D image in between drew nothing and said nothing");
  }
  Check check;
  check.Reference = &before;
  check.ReferenceTolerance = 0.5;
  Outcome outcome = JudgeFrame(scene, after, Expect::Image, check);
  outcome.Message = "in between: " + message + "; back: " + outcome.Message;
  return outcome;
}
STRESS_CASE(change, scalars_removed)
{
  auto image = MakeVolume(33);
  Scene scene = MakeScene(image);
  Render(scene);
  image->GetPointData()->RemoveArray(image->GetPointData()->GetScalars()->GetName());
  image->Modified();
  return Judge(scene, Expect::Error);
}
