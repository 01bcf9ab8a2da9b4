#include "vtkRaystageReferenceUtilities.h"

#include "vtkRaystageFunctionTables.h"
#include "vtkRaystageScalars.h"

#include "ReferenceComponents.h"
#include "ReferenceRayTrace.h"
#include "ReferenceTransferFunction2D.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

namespace vtkRaystageReferenceUtilities
{
glm::dmat4 ToGlm(vtkMatrix4x4* matrix)
{
  glm::dmat4 m(1.0);
  if (matrix)
  {
    for (int r = 0; r < 4; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        m[c][r] = matrix->GetElement(r, c);
      }
    }
  }
  return m;
}

bool ToFloatImage(vtkImageData* image, raystage::FloatImage& out)
{
  out = raystage::FloatImage();
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  int dims[3];
  if (!scalars)
  {
    return false;
  }
  image->GetDimensions(dims);
  const int components = scalars->GetNumberOfComponents();
  if (dims[2] != 1 || (components != 3 && components != 4) ||
    scalars->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    return false;
  }
  const double scale = scalars->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0 / 255.0 : 1.0;
  out = raystage::FloatImage(dims[0], dims[1]);
  for (vtkIdType p = 0; p < scalars->GetNumberOfTuples(); ++p)
  {
    for (int c = 0; c < 4; ++c)
    {
      out.Pixels[4 * p + c] =
        c < components ? static_cast<float>(scale * scalars->GetComponent(p, c)) : 1.0f;
    }
  }
  return true;
}

vtkSmartPointer<vtkImageData> ToImageData(const raystage::FloatImage& image)
{
  auto result = vtkSmartPointer<vtkImageData>::New();
  result->SetDimensions(image.Width, image.Height, 1);
  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(image.Width) * image.Height);
  std::copy(image.Pixels.begin(), image.Pixels.end(), rgba->GetPointer(0));
  result->GetPointData()->SetScalars(rgba);
  return result;
}

vtkSmartPointer<vtkImageData> ToImageDataRGB8(
  const std::vector<unsigned char>& rgb, int width, int height)
{
  auto result = vtkSmartPointer<vtkImageData>::New();
  result->SetDimensions(width, height, 1);
  vtkNew<vtkUnsignedCharArray> pixels;
  pixels->SetName("RGB");
  pixels->SetNumberOfComponents(3);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  std::copy_n(rgb.begin(), std::min<std::size_t>(rgb.size(), 3 * static_cast<std::size_t>(width) * height),
    pixels->GetPointer(0));
  result->GetPointData()->SetScalars(pixels);
  return result;
}

bool ReadFramebuffer(vtkRenderWindow* window, raystage::FloatImage& out)
{
  out = raystage::FloatImage();
  if (!window)
  {
    return false;
  }
  const int* size = window->GetSize();
  vtkNew<vtkFloatArray> pixels;
  if (size[0] <= 0 || size[1] <= 0 ||
    !window->GetRGBAPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels))
  {
    return false;
  }
  out = raystage::FloatImage(size[0], size[1]);
  if (pixels->GetNumberOfValues() != static_cast<vtkIdType>(out.Pixels.size()))
  {
    out = raystage::FloatImage();
    return false;
  }
  std::copy_n(pixels->GetPointer(0), out.Pixels.size(), out.Pixels.begin());
  return true;
}

raystage::ReferenceCamera MakeCamera(
  vtkCamera* camera, int width, int height, vtkMatrix4x4* textureToWorld)
{
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  return raystage::ReferenceCamera::FromWorldToClip(width, height,
    ToGlm(camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1)), ToGlm(textureToWorld));
}

namespace
{
// Dependent RGBA: the values the stock mapper reads (8/16-bit texels over the type's
// maximum, floats as they are, the rest over [lo, hi]); the opacity component's
// as the data value its table (over [lo, hi]) is read at.
void DirectValues(int type, double lo, double hi, bool opacity, std::vector<double>& values)
{
  const double divisor = type == VTK_UNSIGNED_CHAR ? VTK_UNSIGNED_CHAR_MAX
    : (type == VTK_CHAR || type == VTK_SIGNED_CHAR) ? VTK_SIGNED_CHAR_MAX
    : type == VTK_UNSIGNED_SHORT                    ? VTK_UNSIGNED_SHORT_MAX
    : type == VTK_SHORT                             ? VTK_SHORT_MAX
    : type == VTK_FLOAT                             ? 1.0
                                                    : 0.0;
  const double width = hi > lo ? hi - lo : 1.0;
  for (double& v : values)
  {
    const double x = divisor > 0.0 ? v / divisor : (v - lo) / width;
    v = opacity ? lo + std::min(std::max(x, 0.0), 1.0) * (hi - lo) : x;
  }
}
} // namespace

