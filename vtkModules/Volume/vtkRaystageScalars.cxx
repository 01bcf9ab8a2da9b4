#include "vtkRaystageScalars.h"

#include "vtkAbstractMapper.h"
#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkAbstractArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

namespace
{
// Fills out[i - first] with one value of tuple i in [first, first + count):
// a component or the magnitude.
struct ReadWorker
{
  template <typename ArrayT, typename T>
  void operator()(ArrayT* array, bool magnitude, int component, vtkIdType first,
    vtkIdType count, T* out) const
  {
    const auto tuples = vtk::DataArrayTupleRange(array, first, first + count);
    const int components = array->GetNumberOfComponents();
    vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const auto tuple = tuples[i];
        if (!magnitude)
        {
          out[i] = static_cast<T>(static_cast<double>(tuple[component]));
          continue;
        }
        double sum = 0.0;
        for (int c = 0; c < components; ++c)
        {
          const double v = static_cast<double>(tuple[c]);
          sum += v * v;
        }
        out[i] = static_cast<T>(std::sqrt(sum));
      }
    });
  }
};

// Tuples [first, first + count) of `scalars` as T into out (as ReadValues).
template <typename T>
void ReadTuples(vtkDataArray* scalars, int vectorMode, int vectorComponent, vtkIdType first,
  vtkIdType count, T* out)
{
  const bool magnitude = vtkRaystageScalars::ReadsMagnitude(scalars, vectorMode);
  const int component = vtkRaystageScalars::ReadComponent(scalars, vectorMode, vectorComponent);
  if (!magnitude && (component < 0 || component >= scalars->GetNumberOfComponents()))
  {
    std::fill(out, out + count, T(0)); // CheckArray() refuses this case
    return;
  }
  ReadWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(
        scalars, worker, magnitude, component, first, count, out))
  {
    worker(scalars, magnitude, component, first, count, out); // any other array, through doubles
  }
}

template <typename T>
std::vector<T> ReadValues(vtkDataArray* scalars, int vectorMode, int vectorComponent)
{
  if (!scalars)
  {
    return {};
  }
  std::vector<T> values(scalars->GetNumberOfTuples());
  ReadTuples(scalars, vectorMode, vectorComponent, 0, scalars->GetNumberOfTuples(), values.data());
  return values;
}

// Threaded [min, max] of the finite values.
template <typename T>
struct FiniteRangeFunctor
{
  const std::vector<T>& Values;
  vtkSMPThreadLocal<std::array<double, 2>> Local;
  std::array<double, 2> Range{ { std::numeric_limits<double>::max(),
    std::numeric_limits<double>::lowest() } };

  explicit FiniteRangeFunctor(const std::vector<T>& values)
    : Values(values)
  {
  }
  void Initialize() { this->Local.Local() = this->Range; }
  void operator()(vtkIdType begin, vtkIdType end)
  {
    std::array<double, 2>& range = this->Local.Local();
    for (vtkIdType i = begin; i < end; ++i)
    {
      const T v = this->Values[i];
      if (std::isfinite(v))
      {
        range[0] = std::min(range[0], static_cast<double>(v));
        range[1] = std::max(range[1], static_cast<double>(v));
      }
    }
  }
  void Reduce()
  {
    for (const std::array<double, 2>& range : this->Local)
    {
      this->Range[0] = std::min(this->Range[0], range[0]);
      this->Range[1] = std::max(this->Range[1], range[1]);
    }
  }
};

template <typename T>
void ComputeFiniteRange(const std::vector<T>& values, double range[2])
{
  FiniteRangeFunctor<T> functor(values);
  vtkSMPTools::For(0, static_cast<vtkIdType>(values.size()), functor);
  range[0] = functor.Range[0];
  range[1] = functor.Range[1];
  if (range[0] > range[1])
  {
    range[0] = range[1] = 0.0;
  }
}

