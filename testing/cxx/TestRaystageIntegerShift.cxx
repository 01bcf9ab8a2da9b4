// 64-bit integers past 2^53 (issue 21): Marschner-Lobb 33^3 as integers
// v in [0, 1000], stored as int64 and uint64 at 2e18 + v, as int64 at
// INT64_MIN + v and INT64_MAX - 1000 + v, and as uint64 at 2^64 - 1001 + v,
// must give the picture of the same integers stored as they are (the data
// shifted to [0, 1000]). Doubles there are 256 to 2048 apart, so the minimum
// must be subtracted as an integer before anything becomes a double.
//
// Each case has its transfer function over its own range (FindFiniteRange,
// the nearest doubles of the exact minimum and maximum), its points at the
// fractions of that range its doubles can hold, and the shifted data the same
// fractions of its range. Checked: the normalised values the mapper uploads
// (vtkRaystageScalars::ReadNormalised) and the block grid of empty-space
// skipping equal the shifted data's bit for bit (also for vtkIdType and long
// arrays); Raystage's image (float framebuffer, skipping on, and once in
// bricks) within RMSE 0.5/255 of the shifted data's; the CPU reference's
// image within 0.5/255 of its image of the shifted data. Prints every figure,
// and the stock GPU ray caster's for comparison (not asserted).
#include "RaystageFloatFramebuffer.h"
#include "RaystageTestUtilities.h"

#include "BlockMinMaxGrid.h"
#include "ImageMetrics.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageReferenceRenderer.h"
#include "vtkRaystageReferenceUtilities.h"
#include "vtkRaystageScalars.h"
#include "vtkRaystageVisibleBlocks.h"

