// VTK-HeaderTest-Exclude: vtkRaystageGradientOpacityTable.cxx
#include "vtkRaystageGradientOpacityTable.h"

#include "vtkRaystageFunctionTables.h"
#include "vtkRaystageVolumeTexture.h"
#include "vtkRaystageVolumeUpload.h"

#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

namespace
{
// The function a row reads, or nullptr where the property has none for it.
vtkPiecewiseFunction* RowFunction(vtkVolumeProperty* property, int function)
{
  return property->HasGradientOpacity(function) ? property->GetGradientOpacity(function) : nullptr;
}

vtkMTimeType FunctionsTime(vtkVolumeProperty* property, int count)
{
  vtkMTimeType time = property->GetMTime();
  for (int i = 0; i < count; ++i)
  {
    vtkPiecewiseFunction* function = RowFunction(property, i);
    time = function ? std::max(time, function->GetMTime()) : time;
  }
  return time;
}

// The ranges the rows span: one component's data range, or each component's.
void ComponentRanges(const vtkRaystageResourceContext& context, double ranges[4][2])
{
  const vtkRaystageVolumeFormat& format = context.Volume->GetFormat();
  for (int i = 0; i < 4; ++i)
  {
    const double* range =
      format.Components > 1 ? format.ComponentRange[i] : context.Volume->GetDataRange();
    ranges[i][0] = range[0];
    ranges[i][1] = range[1];
  }
}
} // namespace

bool vtkRaystageGradientOpacityTable::IsUsed(vtkVolumeProperty* property, int components)
{
  if (!property || property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D)
  {
    return false;
  }
  const int count = components > 1 && property->GetIndependentComponents() ? components : 1;
  for (int i = 0; i < count; ++i)
  {
    if (property->HasGradientOpacity(i) && !property->GetDisableGradientOpacity(i))
    {
      return true;
    }
  }
  return false;
}

void vtkRaystageGradientOpacityTable::BuildRow(
  int row, vtkVolumeProperty* property, int function, const double range[2])
{
  float* out = this->Table.data() + Size * row;
  vtkPiecewiseFunction* opacity = RowFunction(property, function);
  const double width = range[1] - range[0];
  if (!opacity)
  {
    std::fill(out, out + Size, 1.f);
    return;
  }
  // The stock table: the function over [0, a quarter of the range] (1 for a constant volume).
  vtkRaystageFunctionTables::Sample(opacity, 0.0, width > 0 ? 0.25 * width : 0.25, Size, out);
  for (int i = 0; i < Size; ++i)
  {
    out[i] = std::isfinite(out[i]) ? std::min(1.f, std::max(0.f, out[i])) : 0.f;
  }
}

bool vtkRaystageGradientOpacityTable::Update(vtkOpenGLRenderWindow* window,
  vtkVolumeProperty* property, const double ranges[Rows][2], int components)
{
  const int independent = property->GetIndependentComponents() && components > 1 ? 1 : 0;
  const vtkMTimeType time = FunctionsTime(property, independent ? Rows : 1);
  bool same = this->IsReady() && time <= this->BuildTime &&
    independent == this->BuiltIndependent && components == this->BuiltComponents;
  for (int i = 0; i < Rows; ++i)
  {
    same = same && ranges[i][0] == this->BuiltRanges[i][0] && ranges[i][1] == this->BuiltRanges[i][1];
  }
  if (same)
  {
    return false;
  }
  this->Table.assign(static_cast<size_t>(Size) * Rows, 1.f);
  for (int row = 0; row < Rows; ++row)
  {
    if (row < components && (independent || row == 0))
    {
      this->BuildRow(row, property, independent ? row : 0, ranges[row]);
    }
    this->BuiltRanges[row][0] = ranges[row][0];
    this->BuiltRanges[row][1] = ranges[row][1];
  }
  this->ResetTexture(window);
  this->Texture->Create2DFromRaw(Size, Rows, 1, VTK_FLOAT, this->Table.data());
  this->BuildTime = time;
  this->BuiltIndependent = independent;
  this->BuiltComponents = components;
  ++this->Version;
  return true;
}

double vtkRaystageGradientOpacityTable::Lookup(int row, double u) const
{
  if (this->Table.empty() || row < 0 || row >= Rows)
  {
    return 1.0;
  }
  const double x = std::min(1.0, std::max(0.0, u)) * (Size - 1);
  const int i = std::min(Size - 2, static_cast<int>(x));
  const float* values = this->Table.data() + Size * row;
  return values[i] + (x - i) * (values[i + 1] - values[i]);
}

void vtkRaystageGradientOpacityTable::Bind(vtkShaderProgram* program, vtkImageData* image)
{
  this->BindTexture(program, "in_gradientOpacity");
  program->SetUniformf("in_gradientOpacitySize", static_cast<float>(Size));
  int dims[3];
  image->GetDimensions(dims);
  const double* spacing = image->GetSpacing();
  const double mean = (std::abs(spacing[0]) + std::abs(spacing[1]) + std::abs(spacing[2])) / 3.0;
  float step[3], axes[3];
  for (int a = 0; a < 3; ++a)
  {
    // One stock cell step (1 / (n - 1) of its texel coordinates) in Raystage's t.
    step[a] = dims[a] > 1 ? static_cast<float>(dims[a] / ((dims[a] - 1.0) * (dims[a] - 1.0))) : 0.f;
    // A flat axis has no difference (its samples clamp to the one layer).
    axes[a] = spacing[a] != 0 ? static_cast<float>(2.0 * mean / std::abs(spacing[a])) : 0.f;
  }
  program->SetUniform3f("in_gradientOpacityCellStep", step);
  program->SetUniform3f("in_gradientOpacityAxes", axes);
}

void vtkRaystageGradientOpacityTable::Release(vtkWindow* window)
{
  this->vtkRaystageResource::Release(window);
  this->BuildTime = 0;
}

bool vtkRaystageGradientOpacityTable::Prepare(const vtkRaystageResourceContext& context)
{
  if (!context.Property || !context.Volume)
  {
    return false;
  }
  double ranges[Rows][2];
  ComponentRanges(context, ranges);
  this->Update(context.Window, context.Property, ranges, context.Volume->GetFormat().Components);
  return true;
}

void vtkRaystageGradientOpacityTable::Bind(
  vtkShaderProgram* program, const vtkRaystageResourceContext& context)
{
  this->Bind(program, context.Image);
}