// The finite range of the values (as T) read a chunk at a time: [max, lowest]
// when none is finite.
template <typename T>
std::array<double, 2> ChunkedFiniteRange(vtkDataArray* scalars, int vectorMode, int component)
{
  constexpr vtkIdType Chunk = 1 << 20;
  const vtkIdType tuples = scalars->GetNumberOfTuples();
  std::vector<T> chunk;
  std::array<double, 2> range{ { std::numeric_limits<double>::max(),
    std::numeric_limits<double>::lowest() } };
  for (vtkIdType first = 0; first < tuples; first += Chunk)
  {
    chunk.resize(std::min(Chunk, tuples - first));
    ReadTuples(
      scalars, vectorMode, component, first, static_cast<vtkIdType>(chunk.size()), chunk.data());
    FiniteRangeFunctor<T> functor(chunk);
    vtkSMPTools::For(0, static_cast<vtkIdType>(chunk.size()), functor);
    range[0] = std::min(range[0], functor.Range[0]);
    range[1] = std::max(range[1], functor.Range[1]);
  }
  return range;
}

// [min, max] of one component of an integer array in its own type (all its
// values are finite). vtkDataArray::GetRange takes about 55 ns a value here
// (57 s for a 1024^3 unsigned char array); this loop about 1 ns.
template <typename ArrayT>
std::array<vtk::GetAPIType<ArrayT>, 2> TypedRange(ArrayT* array, int component)
{
  using T = vtk::GetAPIType<ArrayT>;
  const auto tuples = vtk::DataArrayTupleRange(array);
  vtkSMPThreadLocal<std::array<T, 2>> local(
    std::array<T, 2>{ std::numeric_limits<T>::max(), std::numeric_limits<T>::lowest() });
  vtkSMPTools::For(0, tuples.size(), [&](vtkIdType begin, vtkIdType end) {
    std::array<T, 2>& found = local.Local();
    T lo = found[0], hi = found[1];
    for (vtkIdType i = begin; i < end; ++i)
    {
      const T v = tuples[i][component];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    found = { lo, hi };
  });
  std::array<T, 2> range{ std::numeric_limits<T>::max(), std::numeric_limits<T>::lowest() };
  for (const std::array<T, 2>& found : local)
  {
    range[0] = std::min(range[0], found[0]);
    range[1] = std::max(range[1], found[1]);
  }
  return range;
}

// The range of one component of an integer array as doubles.
struct IntegerRangeWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, int component, double range[2]) const
  {
    const auto found = TypedRange(array, component);
    range[0] = static_cast<double>(found[0]);
    range[1] = static_cast<double>(found[1]);
  }
};

using Integer64Types = vtkTypeList::Create<long, unsigned long, long long, unsigned long long>;

// Integers of type T stored in (or read from) a normalisation's signed or unsigned pair.
template <typename T>
void StoreIntegers(T low, T high, vtkRaystageScalars::Normalisation& out)
{
  out.Unsigned = !std::is_signed<T>::value;
  if (out.Unsigned)
  {
    out.UnsignedLow = static_cast<vtkTypeUInt64>(low);
    out.UnsignedHigh = static_cast<vtkTypeUInt64>(high);
  }
  else
  {
    out.Low = static_cast<vtkTypeInt64>(low);
    out.High = static_cast<vtkTypeInt64>(high);
  }
}

template <typename T>
T LowOf(const vtkRaystageScalars::Normalisation& n)
{
  return n.Unsigned ? static_cast<T>(n.UnsignedLow) : static_cast<T>(n.Low);
}

// The exact [min, max] of one component of a 64-bit integer array.
struct Integer64RangeWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, int component, vtkRaystageScalars::Normalisation& out) const
  {
    const auto found = TypedRange(array, component);
    StoreIntegers(found[0], found[1], out);
  }
};

// a - b as double, exact while it fits in 53 bits (the subtraction is done in
// the unsigned type, where it cannot overflow).
template <typename T>
double ExactDifference(T a, T b)
{
  using U = typename std::make_unsigned<T>::type;
  return a >= b ? static_cast<double>(static_cast<U>(static_cast<U>(a) - static_cast<U>(b)))
                : -static_cast<double>(static_cast<U>(static_cast<U>(b) - static_cast<U>(a)));
}

