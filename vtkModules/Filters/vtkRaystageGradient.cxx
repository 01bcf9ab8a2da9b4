#include "vtkRaystageGradient.h"

#include "vtkArrayDispatch.h"
#include "vtkCellData.h"
#include "vtkDataArrayRange.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstring>

vtkStandardNewMacro(vtkRaystageGradient);

namespace
{
// Central difference in the interior, one-sided on the boundary, zero on a
// flat axis; in index units (value difference per point step).
template <typename Range>
inline double IndexDerivative(const Range& values, vtkIdType p, int index, int count, vtkIdType stride)
{
  if (count < 2)
  {
    return 0.0;
  }
  if (index == 0)
  {
    return static_cast<double>(values[p + stride]) - static_cast<double>(values[p]);
  }
  if (index == count - 1)
  {
    return static_cast<double>(values[p]) - static_cast<double>(values[p - stride]);
  }
  return 0.5 * (static_cast<double>(values[p + stride]) - static_cast<double>(values[p - stride]));
}

struct GradientWorker
{
  // indexToWorld: world gradient = indexToWorld * index-space gradient.
  template <typename ArrayT>
  void operator()(ArrayT* scalars, const int dims[3], const double indexToWorld[3][3],
    vtkFloatArray* gradient, vtkFloatArray* magnitude) const
  {
    const auto values = vtk::DataArrayValueRange<1>(scalars);
    float* out = gradient->GetPointer(0);
    float* outMagnitude = magnitude ? magnitude->GetPointer(0) : nullptr;
    const int nx = dims[0], ny = dims[1], nz = dims[2];
    const vtkIdType strideY = nx;
    const vtkIdType strideZ = static_cast<vtkIdType>(nx) * ny;
    const vtkIdType rows = static_cast<vtkIdType>(ny) * nz;
    double m[3][3];
    std::memcpy(m, indexToWorld, sizeof(m));

    vtkSMPTools::For(0, rows, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType row = begin; row < end; ++row)
      {
        const int j = static_cast<int>(row % ny);
        const int k = static_cast<int>(row / ny);
        vtkIdType p = row * nx;
        for (int i = 0; i < nx; ++i, ++p)
        {
          const double d[3] = { IndexDerivative(values, p, i, nx, 1),
            IndexDerivative(values, p, j, ny, strideY), IndexDerivative(values, p, k, nz, strideZ) };
          double g[3];
          for (int a = 0; a < 3; ++a)
          {
            g[a] = m[a][0] * d[0] + m[a][1] * d[1] + m[a][2] * d[2];
            out[3 * p + a] = static_cast<float>(g[a]);
          }
          if (outMagnitude)
          {
            outMagnitude[p] = static_cast<float>(std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]));
          }
        }
      }
    });
  }
};

bool IsEmptyImage(vtkImageData* image)
{
  int extent[6];
  image->GetExtent(extent);
  return image->GetNumberOfPoints() <= 0 || extent[0] > extent[1] || extent[2] > extent[3] ||
    extent[4] > extent[5];
}

// True when the input array information names an array by the empty name.
bool NamesNoArray(vtkInformation* arrayInfo)
{
  return arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME()) &&
    !*arrayInfo->Get(vtkDataObject::FIELD_NAME());
}

const char* NameOf(vtkDataArray* array)
{
  return array->GetName() ? array->GetName() : "";
}

// Reports (as errors of self) why the scalars cannot be differentiated; true when they can.
bool CheckScalars(vtkObject* self, vtkImageData* input, vtkDataArray* scalars, int association)
{
  if (!scalars)
  {
    if (input->GetCellData()->GetScalars() || input->GetCellData()->GetNumberOfArrays() > 0)
    {
      vtkErrorWithObjectMacro(self,
        "No point scalars to take the gradient of (the input has only cell data; "
        "the gradient needs point data).");
    }
    else
    {
      vtkErrorWithObjectMacro(self, "No point scalars to take the gradient of.");
    }
    return false;
  }
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    vtkErrorWithObjectMacro(self, "The array \"" << NameOf(scalars)
                                  << "\" is not point data: the gradient needs point scalars.");
    return false;
  }
  if (scalars->GetDataType() == VTK_BIT)
  {
    vtkErrorWithObjectMacro(
      self, "Bit arrays are not supported: give the gradient numeric point scalars.");
    return false;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorWithObjectMacro(self, "The array \"" << NameOf(scalars) << "\" has "
                                  << scalars->GetNumberOfComponents()
                                  << " components: the gradient needs one-component scalars.");
    return false;
  }
  if (scalars->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorWithObjectMacro(self, "The array has " << scalars->GetNumberOfTuples() << " tuples for "
                                                   << input->GetNumberOfPoints() << " points.");
    return false;
  }
  return true;
}

