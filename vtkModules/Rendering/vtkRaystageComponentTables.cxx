// VTK-HeaderTest-Exclude: vtkRaystageComponentTables.cxx
#include "vtkRaystageComponentTables.h"

#include "vtkRaystageFunctionTables.h"
#include "vtkRaystageVolumeTexture.h"
#include "vtkRaystageVolumeUpload.h"

#include "vtkColorTransferFunction.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

namespace
{
float ClampedUnit(double v)
{
  return std::isfinite(v) ? static_cast<float>(std::min(std::max(v, 0.0), 1.0)) : 0.f;
}

// The latest change of the functions rows are built from.
vtkMTimeType FunctionsTime(vtkVolumeProperty* property, int count)
{
  vtkMTimeType time = property->GetMTime();
  for (int i = 0; i < count; ++i)
  {
    time = std::max(time, property->GetScalarOpacity(i)->GetMTime());
    time = std::max(time,
      property->GetColorChannels(i) == 3 ? property->GetRGBTransferFunction(i)->GetMTime()
                                         : property->GetGrayTransferFunction(i)->GetMTime());
  }
  return time;
}
// What the stock mapper reads a dependent RGBA component of range [lo, hi] as: the
// texel as OpenGL normalises it (8/16-bit integers over their type's maximum, floats
// as they are), or the value normalised over its range for the types it converts
// on the CPU (double, 32/64-bit integers). Returned as x = n * scale + shift of
// Raystage's normalised n = (v - lo) / (hi - lo).
void DirectValueMap(int type, const double range[2], float& scale, float& shift)
{
  double divisor = 0.0; // 0: normalised over the range
  switch (type)
  {
    case VTK_UNSIGNED_CHAR:
      divisor = VTK_UNSIGNED_CHAR_MAX;
      break;
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      divisor = VTK_SIGNED_CHAR_MAX;
      break;
    case VTK_UNSIGNED_SHORT:
      divisor = VTK_UNSIGNED_SHORT_MAX;
      break;
    case VTK_SHORT:
      divisor = VTK_SHORT_MAX;
      break;
    case VTK_FLOAT:
      divisor = 1.0;
      break;
    default:
      break;
  }
  scale = divisor > 0 ? static_cast<float>((range[1] - range[0]) / divisor) : 1.f;
  shift = divisor > 0 ? static_cast<float>(range[0] / divisor) : 0.f;
}
} // namespace

void vtkRaystageComponentTables::BuildRow(int row, vtkVolumeProperty* property, int functions)
{
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(functions);
  const bool rgb = property->GetColorChannels(functions) == 3;
  vtkColorTransferFunction* color = rgb ? property->GetRGBTransferFunction(functions) : nullptr;
  vtkPiecewiseFunction* gray = rgb ? nullptr : property->GetGrayTransferFunction(functions);
  const double* opacityRange = opacity->GetRange();
  const double* colorRange = color ? color->GetRange() : gray->GetRange();
  double* range = this->Range[row];
  range[0] = std::min(opacityRange[0], colorRange[0]);
  range[1] = std::max(opacityRange[1], colorRange[1]);
  if (!(range[1] > range[0]))
  {
    range[1] = range[0] + 1.0;
  }
  std::vector<float> colors(3 * Size), alpha(Size);
  if (color)
  {
    vtkRaystageFunctionTables::Sample(color, range[0], range[1], Size, colors.data());
  }
  else
  {
    vtkRaystageFunctionTables::Sample(gray, range[0], range[1], Size, alpha.data());
    for (int i = 0; i < Size; ++i)
    {
      colors[3 * i] = colors[3 * i + 1] = colors[3 * i + 2] = alpha[i];
    }
  }
  vtkRaystageFunctionTables::Sample(opacity, range[0], range[1], Size, alpha.data());
  float* out = this->Table.data() + 4 * Size * row;
  for (int i = 0; i < Size; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[4 * i + c] = ClampedUnit(colors[3 * i + c]);
    }
    out[4 * i + 3] = ClampedUnit(alpha[i]);
  }
}

bool vtkRaystageComponentTables::Update(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property)
{
  const int independent = property->GetIndependentComponents() ? 1 : 0;
  const vtkMTimeType time = FunctionsTime(property, independent ? Rows : 1);
  if (this->IsReady() && time <= this->BuildTime && independent == this->BuiltIndependent)
  {
    return false;
  }
  this->Table.assign(4 * Size * Rows, 0.f);
  for (int row = 0; row < Rows; ++row)
  {
    this->BuildRow(row, property, independent ? row : 0);
    const double unit = property->GetScalarOpacityUnitDistance(row);
    this->UnitDistance[row] = unit > 0.0 && std::isfinite(unit) ? unit : 1.0;
    const double weight = property->GetComponentWeight(row);
    this->Weight[row] = std::isfinite(weight) ? weight : 0.0;
  }
  this->ResetTexture(window);
  this->Texture->Create2DFromRaw(Size, Rows, 4, VTK_FLOAT, this->Table.data());
  this->BuildTime = time;
  this->BuiltIndependent = independent;
  ++this->Version;
  return true;
}

void vtkRaystageComponentTables::ValueToTable(
  int row, const double componentRange[2], double out[2]) const
{
  // normalised n -> u = (lo + n (hi - lo) - rowLo) / rowWidth
  const double width = this->Range[row][1] - this->Range[row][0];
  out[0] = (componentRange[1] - componentRange[0]) / width;
  out[1] = (componentRange[0] - this->Range[row][0]) / width;
}

void vtkRaystageComponentTables::Bind(
  vtkShaderProgram* program, const vtkRaystageVolumeFormat& format)
{
  this->BindTexture(program, "in_componentTables");
  float toTable[Rows][2];
  float unit[Rows], weight[Rows], directScale[Rows], directShift[Rows];
  for (int row = 0; row < Rows; ++row)
  {
    DirectValueMap(
      format.SourceType, format.ComponentRange[row], directScale[row], directShift[row]);
    double map[2];
    this->ValueToTable(row, format.ComponentRange[row], map);
    toTable[row][0] = static_cast<float>(map[0]);
    toTable[row][1] = static_cast<float>(map[1]);
    unit[row] = static_cast<float>(this->UnitDistance[row]);
    weight[row] = static_cast<float>(this->Weight[row]);
  }
  program->SetUniform2fv("in_componentToTable", Rows, toTable);
  program->SetUniformf("in_componentTableSize", static_cast<float>(Size));
  program->SetUniform4f("in_componentUnitDistance", unit);
  program->SetUniform4f("in_componentWeight", weight);
  program->SetUniformi("in_numberOfComponents", format.Components);
  program->SetUniform4f("in_directScale", directScale);
  program->SetUniform4f("in_directShift", directShift);
}

void vtkRaystageComponentTables::Release(vtkWindow* window)
{
  this->vtkRaystageResource::Release(window);
  this->BuildTime = 0;
}

bool vtkRaystageComponentTables::Prepare(const vtkRaystageResourceContext& context)
{
  this->Update(context.Window, context.Property);
  return true;
}

void vtkRaystageComponentTables::Bind(
  vtkShaderProgram* program, const vtkRaystageResourceContext& context)
{
  this->Bind(program, context.Volume->GetFormat());
}