// out[i] = (value of tuple first + i - Low) * scale, the subtraction in integers.
struct ExactNormaliseWorker
{
  template <typename ArrayT, typename Out>
  void operator()(ArrayT* array, int component, const vtkRaystageScalars::Normalisation& n,
    double scale, vtkIdType first, vtkIdType count, Out* out) const
  {
    using T = vtk::GetAPIType<ArrayT>;
    const T low = LowOf<T>(n);
    const auto tuples = vtk::DataArrayTupleRange(array, first, first + count);
    vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        out[i] = static_cast<Out>(ExactDifference<T>(tuples[i][component], low) * scale);
      }
    });
  }
};

// The doubles that name an exact integer range: the nearest ones, the upper one
// a step up where both are the same double.
void NameIntegerRange(const vtkRaystageScalars::Normalisation& n, double range[2])
{
  range[0] = n.Unsigned ? static_cast<double>(n.UnsignedLow) : static_cast<double>(n.Low);
  range[1] = n.Unsigned ? static_cast<double>(n.UnsignedHigh) : static_cast<double>(n.High);
  const bool wider = n.Unsigned ? n.UnsignedHigh > n.UnsignedLow : n.High > n.Low;
  if (wider && !(range[1] > range[0]))
  {
    range[1] = std::nextafter(range[0], std::numeric_limits<double>::infinity());
  }
}

// The integers of a double (rounded, saturated to T's range).
template <typename T>
T IntegerOf(double v)
{
  const double lowest = static_cast<double>(std::numeric_limits<T>::lowest());
  const double past = std::is_signed<T>::value ? -lowest : 18446744073709551616.0; // 2^63, 2^64
  if (!(v > lowest))
  {
    return std::numeric_limits<T>::lowest();
  }
  return v >= past ? std::numeric_limits<T>::max() : static_cast<T>(std::round(v));
}

// A range that does not name the array's own: its integers (pieces sharing a range).
void IntegersOfRange(const double range[2], vtkRaystageScalars::Normalisation& n)
{
  if (n.Unsigned)
  {
    StoreIntegers(IntegerOf<vtkTypeUInt64>(range[0]), IntegerOf<vtkTypeUInt64>(range[1]), n);
  }
  else
  {
    StoreIntegers(IntegerOf<vtkTypeInt64>(range[0]), IntegerOf<vtkTypeInt64>(range[1]), n);
  }
}

// The exact range of one component of a 64-bit integer array into n; false for other arrays.
bool FindInteger64Range(vtkDataArray* scalars, int component, vtkRaystageScalars::Normalisation& n)
{
  return vtkRaystageScalars::IsInteger64(scalars) &&
    vtkArrayDispatch::DispatchByValueType<Integer64Types>::Execute(
      scalars, Integer64RangeWorker{}, component, n);
}

// Why there are no scalars: the point arrays that hold no numbers, if any.
std::string NoScalarsMessage(vtkImageData* image)
{
  vtkPointData* points = image ? image->GetPointData() : nullptr;
  std::string others;
  for (int i = 0; points && i < points->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = points->GetAbstractArray(i);
    if (array && !vtkDataArray::SafeDownCast(array))
    {
      others += std::string(others.empty() ? "" : ", ") + "'" +
        (array->GetName() ? array->GetName() : "(unnamed)") + "' (" + array->GetClassName() + ")";
    }
  }
  if (others.empty())
  {
    return "Raystage: the input has no point scalars to render.";
  }
  return "Raystage: the input has no numeric point array to render; not numbers: " + others +
    ". Add a numeric point array (e.g. with vtkArrayCalculator) and choose it.";
}

