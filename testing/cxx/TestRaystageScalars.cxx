// vtkRaystageScalars and vtkRaystageVisibleBlocks without OpenGL: reading
// uint8/int16/float/double scalars (a component or the magnitude) bit for bit as
// vtkRaystageMapper always read them, the finite range and normalisation with
// NaN/Inf, the error messages of bad input, RaystageProxyGeometry's Tight
// giving exactly the planes of the shared visible-blocks path, and its block
// grids read from slabs of the array equal to those of the normalised copy.
#include "RaystageChecks.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRaystageScalars.h"
#include "vtkRaystageVisibleBlocks.h"

#include "vtkAbstractMapper.h"
#include "vtkBitArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkShortArray.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace
{
using raystage_checks::Check;

// What vtkRaystageMapper::UploadVolume computed before vtkRaystageScalars:
// GetComponent per tuple, floats (doubles for the types float cannot hold: double,
// 32- and 64-bit integers), their finite range, then normalisation to float.
std::vector<float> LegacyNormalised(vtkDataArray* array, bool magnitude, int component, double range[2])
{
  const bool wide = vtkRaystageScalars::NeedsDoublePrecision(array);
  std::vector<double> values(array->GetNumberOfTuples());
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    double v = 0.0;
    for (int c = 0; magnitude && c < array->GetNumberOfComponents(); ++c)
    {
      v += array->GetComponent(i, c) * array->GetComponent(i, c);
    }
    values[i] = magnitude ? std::sqrt(v) : array->GetComponent(i, component);
    values[i] = wide ? values[i] : static_cast<double>(static_cast<float>(values[i]));
  }
  range[0] = std::numeric_limits<double>::max();
  range[1] = std::numeric_limits<double>::lowest();
  for (double v : values)
  {
    if (std::isfinite(v))
    {
      range[0] = std::min(range[0], static_cast<double>(v));
      range[1] = std::max(range[1], static_cast<double>(v));
    }
  }
  if (range[0] > range[1])
  {
    range[0] = range[1] = 0.0;
  }
  const double scale = range[1] > range[0] ? 1.0 / (range[1] - range[0]) : 0.0;
  std::vector<float> normalised(values.size());
  for (size_t i = 0; i < values.size(); ++i)
  {
    const double v = (values[i] - range[0]) * scale;
    normalised[i] = std::isfinite(values[i]) && std::isfinite(v) ? static_cast<float>(v) : 0.0f;
  }
  return normalised;
}

// A 3-component array of `count` tuples with values of every sign and size.
template <typename ArrayT>
vtkSmartPointer<ArrayT> MakeArray(vtkIdType count, double lo, double hi)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName("values");
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(count);
  for (vtkIdType i = 0; i < count * 3; ++i)
  {
    const double t = std::fmod(0.618034 * static_cast<double>(i * 7 + 3), 1.0);
    array->SetValue(i, static_cast<typename ArrayT::ValueType>(lo + t * (hi - lo)));
  }
  return array;
}

// Bitwise equality of Read/ReadNormalised with the legacy code, every mode.
int CheckType(vtkDataArray* array, const char* type)
{
  int failures = 0;
  for (int mode : { vtkRaystageScalars::MAGNITUDE, vtkRaystageScalars::COMPONENT })
  {
    for (int component = 0; component < (mode == vtkRaystageScalars::MAGNITUDE ? 1 : 3); ++component)
    {
      double legacyRange[2], range[2];
      const std::vector<float> legacy =
        LegacyNormalised(array, mode == vtkRaystageScalars::MAGNITUDE, component, legacyRange);
      const std::vector<float> values =
        vtkRaystageScalars::ReadNormalised(array, mode, component, range);
      const std::vector<double> exact = vtkRaystageScalars::Read(array, mode, component);
      bool same = values.size() == legacy.size() && range[0] == legacyRange[0] &&
        range[1] == legacyRange[1] &&
        std::memcmp(values.data(), legacy.data(), values.size() * sizeof(float)) == 0;
      for (vtkIdType i = 0; same && mode == vtkRaystageScalars::COMPONENT && i < 50; ++i)
      {
        same = exact[i] == array->GetComponent(i, component);
      }
      failures += Check(same,
        std::string(type) + (mode == vtkRaystageScalars::MAGNITUDE ? " magnitude" : " component ") +
          (mode == vtkRaystageScalars::MAGNITUDE ? "" : std::to_string(component)) +
          ": bit-identical to the mapper's reading, range [" + std::to_string(range[0]) + ", " +
          std::to_string(range[1]) + "]");
    }
  }
  return failures;
}