// The result must not replace the scalars it is computed from.
bool CheckResultName(vtkObject* self, vtkDataArray* scalars, const char* name)
{
  if (scalars->GetName() && std::strcmp(scalars->GetName(), name) == 0)
  {
    vtkErrorWithObjectMacro(
      self, "ResultArrayName \"" << name << "\" is the name of the input scalars.");
    return false;
  }
  return true;
}

// world gradient = (direction * diag(spacing))^-T * index-space gradient.
// Reports (as an error of self) a singular map and returns false.
bool ComputeIndexToWorld(vtkObject* self, vtkImageData* input, double indexToWorld[3][3])
{
  double spacing[3];
  input->GetSpacing(spacing);
  vtkNew<vtkMatrix3x3> indexToPhysical;
  indexToPhysical->DeepCopy(input->GetDirectionMatrix());
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      indexToPhysical->SetElement(r, c, indexToPhysical->GetElement(r, c) * spacing[c]);
    }
  }
  const double determinant = indexToPhysical->Determinant();
  if (!std::isfinite(determinant) || std::abs(determinant) < 1e-300)
  {
    vtkErrorWithObjectMacro(self,
      "The image's direction matrix times its spacing is singular (zero spacing?): "
      "no gradient.");
    return false;
  }
  vtkNew<vtkMatrix3x3> inverse;
  vtkMatrix3x3::Invert(indexToPhysical, inverse);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      indexToWorld[r][c] = inverse->GetElement(c, r); // transpose
    }
  }
  return true;
}

vtkSmartPointer<vtkFloatArray> NewFloatArray(
  const char* name, int numberOfComponents, vtkIdType numberOfTuples)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(numberOfComponents);
  array->SetNumberOfTuples(numberOfTuples);
  return array;
}
} // namespace

//------------------------------------------------------------------------------
vtkRaystageGradient::vtkRaystageGradient()
{
  this->SetResultArrayName(vtkRaystageGradient::DefaultResultArrayName());
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkRaystageGradient::~vtkRaystageGradient()
{
  this->SetResultArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkRaystageGradient::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!inInfo || !outInfo || !outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()) ||
    !inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return 1;
  }
  int whole[6], extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  const bool empty = extent[0] > extent[1] || extent[2] > extent[3] || extent[4] > extent[5];
  if (!empty)
  {
    for (int a = 0; a < 3; ++a)
    {
      extent[2 * a] = std::max(extent[2 * a] - 1, whole[2 * a]);
      extent[2 * a + 1] = std::min(extent[2 * a + 1] + 1, whole[2 * a + 1]);
    }
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkRaystageGradient::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("The input and output must be vtkImageData.");
    return 0;
  }
  output->ShallowCopy(input);
  // From here on a problem is reported and the input passed through without the gradient.
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  if (IsEmptyImage(input))
  {
    vtkErrorMacro("The input image is empty: there is no gradient to compute.");
    return 1;
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
  if (!scalars && NamesNoArray(this->GetInputArrayInformation(0)))
  {
    // An empty name (what ParaView sets before it knows the input's arrays)
    // means the active point scalars.
    scalars = input->GetPointData()->GetScalars();
    association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  }
  const char* name = (this->ResultArrayName && *this->ResultArrayName)
    ? this->ResultArrayName
    : vtkRaystageGradient::DefaultResultArrayName();
  double indexToWorld[3][3];
  if (!CheckScalars(this, input, scalars, association) ||
    !CheckResultName(this, scalars, name) || !ComputeIndexToWorld(this, input, indexToWorld))
  {
    return 1;
  }

  int dims[3];
  input->GetDimensions(dims);
  vtkSmartPointer<vtkFloatArray> gradient = NewFloatArray(name, 3, numberOfPoints);
  vtkSmartPointer<vtkFloatArray> magnitude = this->ComputeMagnitude
    ? NewFloatArray(vtkRaystageGradient::MagnitudeArrayName(), 1, numberOfPoints)
    : vtkSmartPointer<vtkFloatArray>();
  GradientWorker worker;
  if (!vtkArrayDispatch::Dispatch::Execute(
        scalars, worker, dims, indexToWorld, gradient.Get(), magnitude.Get()))
  {
    worker(scalars, dims, indexToWorld, gradient.Get(), magnitude.Get()); // any other vtkDataArray
  }

  output->GetPointData()->AddArray(gradient);
  if (magnitude)
  {
    output->GetPointData()->AddArray(magnitude);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkRaystageGradient::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ResultArrayName: " << (this->ResultArrayName ? this->ResultArrayName : "(none)")
     << "\n";
  os << indent << "ComputeMagnitude: " << (this->ComputeMagnitude ? "On" : "Off") << "\n";
}
