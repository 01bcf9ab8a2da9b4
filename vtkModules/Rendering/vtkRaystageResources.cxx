// VTK-HeaderTest-Exclude: vtkRaystageResources.cxx
#include "vtkRaystageResources.h"

#include "vtkRaystageFunctionTables.h"
#include "vtkRaystageMatrixUtilities.h"
#include "vtkRaystageModuleUniforms.h"
#include "vtkRaystageVolumeTexture.h"

#include "PreIntegration.h"

#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageResize.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace
{
float ClampedFinite(double v)
{
  return std::isfinite(v) ? static_cast<float>(std::min(std::max(v, 0.0), 1.0)) : 0.f;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkRaystageTransferFunctionTable::Update(vtkOpenGLRenderWindow* window,
                                              vtkVolumeProperty* property)
{
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  const bool rgb = property->GetColorChannels(0) == 3;
  vtkColorTransferFunction* color = rgb ? property->GetRGBTransferFunction(0) : nullptr;
  vtkPiecewiseFunction* gray = rgb ? nullptr : property->GetGrayTransferFunction(0);
  vtkMTimeType time = std::max(property->GetMTime(), opacity->GetMTime());
  time = std::max(time, color ? color->GetMTime() : gray->GetMTime());
  if (this->IsReady() && time <= this->BuildTime)
  {
    return false;
  }
  // The table spans both functions' ranges; beyond them the end values hold.
  const double* opacityRange = opacity->GetRange();
  const double* colorRange = color ? color->GetRange() : gray->GetRange();
  this->Range[0] = std::min(opacityRange[0], colorRange[0]);
  this->Range[1] = std::max(opacityRange[1], colorRange[1]);
  if (!(this->Range[1] > this->Range[0]))
  {
    this->Range[1] = this->Range[0] + 1.0;
  }
  std::vector<float> colors(3 * Size), alpha(Size);
  if (color)
  {
    vtkRaystageFunctionTables::Sample(color, this->Range[0], this->Range[1], Size, colors.data());
  }
  else
  {
    vtkRaystageFunctionTables::Sample(gray, this->Range[0], this->Range[1], Size, alpha.data());
    for (int i = 0; i < Size; ++i)
    {
      colors[3 * i] = colors[3 * i + 1] = colors[3 * i + 2] = alpha[i];
    }
  }
  vtkRaystageFunctionTables::Sample(opacity, this->Range[0], this->Range[1], Size, alpha.data());
  this->Table.assign(4 * Size, 0.f);
  for (int i = 0; i < Size; ++i)
  {
    std::copy(&colors[3 * i], &colors[3 * i] + 3, &this->Table[4 * i]);
    this->Table[4 * i + 3] = ClampedFinite(alpha[i]);
  }
  this->ResetTexture(window);
  this->Texture->Create2DFromRaw(Size, 1, 4, VTK_FLOAT, this->Table.data());
  this->BuildTime = time;
  ++this->Version;
  return true;
}

void vtkRaystageTransferFunctionTable::ValueToTable(const double dataRange[2], double out[2]) const
{
  // normalised value n -> table coordinate u = (lo + n (hi - lo) - tableLo) / tableRange
  const double tableWidth = this->Range[1] - this->Range[0];
  out[0] = (dataRange[1] - dataRange[0]) / tableWidth;
  out[1] = (dataRange[0] - this->Range[0]) / tableWidth;
}

void vtkRaystageTransferFunctionTable::Bind(vtkShaderProgram* program, const double dataRange[2])
{
  this->BindTexture(program, "in_transferFunction1D");
  double toTable[2];
  this->ValueToTable(dataRange, toTable);
  const float valueToTable[2] = { static_cast<float>(toTable[0]), static_cast<float>(toTable[1]) };
  program->SetUniform2f("in_valueToTable", valueToTable);
  program->SetUniformf("in_tableSize", static_cast<float>(Size));
}

void vtkRaystageTransferFunctionTable::Release(vtkWindow* window)
{
  this->vtkRaystageResource::Release(window);
  this->BuildTime = 0;
}

//------------------------------------------------------------------------------
bool vtkRaystageTransferFunction2DTable::IsAvailable(vtkVolumeProperty* property)
{
  vtkImageData* function = property ? property->GetTransferFunction2D() : nullptr;
  vtkDataArray* rgba = function ? function->GetPointData()->GetScalars() : nullptr;
  return rgba && rgba->GetNumberOfComponents() == 4;
}

bool vtkRaystageTransferFunction2DTable::Update(vtkOpenGLRenderWindow* window,
                                                vtkVolumeProperty* property, vtkImageData* image,
                                                const vtkRaystageVolumeTexture& volume)
{
  if (!IsAvailable(property))
  {
    return false;
  }
  vtkImageData* function = property->GetTransferFunction2D();
  vtkDataArray* rgba = function->GetPointData()->GetScalars();
  const vtkMTimeType time = std::max(function->GetMTime(), rgba->GetMTime());
  if (this->IsReady() && time <= this->BuildTime && volume.GetVersion() == this->VolumeVersion)
  {
    return false;
  }
  int dims[3];
  function->GetDimensions(dims);
  const int width = StockTextureSize(window, dims[0]);
  const int height = dims[1] > 1 ? StockTextureSize(window, dims[1]) : 1;
  vtkSmartPointer<vtkImageData> resampled = function;
  if (width != dims[0] || height != dims[1])
  {
    vtkNew<vtkImageResize> resize; // VTK's defaults: 5-lobe Lanczos sinc, Border off
    resize->SetInputData(function);
    resize->SetResizeMethodToOutputDimensions();
    resize->SetOutputDimensions(width, height, 1);
    resize->Update();
    resampled = resize->GetOutput();
  }
  this->Upload(window, resampled->GetPointData()->GetScalars(), width, height);
  this->ComputeAxes(image, volume.GetDataRange());
  this->BuildTime = time;
  this->VolumeVersion = volume.GetVersion();
  ++this->Version;
  return true;
}

int vtkRaystageTransferFunction2DTable::StockTextureSize(vtkOpenGLRenderWindow* window, int n)
{
  // vtkOpenGLVolumeLookupTable::GetMaximumSupportedTextureWidth: the next power
  // of two, at least 1024, at most the largest texture.
  const int ideal = std::max(1024, vtkMath::NearestPowerOfTwo(std::max(n, 1)));
  const int largest = vtkTextureObject::GetMaximumTextureSize(window);
  return largest > 0 ? std::min(ideal, largest) : ideal;
}

void vtkRaystageTransferFunction2DTable::Upload(
  vtkOpenGLRenderWindow* window, vtkDataArray* rgba, int width, int height)
{
  const vtkIdType count = static_cast<vtkIdType>(width) * height;
  std::vector<float> texels(4 * count);
  this->Opacity.resize(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      texels[4 * i + c] = ClampedFinite(rgba->GetComponent(i, c));
    }
    this->Opacity[i] = texels[4 * i + 3];
  }
  this->ResetTexture(window);
  this->Texture->Create2DFromRaw(width, height, 4, VTK_FLOAT, texels.data());
  this->Size[0] = width;
  this->Size[1] = height;
}

void vtkRaystageTransferFunction2DTable::ComputeAxes(vtkImageData* image, const double dataRange[2])
{
  // What vtkOpenGLGPUVolumeRayCastMapper does (vtkVolumeShaderComposer.h,
  // ComputeGradientDeclaration and the 2D computeColor/computeOpacity): the
  // texture is looked up at (normalised value, normalised gradient magnitude),
  // both in [0, 1] over the whole image; the image's origin and spacing (the
  // axis units ParaView's editor shows) are not read. The normalised gradient
  // magnitude is |grad f| (data units per world length) times the mean voxel
  // size over a quarter of the data range, clamped to [0, 1]; its |grad f| is
  // stock's n / (n - 1) voxels wide difference, which the mapper applies
  // (vtkRaystageModuleUniforms::StockLookupGradient, in_gradientTo2DAxes).
  const double range = dataRange[1] - dataRange[0];
  const double* voxel = image->GetSpacing();
  const double meanVoxel = (std::abs(voxel[0]) + std::abs(voxel[1]) + std::abs(voxel[2])) / 3.0;
  this->ValueTo2D[0] = 1.0;
  this->ValueTo2D[1] = 0.0;
  this->GradientTo2D[0] = range > 0 ? meanVoxel / (0.25 * range) : meanVoxel;
  this->GradientTo2D[1] = 0.0;
}

void vtkRaystageTransferFunction2DTable::Bind(vtkShaderProgram* program)
{
  this->BindTexture(program, "in_transferFunction2D");
  const float valueTo2D[2] = { static_cast<float>(this->ValueTo2D[0]),
                               static_cast<float>(this->ValueTo2D[1]) };
  const float gradientTo2D[2] = { static_cast<float>(this->GradientTo2D[0]),
                                  static_cast<float>(this->GradientTo2D[1]) };
  program->SetUniform2f("in_valueTo2D", valueTo2D);
  program->SetUniform2f("in_gradientTo2D", gradientTo2D);
}

void vtkRaystageTransferFunction2DTable::Release(vtkWindow* window)
{
  this->vtkRaystageResource::Release(window);
  this->BuildTime = 0;
}

//------------------------------------------------------------------------------
double vtkRaystagePreIntegrationTable::NominalStep(vtkMatrix4x4* textureToWorld,
                                                   const int dimensions[3], double rate)
{
  double voxelVolume = 1.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double length = std::sqrt(std::pow(textureToWorld->GetElement(0, axis), 2) +
                                    std::pow(textureToWorld->GetElement(1, axis), 2) +
                                    std::pow(textureToWorld->GetElement(2, axis), 2));
    voxelVolume *= length / std::max(dimensions[axis] - 1, 1);
  }
  return std::cbrt(voxelVolume) / rate;
}