// "%g, %g, %g" of three doubles.
std::string Triple(const double v[3])
{
  char text[96];
  std::snprintf(text, sizeof(text), "%g, %g, %g", v[0], v[1], v[2]);
  return text;
}

std::array<double, 2> ReadFiniteRange(vtkDataArray* scalars, int vectorMode, int component)
{
  return vtkRaystageScalars::NeedsDoublePrecision(scalars)
    ? ChunkedFiniteRange<double>(scalars, vectorMode, component)
    : ChunkedFiniteRange<float>(scalars, vectorMode, component);
}
} // namespace

vtkDataArray* vtkRaystageScalars::Select(vtkImageData* image, int scalarMode,
  int arrayAccessMode, int arrayId, const char* arrayName, int vectorMode, int vectorComponent,
  std::string& error)
{
  error = CheckImage(image);
  if (!error.empty())
  {
    return nullptr;
  }
  int cellFlag = 0;
  vtkDataArray* scalars =
    vtkAbstractMapper::GetScalars(image, scalarMode, arrayAccessMode, arrayId, arrayName, cellFlag);
  vtkAbstractArray* named = arrayName && *arrayName
    ? image->GetPointData()->GetAbstractArray(arrayName)
    : nullptr;
  if (!scalars && named && !vtkDataArray::SafeDownCast(named))
  {
    error = std::string("Raystage: the point array '") + arrayName + "' is a " +
      named->GetClassName() + ", not numbers; choose a numeric point array.";
    return nullptr;
  }
  error = CheckArray(image, scalars, cellFlag != 0, vectorMode, vectorComponent);
  return error.empty() ? scalars : nullptr;
}

std::string vtkRaystageScalars::CheckImage(vtkImageData* image)
{
  if (!image)
  {
    return "Raystage: there is no input image.";
  }
  int dims[3];
  image->GetDimensions(dims);
  if (image->GetNumberOfPoints() == 0)
  {
    const int* e = image->GetExtent();
    return "Raystage: the input image is empty (" + std::to_string(std::max(dims[0], 0)) + " x " +
      std::to_string(std::max(dims[1], 0)) + " x " + std::to_string(std::max(dims[2], 0)) +
      " points, extent " + std::to_string(e[0]) + " " + std::to_string(e[1]) + " " +
      std::to_string(e[2]) + " " + std::to_string(e[3]) + " " + std::to_string(e[4]) + " " +
      std::to_string(e[5]) + "); nothing is drawn.";
  }
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    return "Raystage renders 3D images; the input has dimensions " + std::to_string(dims[0]) +
      " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + ".";
  }
  return CheckGeometry(image);
}

// The limits: see the header. The mapper composes its matrices in double; the
// shader holds its matrices and step lengths in float.
std::string vtkRaystageScalars::CheckBounds(vtkImageData* image, const double bounds[6])
{
  if (std::all_of(bounds, bounds + 6, [](double b) { return std::isfinite(b); }))
  {
    return std::string();
  }
  const double* o = image ? image->GetOrigin() : bounds;
  const double* s = image ? image->GetSpacing() : bounds;
  return "Raystage: the image's bounds are not finite (origin " + std::to_string(o[0]) + ", " +
    std::to_string(o[1]) + ", " + std::to_string(o[2]) + "; spacing " + std::to_string(s[0]) +
    ", " + std::to_string(s[1]) + ", " + std::to_string(s[2]) + "); nothing is drawn.";
}