#include "vtkColorTransferFunction.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkLongArray.h"
#include "vtkLongLongArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedLongLongArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace
{
constexpr int Size = 96;

struct OffsetCase
{
  const char* Name;
  bool Unsigned;
  vtkTypeInt64 Base;
  vtkTypeUInt64 UnsignedBase;
};

// The integers of Marschner-Lobb 33^3 in [0, 1000], as long long (exact as doubles).
vtkSmartPointer<vtkImageData> MakeShifted()
{
  auto image = raystage_test::MakeMarschnerLobb(33, VTK_LONG_LONG, 1000.0, 0.0);
  image->GetPointData()->GetScalars()->SetName("values");
  return image;
}

// The same image with `base` added to every value, in an array of type Array.
template <typename Array, typename T>
vtkSmartPointer<vtkImageData> AddBase(vtkImageData* shifted, T base)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->CopyStructure(shifted);
  auto* from = vtkLongLongArray::SafeDownCast(shifted->GetPointData()->GetScalars());
  vtkNew<Array> values;
  values->SetName("values");
  values->SetNumberOfTuples(from->GetNumberOfTuples());
  for (vtkIdType i = 0; i < from->GetNumberOfTuples(); ++i)
  {
    values->SetValue(i, base + static_cast<T>(from->GetValue(i)));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

vtkSmartPointer<vtkImageData> MakeCase(vtkImageData* shifted, const OffsetCase& c)
{
  return c.Unsigned ? AddBase<vtkUnsignedLongLongArray>(shifted, c.UnsignedBase)
                    : AddBase<vtkLongLongArray>(shifted, c.Base);
}

// The transfer function's points: fraction of the range, colour, opacity.
struct Point
{
  double Fraction, R, G, B, A;
};
const Point Points[] = { { 0.0, 0.1, 0.2, 0.8, 0.0 }, { 0.3, 0.15, 0.5, 0.55, 0.0 },
  { 0.5, 0.2, 0.8, 0.3, 0.3 }, { 0.75, 0.9, 0.8, 0.2, 0.6 }, { 1.0, 0.9, 0.1, 0.1, 0.9 } };

// The fractions of `range` that its doubles hold nearest to the points' ones.
std::vector<double> HeldFractions(const double range[2])
{
  std::vector<double> held;
  for (const Point& p : Points)
  {
    const double x = range[0] + p.Fraction * (range[1] - range[0]);
    held.push_back((x - range[0]) / (range[1] - range[0]));
  }
  return held;
}

// The points at the given fractions of `range` (unit distance 0.1: 1.6 voxels).
vtkSmartPointer<vtkVolumeProperty> MakePropertyAt(
  const double range[2], const std::vector<double>& fractions)
{
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  for (size_t i = 0; i < fractions.size(); ++i)
  {
    const double x = range[0] + fractions[i] * (range[1] - range[0]);
    color->AddRGBPoint(x, Points[i].R, Points[i].G, Points[i].B);
    opacity->AddPoint(x, Points[i].A);
  }
  return raystage_test::MakeProperty(color, opacity, 0.1);
}

double Range(vtkImageData* image, int bound)
{
  double range[2];
  vtkRaystageScalars::FindFiniteRange(image->GetPointData()->GetScalars(), -1, 0, range);
  return range[bound];
}
} // namespace

namespace
{
// The normalised values and the block grid of `image` equal the shifted data's bit for bit.
int CompareNormalised(const char* name, vtkImageData* image, vtkImageData* shifted)
{
  vtkDataArray* a = image->GetPointData()->GetScalars();
  vtkDataArray* b = shifted->GetPointData()->GetScalars();
  double ra[2], rb[2];
  const std::vector<float> na = vtkRaystageScalars::ReadNormalised(a, -1, 0, ra);
  const std::vector<float> nb = vtkRaystageScalars::ReadNormalised(b, -1, 0, rb);
  size_t differing = 0;
  for (size_t i = 0; i < na.size() && i < nb.size(); ++i)
  {
    differing += na[i] != nb[i] ? 1 : 0;
  }
  int dims[3];
  image->GetDimensions(dims);
  vtkRaystageVisibleBlocks blocksA, blocksB;
  blocksA.SetVolume(a, -1, 0, ra, dims);
  blocksB.SetVolume(b, -1, 0, rb, dims);
  const auto& ga = blocksA.GetGrid()->GetValueRanges();
  const auto& gb = blocksB.GetGrid()->GetValueRanges();
  bool sameGrid = ga.size() == gb.size();
  for (size_t i = 0; sameGrid && i < ga.size(); ++i)
  {
    sameGrid = ga[i].Min == gb[i].Min && ga[i].Max == gb[i].Max;
  }
  std::printf("%s: range [%.17g, %.17g]; %zu of %zu normalised values differ from the shifted "
              "data's; block grid %s\n",
    name, ra[0], ra[1], differing, na.size(), sameGrid ? "the same" : "DIFFERENT");
  if (differing != 0 || na.size() != nb.size() || !sameGrid)
  {
    std::printf("%s: FAILED: normalised values and block grid must be the shifted data's\n", name);
    return 1;
  }
  return 0;
}
} // namespace

namespace
{
struct Scene
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkRenderer* Renderer = nullptr;

  Scene()
  {
    this->Window = raystage_test::MakeWindow(Size, Size, &this->Renderer);
    raystage_test::UseFloatFramebuffer(this->Renderer);
  }

  // The image of `mapper` on `image` alone (framed from (30, 20) degrees).
  raystage::FloatImage Render(vtkVolumeMapper* mapper, vtkVolumeProperty* property)
  {
    auto volume = raystage_test::MakeVolume(mapper, property);
    this->Renderer->RemoveAllViewProps();
    this->Renderer->AddVolume(volume);
    raystage_test::FrameCameraFromFront(this->Renderer, 30, 20);
    raystage::FloatImage image;
    raystage_test::RenderFloat(this->Renderer, image);
    this->Renderer->RemoveAllViewProps();
    return image;
  }

  raystage::FloatImage Raystage(vtkImageData* image, vtkVolumeProperty* property, int brick = 0)
  {
    vtkNew<vtkRaystageMapper> mapper;
    mapper->SetInputData(image);
    mapper->SetMaximumBrickSize(brick);
    return this->Render(mapper, property);
  }

  raystage::FloatImage Stock(vtkImageData* image, vtkVolumeProperty* property)
  {
    return this->Render(raystage_test::MakeStockMapper(image, 2.0 / 32 / 2.0), property);
  }

  raystage::FloatImage Reference(vtkImageData* image, vtkVolumeProperty* property)
  {
    auto volume = raystage_test::MakeVolume(nullptr, property);
    vtkNew<vtkRaystageReferenceRenderer> reference;
    reference->SetInputData(image);
    reference->SetVolume(volume);
    reference->SetFromRenderer(this->Renderer);
    reference->SetSamplesPerVoxel(2.0);
    reference->Update();
    raystage::FloatImage out;
    vtkRaystageReferenceUtilities::ToFloatImage(reference->GetOutput(), out);
    return out;
  }
};

double MeanAlpha(const raystage::FloatImage& image)
{
  double sum = 0.0;
  for (size_t p = 3; p < image.Pixels.size(); p += 4)
  {
    sum += image.Pixels[p];
  }
  return image.Pixels.empty() ? 0.0 : 4.0 * sum / static_cast<double>(image.Pixels.size());
}

double RMSE255(const raystage::FloatImage& a, const raystage::FloatImage& b)
{
  return 255.0 * raystage::ImageRMSE(a, b);
}
} // namespace

