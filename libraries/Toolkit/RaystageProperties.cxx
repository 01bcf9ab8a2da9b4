#include "RaystageProperties.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace raystage_toolkit
{
namespace
{
// ParaView's approximate cell length: the diagonal over the cube root of the cell count.
double ApproximateCellLength(vtkImageData* image)
{
  double bounds[6];
  image->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  const double cells = std::max<double>(1.0, static_cast<double>(image->GetNumberOfCells()));
  return diagonal > 0 ? diagonal / std::cbrt(cells) : 1.0;
}
} // namespace

vtkSmartPointer<vtkVolumeProperty> MakeProperty(
  vtkColorTransferFunction* color, vtkPiecewiseFunction* opacity, double unitDistance)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(unitDistance);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

vtkSmartPointer<vtkVolumeProperty> MakeProperty(double lo, double hi, double unitDistance)
{
  auto at = [&](double f) { return lo + f * (hi - lo); };
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(at(0.0), 0.1, 0.2, 0.8);
  color->AddRGBPoint(at(0.45), 0.2, 0.8, 0.3);
  color->AddRGBPoint(at(0.7), 0.9, 0.8, 0.2);
  color->AddRGBPoint(at(1.0), 0.9, 0.1, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(at(0.0), 0.0);
  opacity->AddPoint(at(0.3), 0.0);
  opacity->AddPoint(at(0.5), 0.3);
  opacity->AddPoint(at(0.75), 0.6);
  opacity->AddPoint(at(1.0), 0.9);
  return MakeProperty(color, opacity, unitDistance);
}

vtkSmartPointer<vtkVolumeProperty> MakeSparseProperty(int n, double valueScale)
{
  const double s = valueScale;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0 * s, 0.2, 0.3, 0.9);
  color->AddRGBPoint(0.45 * s, 0.3, 0.7, 1.0);
  color->AddRGBPoint(0.7 * s, 1.0, 0.7, 0.2);
  color->AddRGBPoint(1.0 * s, 1.0, 0.25, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0 * s, 0.0);
  opacity->AddPoint(0.1 * s, 0.0);
  opacity->AddPoint(0.45 * s, 0.12);
  opacity->AddPoint(1.0 * s, 0.7);
  return MakeProperty(color, opacity, 2.0 * (n / 256.0));
}

vtkSmartPointer<vtkVolumeProperty> MakeParaViewLikeProperty(
  vtkImageData* image, std::string* description)
{
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range, 0);
  if (!(range[1] > range[0]))
  {
    range[1] = range[0] + 1.0;
  }
  vtkNew<vtkColorTransferFunction> color;
  color->SetColorSpaceToDiverging();
  color->AddRGBPoint(range[0], 0.231, 0.298, 0.753);
  color->AddRGBPoint(0.5 * (range[0] + range[1]), 0.865, 0.865, 0.865);
  color->AddRGBPoint(range[1], 0.706, 0.016, 0.150);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(range[0], 0.0);
  opacity->AddPoint(range[1], 1.0);
  const double unitDistance = ApproximateCellLength(image);
  if (description)
  {
    std::ostringstream s;
    s << "ParaView-like default: Cool to Warm over [" << range[0] << ", " << range[1]
      << "], opacity ramp 0 to 1, unit distance " << unitDistance
      << " (approximate cell length)";
    *description = s.str();
  }
  return MakeProperty(color, opacity, unitDistance);
}

vtkSmartPointer<vtkImageData> MakeTransferFunction2D(
  int width, int height, const TransferFunction2DFill& fill)
{
  auto function = vtkSmartPointer<vtkImageData>::New();
  function->SetDimensions(width, height, 1);
  function->AllocateScalars(VTK_FLOAT, 4);
  auto* rgba = vtkFloatArray::SafeDownCast(function->GetPointData()->GetScalars());
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      float c[4] = { 0, 0, 0, 0 };
      fill(i, j, c);
      rgba->SetTypedTuple(static_cast<vtkIdType>(j) * width + i, c);
    }
  }
  return function;
}
void SetUnitTransferFunction2D(vtkVolumeProperty* property, const UnitTransferFunction2DFill& fill)
{
  const int n = 256;
  auto function = MakeTransferFunction2D(n, n, [&](int i, int j, float rgba[4]) {
    double c[4] = { 0, 0, 0, 0 };
    fill(i / (n - 1.0), j / (n - 1.0), c);
    std::copy(c, c + 4, rgba);
  });
  function->SetSpacing(1.0 / n, 0.1 / n, 1.0);
  property->SetTransferFunction2D(function);
  property->SetTransferFunctionModeTo2D();
}
} // namespace raystage_toolkit