std::string vtkRaystageScalars::CheckGeometry(vtkImageData* image)
{
  if (!image)
  {
    return {};
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    return {}; // CheckImage's to report
  }
  const double* spacing = image->GetSpacing();
  const double* origin = image->GetOrigin();
  double largest = 0.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double extent = std::abs(spacing[axis]) * (dims[axis] - 1);
    if (!std::isfinite(extent) || extent == 0.0 || !std::isfinite(origin[axis]))
    {
      return {};
    }
    largest = std::max(largest, extent);
    if (extent < 1e-32 || extent > 1e36)
    {
      return "Raystage: the image's spacing (" + Triple(spacing) +
        ") makes a box that the GPU's single precision cannot hold (each axis must span 1e-32 "
        "to 1e36 world units); rescale the spacing (e.g. vtkImageChangeInformation's "
        "SpacingScale) and the opacity unit distance with it. Nothing is drawn.";
    }
    if (extent < 1e-12 * std::abs(origin[axis]))
    {
      return "Raystage: the image's origin (" + Triple(origin) +
        ") is so far from 0 that double precision cannot place its samples (spacing " +
        Triple(spacing) + ": the box spans less than 1e-12 of the origin); move the origin "
        "towards 0 (e.g. vtkImageChangeInformation). Nothing is drawn.";
    }
  }
  if (largest < 1e-19)
  {
    return "Raystage: the image's spacing (" + Triple(spacing) +
      ") makes a box smaller than 1e-19 world units, which a VTK camera cannot show (its near "
      "clipping plane stays 1e-20 or further from it); scale the spacing up (e.g. "
      "vtkImageChangeInformation's SpacingScale) and the opacity unit distance with it. "
      "Nothing is drawn.";
  }
  return {};
}

std::string vtkRaystageScalars::CheckArray(vtkImageData* image, vtkDataArray* scalars,
  bool cellData, int vectorMode, int vectorComponent)
{
  if (!scalars)
  {
    return NoScalarsMessage(image);
  }
  const std::string name = scalars->GetName() ? scalars->GetName() : "";
  if (cellData)
  {
    return "Raystage renders point data; '" + name + "' is cell data.";
  }
  if (image && scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    return "Raystage renders point data; '" + name + "' is not a point array of the image.";
  }
  if (scalars->GetDataType() == VTK_BIT)
  {
    return "Raystage: bit arrays are not supported; convert to unsigned char.";
  }
  const int components = scalars->GetNumberOfComponents();
  if (components > 1 && vectorMode == NO_VECTOR_MODE)
  {
    return "Raystage: the scalars have " + std::to_string(components) +
      " components; choose a component or the magnitude (VectorMode).";
  }
  if (vectorMode == COMPONENT && (vectorComponent >= components || vectorComponent < 0))
  {
    return "Raystage: component " + std::to_string(vectorComponent) +
      " does not exist in an array of " + std::to_string(components) + " components.";
  }
  return {};
}

bool vtkRaystageScalars::ReadsMagnitude(vtkDataArray* scalars, int vectorMode)
{
  return scalars && scalars->GetNumberOfComponents() > 1 && vectorMode == MAGNITUDE;
}

int vtkRaystageScalars::ReadComponent(vtkDataArray* scalars, int vectorMode, int vectorComponent)
{
  const bool several = scalars && scalars->GetNumberOfComponents() > 1;
  return several && vectorMode != MAGNITUDE ? vectorComponent : 0;
}

std::vector<double> vtkRaystageScalars::Read(
  vtkDataArray* scalars, int vectorMode, int vectorComponent)
{
  return ReadValues<double>(scalars, vectorMode, vectorComponent);
}

std::vector<float> vtkRaystageScalars::ReadFloat(
  vtkDataArray* scalars, int vectorMode, int vectorComponent)
{
  return ReadValues<float>(scalars, vectorMode, vectorComponent);
}

void vtkRaystageScalars::FiniteRange(const std::vector<float>& values, double range[2])
{
  ComputeFiniteRange(values, range);
}

void vtkRaystageScalars::FiniteRange(const std::vector<double>& values, double range[2])
{
  ComputeFiniteRange(values, range);
}

void vtkRaystageScalars::Normalise(std::vector<float>& values, const double range[2])
{
  const double lo = range[0];
  const double scale = range[1] > lo ? 1.0 / (range[1] - lo) : 0.0;
  vtkSMPTools::For(0, static_cast<vtkIdType>(values.size()), [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const float v = values[i];
      values[i] = std::isfinite(v) ? static_cast<float>((v - lo) * scale) : 0.0f;
    }
  });
}