bool vtkRaystagePreIntegrationTable::Update(vtkOpenGLRenderWindow* window,
                                            const vtkRaystageTransferFunctionTable& table,
                                            double step, double unitDistance)
{
  if (this->IsReady() && this->TableVersion == table.GetVersion() && this->Step == step &&
      this->UnitDistance == unitDistance)
  {
    return false;
  }
  raystage::TransferFunctionTable tf;
  const std::vector<float>& entries = table.GetTable();
  tf.Entries.resize(entries.size() / 4);
  for (size_t i = 0; i < tf.Entries.size(); ++i)
  {
    tf.Entries[i] =
      glm::vec4(entries[4 * i], entries[4 * i + 1], entries[4 * i + 2], entries[4 * i + 3]);
  }
  // pre_integrated.glsl looks up each step as two halves (see there).
  const std::vector<glm::vec4> integrated =
    raystage::ComputePreIntegrationTable(tf, Size, step / PiecesPerStep, unitDistance);
  this->ResetTexture(window);
  this->Texture->Create2DFromRaw(Size, Size, 4, VTK_FLOAT,
                                 const_cast<glm::vec4*>(integrated.data()));
  this->TableVersion = table.GetVersion();
  this->Step = step;
  this->UnitDistance = unitDistance;
  ++this->Version;
  return true;
}