int TestTypes()
{
  const vtkIdType n = 10000;
  int failures = 0;
  failures += CheckType(MakeArray<vtkUnsignedCharArray>(n, 0, 255), "uint8");
  failures += CheckType(MakeArray<vtkShortArray>(n, -32000, 32000), "int16");
  failures += CheckType(MakeArray<vtkFloatArray>(n, -1e6, 3e5), "float");
  failures += CheckType(MakeArray<vtkDoubleArray>(n, -1e-3, 1e-2), "double");
  return failures;
}

int TestNonFinite()
{
  vtkNew<vtkDoubleArray> array;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double v : { 2.0, nan, -inf, 6.0, inf, 4.0, 1e300 })
  {
    array->InsertNextValue(v);
  }
  double range[2];
  const std::vector<float> values =
    vtkRaystageScalars::ReadNormalised(array, vtkRaystageScalars::NO_VECTOR_MODE, 0, range);
  // Doubles are ranged and normalised in double: 1e300 is the top of the range (it was Inf
  // when they were read as floats), and 2, 4 and 6 all become 0 against it.
  const std::vector<float> expected = { 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f };
  int failures = Check(range[0] == 2.0 && range[1] == 1e300 && values == expected,
    "NaN/Inf: range [" + std::to_string(range[0]) + ", " + std::to_string(range[1]) +
      "], normalised to 0");
  double doubleRange[2];
  vtkRaystageScalars::FiniteRange(vtkRaystageScalars::Read(array, -1, 0), doubleRange);
  failures += Check(doubleRange[0] == 2.0 && doubleRange[1] == 1e300, "finite range of doubles");
  vtkNew<vtkFloatArray> none;
  none->InsertNextValue(std::numeric_limits<float>::quiet_NaN());
  vtkRaystageScalars::ReadNormalised(none, -1, 0, range);
  failures += Check(range[0] == 0.0 && range[1] == 0.0, "no finite value: range (0, 0)");
  return failures;
}

vtkSmartPointer<vtkImageData> MakeImage(int nx, int ny, int nz, int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  image->AllocateScalars(VTK_FLOAT, components);
  image->GetPointData()->GetScalars()->SetName("values");
  image->GetPointData()->GetScalars()->Fill(1.0);
  return image;
}

// Select() on the image's point scalars (or cell data) with a vector mode.
std::string SelectError(vtkImageData* image, int vectorMode, int component,
  int scalarMode = VTK_SCALAR_MODE_DEFAULT)
{
  std::string error;
  vtkDataArray* array = vtkRaystageScalars::Select(
    image, scalarMode, VTK_GET_ARRAY_BY_ID, 0, nullptr, vectorMode, component, error);
  return array ? std::string("(selected)") : error;
}

int ExpectError(const std::string& what, const std::string& error, const std::string& expected)
{
  return Check(error == expected, what + ": \"" + error + "\"");
}