bool vtkRaystageScalars::HasFiniteValue(vtkDataArray* scalars, int vectorMode, int vectorComponent)
{
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    return false;
  }
  const std::array<double, 2> found = ReadFiniteRange(scalars, vectorMode, vectorComponent);
  return found[0] <= found[1];
}

bool vtkRaystageScalars::NeedsDoublePrecision(vtkDataArray* scalars)
{
  // Types float cannot hold exactly: a large offset with a small range (1e6 + [0, 1e-3])
  // would collapse to one value, and doubles past 3.4e38 would become Inf.
  const int type = scalars ? scalars->GetDataType() : VTK_FLOAT;
  return type == VTK_DOUBLE || type == VTK_INT || type == VTK_UNSIGNED_INT ||
    type == VTK_LONG || type == VTK_UNSIGNED_LONG || type == VTK_LONG_LONG ||
    type == VTK_UNSIGNED_LONG_LONG || type == VTK_ID_TYPE;
}

void vtkRaystageScalars::FindFiniteRange(
  vtkDataArray* scalars, int vectorMode, int vectorComponent, double range[2])
{
  range[0] = range[1] = 0.0;
  if (!scalars || scalars->GetNumberOfTuples() == 0)
  {
    return;
  }
  if (ReadsMagnitude(scalars, vectorMode))
  {
    const std::array<double, 2> found = ReadFiniteRange(scalars, vectorMode, vectorComponent);
    if (found[0] <= found[1])
    {
      range[0] = found[0];
      range[1] = found[1];
    }
    return;
  }
  const int component = ReadComponent(scalars, vectorMode, vectorComponent);
  if (component < 0 || component >= scalars->GetNumberOfComponents())
  {
    return;
  }
  // One component: its values are exact in float unless NeedsDoublePrecision,
  // so the range of the array's values is the range of what is uploaded.
  // Integers are all finite: one typed pass finds their range.
  const int type = scalars->GetDataType();
  Normalisation exact;
  if (type == VTK_FLOAT || type == VTK_DOUBLE)
  {
    scalars->GetFiniteRange(range, component);
  }
  else if (FindInteger64Range(scalars, component, exact))
  {
    NameIntegerRange(exact, range);
  }
  else if (!vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Integrals>::Execute(
             scalars, IntegerRangeWorker{}, component, range))
  {
    scalars->GetRange(range, component);
  }
  if (!(range[0] <= range[1]))
  {
    range[0] = range[1] = 0.0;
  }
}

double vtkRaystageScalars::Normalisation::Width() const
{
  if (!this->ExactIntegers)
  {
    return this->Range[1] - this->Range[0];
  }
  return this->Unsigned ? ExactDifference(this->UnsignedHigh, this->UnsignedLow)
                        : ExactDifference(this->High, this->Low);
}

bool vtkRaystageScalars::IsInteger64(vtkDataArray* scalars)
{
  const int type = scalars ? scalars->GetDataType() : VTK_FLOAT;
  return scalars && scalars->GetDataTypeSize() == 8 &&
    (type == VTK_LONG || type == VTK_UNSIGNED_LONG || type == VTK_LONG_LONG ||
      type == VTK_UNSIGNED_LONG_LONG || type == VTK_ID_TYPE);
}

vtkRaystageScalars::Normalisation vtkRaystageScalars::FindNormalisation(
  vtkDataArray* scalars, int vectorMode, int vectorComponent, const double range[2])
{
  Normalisation normalisation;
  std::copy(range, range + 2, normalisation.Range);
  // Below 2^53 every 64-bit integer is a double: the double path is exact.
  constexpr double Exact = 9007199254740992.0;
  const int component = ReadComponent(scalars, vectorMode, vectorComponent);
  if (!scalars || !IsInteger64(scalars) || ReadsMagnitude(scalars, vectorMode) ||
    component < 0 || component >= scalars->GetNumberOfComponents() ||
    !(std::max(std::abs(range[0]), std::abs(range[1])) >= Exact))
  {
    return normalisation;
  }
  Normalisation exact = normalisation;
  if (!FindInteger64Range(scalars, component, exact))
  {
    return normalisation; // an array class the dispatch does not know: through doubles
  }
  double named[2];
  NameIntegerRange(exact, named);
  if (named[0] != range[0] || named[1] != range[1])
  {
    IntegersOfRange(range, exact); // a range given for the array, not its own
  }
  exact.ExactIntegers = true;
  return exact;
}