bool MakeTransferFunction(
  vtkVolumeProperty* property, raystage::ReferenceTransferFunction& out, std::string& error)
{
  return MakeTransferFunction(
    property, 0, property ? property->GetScalarOpacityUnitDistance(0) : 1.0, out, error);
}

bool MakeTransferFunction(vtkVolumeProperty* property, int component, double unitDistance,
  raystage::ReferenceTransferFunction& out, std::string& error, double offset)
{
  vtkPiecewiseFunction* opacity = property ? property->GetScalarOpacity(component) : nullptr;
  const bool rgb = property && property->GetColorChannels(component) == 3;
  vtkColorTransferFunction* color = rgb ? property->GetRGBTransferFunction(component) : nullptr;
  vtkPiecewiseFunction* gray =
    property && !rgb ? property->GetGrayTransferFunction(component) : nullptr;
  if (!opacity || (!color && !gray))
  {
    error = "the volume property has no scalar opacity or colour function";
    return false;
  }
  const double* opacityRange = opacity->GetRange();
  const double* colorRange = color ? color->GetRange() : gray->GetRange();
  const double lo = std::min(opacityRange[0], colorRange[0]);
  double hi = std::max(opacityRange[1], colorRange[1]);
  if (!(hi > lo))
  {
    hi = lo + 1.0; // as vtkRaystageMapper: a single point still gives a constant table
  }
  const int n = TransferFunctionTableSize;
  std::vector<double> colors(3 * n), alphas(n);
  if (color)
  {
    vtkRaystageFunctionTables::Sample(color, lo, hi, n, colors.data());
  }
  else
  {
    vtkRaystageFunctionTables::Sample(gray, lo, hi, n, alphas.data()); // scratch for the grays
    for (int i = 0; i < n; ++i)
    {
      colors[3 * i] = colors[3 * i + 1] = colors[3 * i + 2] = alphas[i];
    }
  }
  vtkRaystageFunctionTables::Sample(opacity, lo, hi, n, alphas.data());
  std::vector<glm::dvec4> table(n);
  for (int i = 0; i < n; ++i)
  {
    table[i] = glm::dvec4(colors[3 * i], colors[3 * i + 1], colors[3 * i + 2],
      std::isfinite(alphas[i]) ? std::min(1.0, std::max(0.0, alphas[i])) : 0.0);
  }
  const bool usable = unitDistance > 0.0 && std::isfinite(unitDistance);
  out = raystage::ReferenceTransferFunction(
    lo - offset, hi - offset, table, usable ? unitDistance : 1.0);
  return true;
}

bool DrawsAllComponents(vtkDataArray* scalars, vtkVolumeProperty* property, int vectorMode)
{
  const int n = scalars ? scalars->GetNumberOfComponents() : 1;
  if (!property || n < 2 || n > 4)
  {
    return false;
  }
  return property->GetIndependentComponents() ? vectorMode == vtkRaystageScalars::NO_VECTOR_MODE
                                              : (n == 2 || n == 4);
}

std::unique_ptr<raystage::ReferenceClassifier> MakeComponentClassifier(
  vtkDataArray* scalars, const int dimensions[3], vtkVolumeProperty* property, std::string& error)
{
  const int n = scalars->GetNumberOfComponents();
  const bool independent = property->GetIndependentComponents() != 0;
  const auto mode = independent ? raystage::ReferenceComponentMode::Independent
    : (n == 4 ? raystage::ReferenceComponentMode::DependentRGBA
              : raystage::ReferenceComponentMode::LuminanceAlpha);
  std::vector<raystage::ReferenceComponent> components(n);
  for (int c = 0; c < n; ++c)
  {
    raystage::ReferenceComponent& component = components[c];
    std::vector<double> values = vtkRaystageScalars::Read(scalars, vtkRaystageScalars::COMPONENT, c);
    double range[2];
    vtkRaystageScalars::FiniteRange(values, range);
    component.Lo = range[0];
    component.Hi = range[1];
    if (mode == raystage::ReferenceComponentMode::DependentRGBA)
    {
      DirectValues(scalars->GetDataType(), component.Lo, component.Hi, c == 3, values);
    }
    component.Values = raystage::ReferenceVolume(
      glm::ivec3(dimensions[0], dimensions[1], dimensions[2]), std::move(values));
    component.Weight = property->GetComponentWeight(c);
    // Dependent components share component 0's functions; the opacity reads its own unit distance.
    if (!MakeTransferFunction(property, independent ? c : 0,
          property->GetScalarOpacityUnitDistance(c), component.Function, error))
    {
      return nullptr;
    }
  }
  std::unique_ptr<raystage::ReferenceClassifier> classifier(
    new raystage::ReferenceComponentClassifier(mode, std::move(components)));
  error = classifier->Check();
  return error.empty() ? std::move(classifier) : nullptr;
}