void vtkRaystagePreIntegrationTable::Bind(vtkShaderProgram* program)
{
  this->BindTexture(program, "in_preIntegration");
  program->SetUniformf("in_preIntegrationSize", static_cast<float>(Size));
  program->SetUniformf("in_preIntegrationStep", static_cast<float>(this->Step / PiecesPerStep));
}

void vtkRaystagePreIntegrationTable::Release(vtkWindow* window)
{
  this->vtkRaystageResource::Release(window);
  this->TableVersion = -1;
}

//------------------------------------------------------------------------------
vtkDataArray* vtkRaystageGradientTexture::FindArray(vtkImageData* image, const char* name)
{
  vtkDataArray* gradients = name ? image->GetPointData()->GetArray(name) : nullptr;
  return gradients && gradients->GetNumberOfComponents() == 3 &&
      gradients->GetNumberOfTuples() == image->GetNumberOfPoints()
    ? gradients
    : nullptr;
}

bool vtkRaystageGradientTexture::Update(vtkOpenGLRenderWindow* window, vtkImageData* image,
                                        const char* name)
{
  vtkDataArray* gradients = FindArray(image, name);
  if (!gradients)
  {
    return false;
  }
  if (this->IsReady() && gradients == this->UploadedArray &&
      gradients->GetMTime() <= this->UploadTime)
  {
    return true;
  }
  const vtkIdType count = gradients->GetNumberOfTuples();
  std::vector<float> values(3 * count);
  vtkSMPTools::For(0, count,
                   [&](vtkIdType begin, vtkIdType end)
                   {
                     for (vtkIdType i = begin; i < end; ++i)
                     {
                       for (int c = 0; c < 3; ++c)
                       {
                         const double v = gradients->GetComponent(i, c);
                         values[3 * i + c] = std::isfinite(v) ? static_cast<float>(v) : 0.f;
                       }
                     }
                   });
  int dims[3];
  image->GetDimensions(dims);
  this->ResetTexture(window);
  if (!this->Texture->Create3DFromRaw(dims[0], dims[1], dims[2], 3, VTK_FLOAT, values.data()))
  {
    return false;
  }
  this->UploadedArray = gradients;
  this->UploadTime = gradients->GetMTime();
  ++this->Version;
  return true;
}

void vtkRaystageGradientTexture::Bind(vtkShaderProgram* program, vtkMatrix4x4* propMatrix)
{
  this->BindTexture(program, "in_gradientVolume");
  float precomputedToWorld[9];
  vtkRaystageMatrixUtilities::InverseTransposeLinear(propMatrix, 1.0, precomputedToWorld);
  program->SetUniformMatrix3x3("in_precomputedToWorld", precomputedToWorld);
}

void vtkRaystageGradientTexture::Release(vtkWindow* window)
{
  this->vtkRaystageResource::Release(window);
  this->UploadedArray = nullptr;
}