namespace
{
// Raystage (and once in bricks), the reference and stock: `image` against the shifted data.
int CompareImages(Scene& scene, const char* name, vtkImageData* image, vtkImageData* shifted,
  bool bricks)
{
  const double range[2] = { Range(image, 0), Range(image, 1) };
  const double shiftedRange[2] = { Range(shifted, 0), Range(shifted, 1) };
  const std::vector<double> fractions = HeldFractions(range);
  auto property = MakePropertyAt(range, fractions);
  auto shiftedProperty = MakePropertyAt(shiftedRange, fractions);
  const raystage::FloatImage expected = scene.Raystage(shifted, shiftedProperty);
  const raystage::FloatImage drawn = scene.Raystage(image, property);
  const double raystage = RMSE255(drawn, expected);
  const double bricked = bricks ? RMSE255(scene.Raystage(image, property, 16), expected) : 0.0;
  // The reference with the camera of the last render (the same for both).
  const double reference = RMSE255(
    scene.Reference(image, property), scene.Reference(shifted, shiftedProperty));
  const double accuracy = RMSE255(drawn, scene.Reference(image, property));
  const double stock =
    RMSE255(scene.Stock(image, property), scene.Stock(shifted, shiftedProperty));
  std::printf("%s: against the shifted data: Raystage %.3f/255%s, reference %.3f/255; Raystage "
              "against the reference %.3f/255; mean alpha %.3f; (stock, not asserted: %.3f/255)\n",
    name, raystage, bricks ? (", in bricks " + std::to_string(bricked) + "/255").c_str() : "",
    reference, accuracy, MeanAlpha(expected), stock);
  if (!(raystage < 0.5) || !(bricked < 0.5) || !(reference < 0.5) || MeanAlpha(expected) < 0.05)
  {
    std::printf("%s: FAILED: the images must be the shifted data's within 0.5/255\n", name);
    return 1;
  }
  return 0;
}
} // namespace

int TestRaystageIntegerShift(int, char*[])
{
  constexpr vtkTypeInt64 Lowest = std::numeric_limits<vtkTypeInt64>::lowest();
  constexpr vtkTypeInt64 Largest = std::numeric_limits<vtkTypeInt64>::max();
  constexpr vtkTypeUInt64 LargestUnsigned = std::numeric_limits<vtkTypeUInt64>::max();
  const OffsetCase cases[] = {
    { "int64 2e18 + [0, 1000]", false, 2000000000000000000LL, 0 },
    { "uint64 2e18 + [0, 1000]", true, 0, 2000000000000000000ULL },
    { "int64 INT64_MIN + [0, 1000]", false, Lowest, 0 },
    { "int64 INT64_MAX - 1000 + [0, 1000]", false, Largest - 1000, 0 },
    { "uint64 2^64 - 1001 + [0, 1000]", true, 0, LargestUnsigned - 1000 },
  };
  auto shifted = MakeShifted();
  int failures = 0;
  for (const OffsetCase& c : cases)
  {
    failures += CompareNormalised(c.Name, MakeCase(shifted, c), shifted);
  }
  failures += CompareNormalised(
    "vtkIdType 2e18 + [0, 1000]", AddBase<vtkIdTypeArray>(shifted, vtkIdType(2e18)), shifted);
  failures += CompareNormalised(
    "long 2e18 + [0, 1000]", AddBase<vtkLongArray>(shifted, 2000000000000000000L), shifted);
  Scene scene;
  for (const OffsetCase& c : cases)
  {
    failures += CompareImages(scene, c.Name, MakeCase(shifted, c), shifted, &c == cases);
  }
  return failures == 0 ? 0 : 1;
}