namespace
{
// The 2D function's point scalars as RGBA texels (false unless 4 components a texel).
bool ReadFunction2D(vtkImageData* function, raystage::ReferenceFunction2D& out)
{
  vtkDataArray* rgba = function ? function->GetPointData()->GetScalars() : nullptr;
  int dims[3] = { 0, 0, 0 };
  if (function)
  {
    function->GetDimensions(dims);
  }
  if (!rgba || rgba->GetNumberOfComponents() != 4 ||
    rgba->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    return false;
  }
  out.Width = dims[0];
  out.Height = dims[1];
  out.Texels.resize(static_cast<std::size_t>(dims[0]) * dims[1]);
  for (vtkIdType i = 0; i < rgba->GetNumberOfTuples(); ++i)
  {
    out.Texels[i] = glm::dvec4(rgba->GetComponent(i, 0), rgba->GetComponent(i, 1),
      rgba->GetComponent(i, 2), rgba->GetComponent(i, 3));
  }
  return true;
}
} // namespace

std::unique_ptr<raystage::ReferenceClassifier> MakeTransferFunction2DClassifier(
  vtkImageData* image, std::vector<double> values, vtkVolumeProperty* property,
  double opacityDistance, std::string& error)
{
  raystage::ReferenceFunction2D function;
  if (!property || !ReadFunction2D(property->GetTransferFunction2D(), function))
  {
    error = "the volume property has no RGBA 2D transfer function";
    return nullptr;
  }
  if (!image->GetDirectionMatrix()->IsIdentity())
  {
    error = "the reference reads 2D transfer functions on axis-aligned images only";
    return nullptr;
  }
  double range[2];
  vtkRaystageScalars::FiniteRange(values, range);
  int dims[3];
  image->GetDimensions(dims);
  const double* s = image->GetSpacing();
  std::unique_ptr<raystage::ReferenceClassifier> classifier(
    new raystage::ReferenceTransferFunction2DClassifier(
      raystage::ReferenceVolume(glm::ivec3(dims[0], dims[1], dims[2]), std::move(values)),
      range[0], range[1], glm::dvec3(s[0], s[1], s[2]), std::move(function), opacityDistance));
  error = classifier->Check();
  return error.empty() ? std::move(classifier) : nullptr;
}

raystage::ReferenceVolume MakeVolume(
  const int dimensions[3], vtkDataArray* scalars, bool magnitude, int component)
{
  const int mode = magnitude ? vtkRaystageScalars::MAGNITUDE : vtkRaystageScalars::COMPONENT;
  return raystage::ReferenceVolume(glm::ivec3(dimensions[0], dimensions[1], dimensions[2]),
    vtkRaystageScalars::Read(scalars, mode, component));
}
} // namespace vtkRaystageReferenceUtilities