void vtkRaystageScalars::ReadNormalisedTuples(vtkDataArray* scalars, int vectorMode,
  int vectorComponent, const double range[2], vtkIdType first, vtkIdType count, float* out)
{
  ReadNormalisedTuples(scalars, vectorMode, vectorComponent,
    FindNormalisation(scalars, vectorMode, vectorComponent, range), first, count, out);
}

void vtkRaystageScalars::ReadNormalisedTuples(vtkDataArray* scalars, int vectorMode,
  int vectorComponent, const Normalisation& normalisation, vtkIdType first, vtkIdType count,
  float* out)
{
  const double* range = normalisation.Range;
  const double lo = range[0];
  const double scale = range[1] > lo ? 1.0 / (range[1] - lo) : 0.0;
  if (normalisation.ExactIntegers)
  {
    const double width = normalisation.Width();
    vtkArrayDispatch::DispatchByValueType<Integer64Types>::Execute(scalars,
      ExactNormaliseWorker{}, ReadComponent(scalars, vectorMode, vectorComponent), normalisation,
      width > 0 ? 1.0 / width : 0.0, first, count, out);
    return;
  }
  if (!NeedsDoublePrecision(scalars))
  {
    ReadTuples(scalars, vectorMode, vectorComponent, first, count, out);
    vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const float v = out[i];
        out[i] = std::isfinite(v) ? static_cast<float>((v - lo) * scale) : 0.0f;
      }
    });
    return;
  }
  // Range and normalisation in double; only the values in [0,1] become float.
  std::vector<double> wide(count);
  ReadTuples(scalars, vectorMode, vectorComponent, first, count, wide.data());
  vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const double v = (wide[i] - lo) * scale;
      out[i] = std::isfinite(wide[i]) && std::isfinite(v) ? static_cast<float>(v) : 0.0f;
    }
  });
}

std::vector<double> vtkRaystageScalars::ReadRelative(vtkDataArray* scalars, int vectorMode,
  int vectorComponent, const Normalisation& normalisation)
{
  const double* range = normalisation.Range;
  if (!normalisation.ExactIntegers)
  {
    std::vector<double> values = Read(scalars, vectorMode, vectorComponent);
    for (double& v : values)
    {
      v -= range[0];
    }
    return values;
  }
  std::vector<double> values(scalars->GetNumberOfTuples());
  const double width = normalisation.Width();
  vtkArrayDispatch::DispatchByValueType<Integer64Types>::Execute(scalars, ExactNormaliseWorker{},
    ReadComponent(scalars, vectorMode, vectorComponent), normalisation,
    width > 0 ? (range[1] - range[0]) / width : 0.0, vtkIdType(0),
    static_cast<vtkIdType>(values.size()), values.data());
  return values;
}

std::vector<float> vtkRaystageScalars::ReadNormalised(vtkDataArray* scalars, int vectorMode,
  int vectorComponent, double range[2], bool rangeGiven)
{
  if (!scalars)
  {
    return {};
  }
  if (!rangeGiven)
  {
    FindFiniteRange(scalars, vectorMode, vectorComponent, range);
  }
  std::vector<float> values(scalars->GetNumberOfTuples());
  ReadNormalisedTuples(scalars, vectorMode, vectorComponent,
    FindNormalisation(scalars, vectorMode, vectorComponent, range), 0,
    static_cast<vtkIdType>(values.size()), values.data());
  return values;
}
