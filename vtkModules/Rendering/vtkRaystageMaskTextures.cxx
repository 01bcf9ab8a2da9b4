// VTK-HeaderTest-Exclude: vtkRaystageMaskTextures.cxx
#include "vtkRaystageMaskTextures.h"

#include "vtkRaystageFunctionTables.h"
#include "vtkRaystageVolumeTexture.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace
{
vtkDataArray* MaskScalars(vtkImageData* mask)
{
  return mask ? mask->GetPointData()->GetScalars() : nullptr;
}

float Finite(double v)
{
  return std::isfinite(v) ? static_cast<float>(v) : 0.f;
}

// The latest change of the label functions (and component 0's, their default).
vtkMTimeType LabelFunctionsTime(vtkVolumeProperty* property)
{
  vtkMTimeType time = std::max(property->GetMTime(), property->GetScalarOpacity(0)->GetMTime());
  time = std::max(time, property->GetRGBTransferFunction(0)->GetMTime());
  for (int label : property->GetLabelMapLabels())
  {
    vtkColorTransferFunction* color = property->GetLabelColor(label);
    vtkPiecewiseFunction* opacity = property->GetLabelScalarOpacity(label);
    time = color ? std::max(time, color->GetMTime()) : time;
    time = opacity ? std::max(time, opacity->GetMTime()) : time;
  }
  return time;
}

// Label l's row: its colour and opacity (component 0's where it has none) over [lo, hi].
void LabelRow(vtkVolumeProperty* property, int label, const double range[2], float* out)
{
  const int n = vtkRaystageMaskTextures::TableSize;
  vtkColorTransferFunction* color = property->GetLabelColor(label);
  vtkPiecewiseFunction* opacity = property->GetLabelScalarOpacity(label);
  color = color ? color : property->GetRGBTransferFunction(0);
  opacity = opacity ? opacity : property->GetScalarOpacity(0);
  std::vector<float> rgb(3 * n), alpha(n);
  vtkRaystageFunctionTables::Sample(color, range[0], range[1], n, rgb.data());
  vtkRaystageFunctionTables::Sample(opacity, range[0], range[1], n, alpha.data());
  for (int i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[4 * i + c] = std::min(1.f, std::max(0.f, Finite(rgb[3 * i + c])));
    }
    out[4 * i + 3] = std::min(1.f, std::max(0.f, Finite(alpha[i])));
  }
}
} // namespace

int vtkRaystageMaskTextures::KindOf(vtkAbstractVolumeMapper* mapper)
{
  auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(mapper);
  if (!gpu || !MaskScalars(gpu->GetMaskInput()))
  {
    return NONE;
  }
  return gpu->GetMaskType() == vtkGPUVolumeRayCastMapper::BinaryMaskType ? BINARY : LABEL_MAP;
}

void vtkRaystageMaskTextures::FillContext(
  vtkAbstractVolumeMapper* mapper, vtkRaystageResourceContext& context)
{
  auto* gpu = vtkGPUVolumeRayCastMapper::SafeDownCast(mapper);
  context.MaskKind = KindOf(mapper);
  context.Mask = context.MaskKind != NONE ? gpu->GetMaskInput() : nullptr;
  context.MaskBlendFactor = gpu ? gpu->GetMaskBlendFactor() : 1.0;
}

bool vtkRaystageMaskTextures::UploadMask(const vtkRaystageResourceContext& context, std::string& error)
{
  vtkDataArray* scalars = MaskScalars(context.Mask);
  int dims[3];
  context.Mask->GetDimensions(dims);
  const int* volume = context.Volume->GetDimensions();
  if (dims[0] != volume[0] || dims[1] != volume[1] || dims[2] != volume[2])
  {
    error = "Raystage: the mask input has " + std::to_string(dims[0]) + " x " +
      std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + " points, the volume " +
      std::to_string(volume[0]) + " x " + std::to_string(volume[1]) + " x " +
      std::to_string(volume[2]) + "; the mask must lie on the volume's points. Nothing is drawn.";
    return false;
  }
  const vtkMTimeType time = std::max(context.Mask->GetMTime(), scalars->GetMTime());
  if (this->IsReady() && scalars == this->UploadedArray && time <= this->MaskTime)
  {
    return true;
  }
  const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  std::vector<float> texels(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    texels[i] = Finite(scalars->GetComponent(i, 0));
  }
  this->ResetTexture(context.Window);
  this->Texture->SetMinificationFilter(vtkTextureObject::Nearest);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  this->Texture->Create3DFromRaw(dims[0], dims[1], dims[2], 1, VTK_FLOAT, texels.data());
  std::copy(dims, dims + 3, this->Dimensions);
  this->UploadedArray = scalars;
  this->MaskTime = time;
  ++this->Version;
  return true;
}