namespace
{
double FieldValue(vtkTable* table, const char* name, int component)
{
  vtkDataArray* array = table->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 && component < array->GetNumberOfComponents()
    ? array->GetComponent(0, component)
    : 0.0;
}

raystage::RayLattice LatticeOf(vtkTable* trace, const double dataRange[2], double earlyRayTermination)
{
  raystage::RayLattice lattice;
  for (int c = 0; c < 3; ++c)
  {
    lattice.Origin[c] = FieldValue(trace, "Origin", c);
    lattice.Step[c] = FieldValue(trace, "Step", c);
  }
  lattice.StepWorld = FieldValue(trace, "StepWorld", 0);
  lattice.Offset = FieldValue(trace, "Offset", 0);
  lattice.FirstStep = static_cast<int>(FieldValue(trace, "FirstStep", 0));
  lattice.LastStep = static_cast<int>(FieldValue(trace, "LastStep", 0));
  lattice.Steps = static_cast<int>(FieldValue(trace, "LatticeSteps", 0));
  lattice.EarlyRayTermination = earlyRayTermination;
  lattice.DataRange[0] = dataRange[0];
  lattice.DataRange[1] = dataRange[1];
  return lattice;
}

void AddColumn(vtkTable* table, const char* name, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> column;
  column->SetName(name);
  column->SetNumberOfValues(table->GetNumberOfRows());
  for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
  {
    column->SetValue(row, row < static_cast<vtkIdType>(values.size()) ? values[row] : 0.0);
  }
  table->AddColumn(column);
}

void AddField(vtkTable* table, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  table->GetFieldData()->AddArray(array);
}

std::vector<glm::dvec4> GpuAccumulated(vtkTable* trace)
{
  std::vector<glm::dvec4> acc(static_cast<std::size_t>(trace->GetNumberOfRows()));
  const char* names[4] = { "AccumulatedR", "AccumulatedG", "AccumulatedB", "AccumulatedA" };
  for (int c = 0; c < 4; ++c)
  {
    vtkDataArray* column = vtkDataArray::SafeDownCast(trace->GetColumnByName(names[c]));
    for (std::size_t k = 0; column && k < acc.size(); ++k)
    {
      acc[k][c] = column->GetTuple1(static_cast<vtkIdType>(k));
    }
  }
  return acc;
}
// The reference at the GPU trace's rows, by lattice index: samples the GPU
// skipped as empty add nothing, so the reference after them is the reference at
// the next one taken. Stops where the reference has no such sample (then shorter).
void AlignToGpuRows(vtkTable* gpuTrace, const raystage::RayTrace& reference,
  std::vector<glm::dvec4>& accumulated, std::vector<double>& scalar)
{
  vtkDataArray* index = vtkDataArray::SafeDownCast(gpuTrace->GetColumnByName("Index"));
  const int first = reference.Samples.empty() ? 0 : reference.Samples.front().Index;
  for (vtkIdType row = 0; index && row < index->GetNumberOfTuples(); ++row)
  {
    const long k = static_cast<long>(index->GetTuple1(row)) - first;
    if (k < 0 || k >= static_cast<long>(reference.Samples.size()))
    {
      break;
    }
    accumulated.push_back(reference.Samples[k].Accumulated);
    scalar.push_back(reference.Samples[k].Value);
  }
}
} // namespace

int vtkRaystageReferenceUtilities::CompareRayTrace(vtkTable* gpuTrace,
  const raystage::ReferenceVolume& volume, vtkVolumeProperty* property, const double dataRange[2],
  double earlyRayTermination, double tolerance, std::string& error)
{
  raystage::ReferenceTransferFunction tf;
  if (!gpuTrace || !gpuTrace->GetColumnByName("AccumulatedA") ||
    !MakeTransferFunction(property, tf, error))
  {
    error = error.empty() ? "CompareRayTrace: no GPU trace table" : error;
    return -2;
  }
  const raystage::RayTrace reference =
    raystage::TraceReferenceRay(volume, tf, LatticeOf(gpuTrace, dataRange, earlyRayTermination));
  if (!reference.Error.empty())
  {
    error = reference.Error;
    return -2;
  }
  std::vector<glm::dvec4> referenceAcc;
  std::vector<double> scalar;
  AlignToGpuRows(gpuTrace, reference, referenceAcc, scalar);
  double largest = 0.0;
  const int differing = raystage::FirstDifferingSample(GpuAccumulated(gpuTrace), referenceAcc, tolerance, &largest);
  AddColumn(gpuTrace, "ReferenceScalar", scalar);
  const char* names[4] = { "ReferenceAccumulatedR", "ReferenceAccumulatedG",
    "ReferenceAccumulatedB", "ReferenceAccumulatedA" };
  for (int c = 0; c < 4; ++c)
  {
    std::vector<double> channel;
    for (const glm::dvec4& acc : referenceAcc)
    {
      channel.push_back(acc[c]);
    }
    AddColumn(gpuTrace, names[c], channel);
  }
  std::vector<double> differs(static_cast<std::size_t>(gpuTrace->GetNumberOfRows()), 0.0);
  for (std::size_t k = differing < 0 ? differs.size() : static_cast<std::size_t>(differing);
       k < differs.size(); ++k)
  {
    differs[k] = 1.0;
  }
  AddColumn(gpuTrace, "DiffersFromReference", differs);
  AddField(gpuTrace, "FirstDifferingSample", differing);
  AddField(gpuTrace, "LargestDifference", largest);
  AddField(gpuTrace, "Tolerance", tolerance);
  return differing;
}