//------------------------------------------------------------------------------
bool vtkRaystageIsoValueTable::Update(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property,
  const vtkRaystageVolumeTexture& volume)
{
  vtkContourValues* contours = property->GetIsoSurfaceValues();
  // The values' own time: editing the transfer function neither rebuilds nor warns again.
  const vtkMTimeType time = contours->GetMTime();
  if (this->IsReady() && time <= this->BuildTime && contours == this->BuiltValues &&
    volume.GetVersion() == this->VolumeVersion)
  {
    return false;
  }
  const int total = contours->GetNumberOfContours();
  this->NumberOfValues = vtkRaystageModuleUniforms::UsedIsoValueCount(property);
  this->NumberOfIgnoredValues = total - this->NumberOfValues;
  const double* range = volume.GetDataRange();
  const double width = range[1] - range[0];
  std::vector<float> values(std::max(this->NumberOfValues, 1), 0.f);
  for (int i = 0; i < this->NumberOfValues; ++i)
  {
    // Values that are not finite sort first and are never crossed.
    const double value = contours->GetValue(i);
    values[i] = std::isfinite(value) ? static_cast<float>(width > 0 ? (value - range[0]) / width : 0.0)
                                     : -1.f;
  }
  std::sort(values.begin(), values.begin() + this->NumberOfValues);
  this->ResetTexture(window);
  this->Texture->SetMinificationFilter(vtkTextureObject::Nearest);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  this->Texture->Create1DFromRaw(
    static_cast<unsigned int>(values.size()), 1, VTK_FLOAT, values.data());
  this->BuildTime = time;
  this->BuiltValues = contours;
  this->VolumeVersion = volume.GetVersion();
  ++this->Version;
  this->Notice = this->NumberOfIgnoredValues > 0 && time != this->NoticeTime;
  this->NoticeTime = this->Notice ? time : this->NoticeTime;
  return true;
}

bool vtkRaystageIsoValueTable::TakeIgnoredValuesNotice()
{
  const bool notice = this->Notice;
  this->Notice = false;
  return notice;
}

void vtkRaystageIsoValueTable::Bind(vtkShaderProgram* program)
{
  this->BindTexture(program, "in_isoValues");
}

void vtkRaystageIsoValueTable::Release(vtkWindow* window)
{
  this->vtkRaystageResource::Release(window);
  this->BuildTime = 0;
}


//------------------------------------------------------------------------------
// The resource set's interface: each resource from the frame's context.

bool vtkRaystageTransferFunction2DTable::Prepare(const vtkRaystageResourceContext& context)
{
  // A function that cannot be made anew keeps the last one that could.
  return this->Update(context.Window, context.Property, context.Image, *context.Volume) ||
    this->IsReady();
}

void vtkRaystageTransferFunction2DTable::Bind(
  vtkShaderProgram* program, const vtkRaystageResourceContext& context)
{
  this->Bind(program);
  vtkRaystageModuleUniforms::SetStockLookupGradient(
    program, context.TextureToWorld, context.Volume->GetDimensions());
}

bool vtkRaystagePreIntegrationTable::Prepare(const vtkRaystageResourceContext& context)
{
  const double step =
    NominalStep(context.TextureToWorld, context.Volume->GetDimensions(), context.SamplingRate);
  this->Update(context.Window, *context.Table1D, step, context.UnitDistance);
  return true;
}

void vtkRaystagePreIntegrationTable::Bind(
  vtkShaderProgram* program, const vtkRaystageResourceContext&)
{
  this->Bind(program);
}

bool vtkRaystageGradientTexture::Prepare(const vtkRaystageResourceContext& context)
{
  return this->Update(context.Window, context.Image, context.GradientArrayName);
}

void vtkRaystageGradientTexture::Bind(
  vtkShaderProgram* program, const vtkRaystageResourceContext& context)
{
  this->Bind(program, context.PropMatrix);
}

bool vtkRaystageIsoValueTable::Prepare(const vtkRaystageResourceContext& context)
{
  this->Update(context.Window, context.Property, *context.Volume);
  if (this->TakeIgnoredValuesNotice() && context.Warnings)
  {
    const int used = this->GetNumberOfValues();
    context.Warnings->push_back("Raystage: the volume property has " +
      std::to_string(used + this->GetNumberOfIgnoredValues()) +
      " isosurface values; ISO compositing takes at most " +
      std::to_string(vtkRaystageModuleUniforms::MaxIsoValues) + " and uses the first " +
      std::to_string(used) + ".");
  }
  return true;
}

void vtkRaystageIsoValueTable::Bind(vtkShaderProgram* program, const vtkRaystageResourceContext&)
{
  this->Bind(program);
}