void vtkRaystageMaskTextures::UploadLabels(const vtkRaystageResourceContext& context)
{
  vtkVolumeProperty* property = context.Property;
  const double* range = context.Volume->GetDataRange();
  const vtkMTimeType time = LabelFunctionsTime(property);
  if (this->Labels->GetHandle() != 0 && time <= this->LabelTime &&
    range[0] == this->LabelRange[0] && range[1] == this->LabelRange[1])
  {
    return;
  }
  const std::set<int> labels = property->GetLabelMapLabels();
  this->Rows = std::min(MaximumRows, labels.empty() ? 1 : std::max(1, *labels.rbegin() + 1));
  std::vector<float> table(static_cast<size_t>(4) * TableSize * this->Rows, 0.f);
  for (int row = 1; row < this->Rows; ++row)
  {
    LabelRow(property, row, range, table.data() + static_cast<size_t>(4) * TableSize * row);
  }
  vtkTextureObject* labelTexture = this->Labels;
  labelTexture->ReleaseGraphicsResources(context.Window);
  labelTexture->SetContext(context.Window);
  labelTexture->SetMinificationFilter(vtkTextureObject::Linear);
  labelTexture->SetMagnificationFilter(vtkTextureObject::Linear);
  labelTexture->SetWrapS(vtkTextureObject::ClampToEdge);
  labelTexture->SetWrapT(vtkTextureObject::ClampToEdge);
  labelTexture->Create2DFromRaw(TableSize, this->Rows, 4, VTK_FLOAT, table.data());
  this->LabelTime = time;
  this->LabelRange[0] = range[0];
  this->LabelRange[1] = range[1];
}

bool vtkRaystageMaskTextures::Prepare(const vtkRaystageResourceContext& context)
{
  if (!context.Mask || context.MaskKind == NONE || !context.Volume || !context.Property)
  {
    return false;
  }
  std::string error;
  if (!this->UploadMask(context, error))
  {
    if (context.Warnings)
    {
      context.Warnings->push_back(error);
    }
    return false;
  }
  if (context.MaskKind == LABEL_MAP)
  {
    this->UploadLabels(context);
  }
  return true;
}

void vtkRaystageMaskTextures::Bind(vtkShaderProgram* program, const vtkRaystageResourceContext& context)
{
  this->BindTexture(program, "in_mask");
  const float dims[3] = { static_cast<float>(this->Dimensions[0]),
    static_cast<float>(this->Dimensions[1]), static_cast<float>(this->Dimensions[2]) };
  program->SetUniform3f("in_maskDimensions", dims);
  if (context.MaskKind == LABEL_MAP && this->Labels->GetHandle() != 0)
  {
    this->Labels->Activate();
    program->SetUniformi("in_labelTable", this->Labels->GetTextureUnit());
    program->SetUniformf("in_labelRows", static_cast<float>(this->Rows));
    program->SetUniformf("in_labelTableSize", static_cast<float>(TableSize));
    program->SetUniformf("in_maskBlendFactor", static_cast<float>(context.MaskBlendFactor));
  }
}

void vtkRaystageMaskTextures::Unbind()
{
  this->Texture->Deactivate();
  this->Labels->Deactivate();
}

void vtkRaystageMaskTextures::Release(vtkWindow* window)
{
  this->vtkRaystageResource::Release(window);
  this->Labels->ReleaseGraphicsResources(window);
  this->MaskTime = 0;
  this->LabelTime = 0;
  this->UploadedArray = nullptr;
}