int TestErrors()
{
  int failures = 0;
  vtkNew<vtkImageData> empty;
  failures += ExpectError("empty image", SelectError(empty, -1, 0),
    "Raystage: the input image is empty (0 x 0 x 0 points, extent 0 -1 0 -1 0 -1); nothing is "
    "drawn.");
  failures += ExpectError("2D image", SelectError(MakeImage(5, 5, 1, 1), -1, 0),
    "Raystage renders 3D images; the input has dimensions 5 x 5 x 1.");
  vtkNew<vtkImageData> noScalars;
  noScalars->SetDimensions(4, 4, 4);
  failures += ExpectError(
    "no scalars", SelectError(noScalars, -1, 0), "Raystage: the input has no point scalars to render.");
  vtkNew<vtkStringArray> names;
  names->SetName("names");
  names->SetNumberOfValues(64);
  noScalars->GetPointData()->AddArray(names);
  failures += ExpectError("only a string array", SelectError(noScalars, -1, 0),
    "Raystage: the input has no numeric point array to render; not numbers: 'names' "
    "(vtkStringArray). Add a numeric point array (e.g. with vtkArrayCalculator) and choose it.");
  vtkNew<vtkImageData> cells;
  cells->SetDimensions(4, 4, 4);
  vtkNew<vtkFloatArray> cellValues;
  cellValues->SetName("density");
  cellValues->SetNumberOfTuples(cells->GetNumberOfCells());
  cells->GetCellData()->SetScalars(cellValues);
  failures += ExpectError("cell data", SelectError(cells, -1, 0),
    "Raystage renders point data; 'density' is cell data.");
  vtkNew<vtkImageData> bits;
  bits->SetDimensions(4, 4, 4);
  vtkNew<vtkBitArray> bitValues;
  bitValues->SetNumberOfTuples(64);
  bits->GetPointData()->SetScalars(bitValues);
  failures += ExpectError("bit array", SelectError(bits, -1, 0),
    "Raystage: bit arrays are not supported; convert to unsigned char.");
  auto vectors = MakeImage(4, 4, 4, 3);
  failures += ExpectError("3 components, no vector mode", SelectError(vectors, -1, 0),
    "Raystage: the scalars have 3 components; choose a component or the magnitude (VectorMode).");
  failures += ExpectError("missing component", SelectError(vectors, vtkRaystageScalars::COMPONENT, 3),
    "Raystage: component 3 does not exist in an array of 3 components.");
  failures += ExpectError("component 2 of 3", SelectError(vectors, vtkRaystageScalars::COMPONENT, 2), "(selected)");
  failures += ExpectError("magnitude of 3", SelectError(vectors, vtkRaystageScalars::MAGNITUDE, 0), "(selected)");
  failures += ExpectError("one component", SelectError(MakeImage(2, 2, 2, 1), -1, 0), "(selected)");
  return failures;
}

bool SameRanges(const raystage::BlockMinMaxGrid* grid, const raystage::BlockMinMaxGrid& reference)
{
  auto same = [](const std::vector<raystage::ValueRange>& a,
                const std::vector<raystage::ValueRange>& b) {
    return a.size() == b.size() &&
      std::equal(a.begin(), a.end(), b.begin(),
        [](const raystage::ValueRange& p, const raystage::ValueRange& q) {
          return p.Min == q.Min && p.Max == q.Max;
        });
  };
  return grid && same(grid->GetValueRanges(), reference.GetValueRanges()) &&
    same(grid->GetGradientMagnitudeRanges(), reference.GetGradientMagnitudeRanges());
}

// The grids of the normalised copy (the way before), as vtkRaystageVisibleBlocks builds them.
raystage::BlockMinMaxGrid GridOfCopy(vtkDataArray* array, int mode, int component,
  const double range[2], const int dims[3], const double* differenceToGradient)
{
  double given[2] = { range[0], range[1] };
  const std::vector<float> values = vtkRaystageScalars::ReadNormalised(array, mode, component, given, true);
  raystage::BlockGridOptions options;
  options.BlockSize = vtkRaystageVisibleBlocks::BlockSize;
  options.GradientMagnitude = differenceToGradient != nullptr;
  for (int r = 0; options.GradientMagnitude && r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      options.GradientTransform[c][r] = static_cast<float>(differenceToGradient[3 * r + c]);
    }
  }
  return raystage::BlockMinMaxGrid::Build(values.data(), glm::ivec3(dims[0], dims[1], dims[2]), options);
}

// vtkRaystageVisibleBlocks reads the array a slab at a time: its value and gradient grids
// equal those of the whole normalised copy bit for bit; the gradient grid follows the array's
// modifications; bad input is refused.
int CheckGridsFromArray(vtkDataArray* array, const char* type)
{
  const int dims[3] = { 23, 19, 37 }; // not multiples of the block size
  const double transform[9] = { 11.0, 0.5, 0.0, -1.0, 9.0, 0.25, 0.0, 2.0, 18.0 };
  const std::vector<float> opacity(4, 1.0f);
  const double identity[2] = { 1.0, 0.0 };
  int failures = 0;
  for (int mode : { vtkRaystageScalars::MAGNITUDE, vtkRaystageScalars::COMPONENT })
  {
    double range[2];
    vtkRaystageScalars::FindFiniteRange(array, mode, 1, range);
    vtkRaystageVisibleBlocks blocks;
    bool ok = blocks.SetVolume(array, mode, 1, range, dims) &&
      SameRanges(blocks.GetGrid(), GridOfCopy(array, mode, 1, range, dims, nullptr)) &&
      !blocks.GetGradientGrid();
    blocks.ClassifyBy2D(opacity, 2, 2, identity, identity, transform);
    ok = ok && SameRanges(blocks.GetGradientGrid(), GridOfCopy(array, mode, 1, range, dims, transform));
    // New values in place: the gradient grid is rebuilt from them at the next use.
    array->SetComponent(dims[0] * dims[1] * 20 + 7, 1, array->GetComponent(0, 1) * 0.5);
    array->SetComponent(dims[0] * 3 + 5, 0, array->GetComponent(9, 0));
    array->Modified();
    blocks.ClassifyBy2D(opacity, 2, 2, identity, identity, transform);
    ok = ok && SameRanges(blocks.GetGradientGrid(), GridOfCopy(array, mode, 1, range, dims, transform));
    failures += Check(ok, std::string(type) + (mode == vtkRaystageScalars::MAGNITUDE ? " magnitude" : " component 1") +
        ": block grids from slabs of the array equal those of the normalised copy");
  }
  vtkRaystageVisibleBlocks blocks;
  const double range[2] = { 0.0, 1.0 };
  const int wrong[3] = { 23, 19, 36 };
  failures += Check(!blocks.SetVolume(nullptr, -1, 0, range, dims) &&
      !blocks.SetVolume(array, vtkRaystageScalars::MAGNITUDE, 0, range, wrong) && !blocks.HasVolume(),
    std::string(type) + ": no array or other dimensions refused");
  return failures;
}

int TestGridsFromArray()
{
  const vtkIdType n = 23 * 19 * 37;
  int failures = 0;
  failures += CheckGridsFromArray(MakeArray<vtkUnsignedCharArray>(n, 0, 255), "uint8");
  failures += CheckGridsFromArray(MakeArray<vtkShortArray>(n, -32000, 32000), "int16");
  auto floats = MakeArray<vtkFloatArray>(n, -1e6, 3e5);
  floats->SetComponent(100, 1, std::numeric_limits<float>::quiet_NaN());
  floats->SetComponent(2000, 1, -std::numeric_limits<float>::infinity());
  failures += CheckGridsFromArray(floats, "float with NaN/Inf");
  failures += CheckGridsFromArray(MakeArray<vtkDoubleArray>(n, 1e8, 1e8 + 1e-3), "double, offset 1e8");
  return failures;
}

// A 40^3 volume, 2 components: a ball in the magnitude, component 0 constant,
// NaN and Inf voxels in a corner (invisible as the mapper's lowest value).
vtkSmartPointer<vtkImageData> MakeBallVolume()
{
  const int n = 40;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  vtkNew<vtkFloatArray> values;
  values->SetName("field");
  values->SetNumberOfComponents(2);
  values->SetNumberOfTuples(n * n * n);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double r = std::sqrt(std::pow(i - 25.0, 2) + std::pow(j - 14.0, 2) + std::pow(k - 20.0, 2));
        const vtkIdType id = (static_cast<vtkIdType>(k) * n + j) * n + i;
        values->SetComponent(id, 0, 0.0);
        values->SetComponent(id, 1, std::max(0.0, 100.0 * (1.0 - r / 8.0)));
      }
    }
  }
  values->SetComponent(0, 1, std::numeric_limits<float>::quiet_NaN());
  values->SetComponent(1, 1, std::numeric_limits<float>::infinity());
  image->GetPointData()->SetScalars(values);
  return image;
}

int TestTightPlanes()
{
  auto image = MakeBallVolume();
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(10.0, 0.0);
  opacity->AddPoint(100.0, 0.5);

  // The shared path, as the filter's Tight documents it.
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  double range[2];
  vtkRaystageScalars::FindFiniteRange(scalars, vtkRaystageScalars::MAGNITUDE, 0, range);
  std::vector<float> table(vtkRaystageProxyGeometry::TightTableSize);
  opacity->GetTable(range[0], range[1], vtkRaystageProxyGeometry::TightTableSize, table.data());
  const double identity[2] = { 1.0, 0.0 };
  const std::vector<double> planes =
    vtkRaystageVisibleBlocks::ComputeTightPlanes(scalars, vtkRaystageScalars::MAGNITUDE, 0, range,
      image->GetDimensions(), vtkRaystageBlockRule::Table1D, table, identity);

  vtkNew<vtkRaystageProxyGeometry> tight;
  tight->SetInputData(image);
  tight->TightOn();
  tight->SetOpacityFunction(opacity);
  tight->SetVectorMode(vtkRaystageProxyGeometry::MAGNITUDE);
  tight->Update();
  vtkNew<vtkDoubleArray> planeArray;
  planeArray->SetNumberOfComponents(4);
  for (double p : planes)
  {
    planeArray->InsertNextValue(p);
  }
  vtkNew<vtkRaystageProxyGeometry> byPlanes;
  byPlanes->SetInputData(image);
  byPlanes->SetTexturePlanes(planeArray);
  byPlanes->Update();

  vtkPoints* a = tight->GetOutput()->GetPoints();
  vtkPoints* b = byPlanes->GetOutput()->GetPoints();
  bool same = a && b && a->GetNumberOfPoints() == b->GetNumberOfPoints() && a->GetNumberOfPoints() > 0;
  for (vtkIdType i = 0; same && i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    same = p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
  }
  const double* bounds = tight->GetOutput()->GetBounds();
  // The ball spans x in [17, 33], y in [6, 22]; blocks of 8 and the 26-DOP around them.
  const bool small = bounds[0] >= 8.0 && bounds[1] <= 39.0 && bounds[2] >= 0.0 && bounds[3] <= 32.0 &&
    bounds[1] - bounds[0] < 30.0;
  std::printf("tight bounds x [%g, %g] y [%g, %g] z [%g, %g], %zu planes, %lld points\n", bounds[0],
    bounds[1], bounds[2], bounds[3], bounds[4], bounds[5], planes.size() / 4,
    static_cast<long long>(a ? a->GetNumberOfPoints() : 0));
  int failures = Check(same, "filter's Tight (magnitude) = shared visible-blocks planes");
  failures += Check(small, "the hull bounds the ball, not the NaN/Inf corner");

  // Component 0 is constant zero: nothing visible, the proxy is empty.
  tight->SetVectorMode(vtkRaystageProxyGeometry::COMPONENT);
  tight->Update();
  failures += Check(tight->GetOutput()->GetNumberOfPoints() == 0, "component 0 (all zero): empty proxy");
  return failures;
}
} // namespace

int TestRaystageScalars(int, char*[])
{
  return raystage_checks::RunTest(
    { TestTypes, TestNonFinite, TestErrors, TestTightPlanes, TestGridsFromArray }, "PASSED");
}
