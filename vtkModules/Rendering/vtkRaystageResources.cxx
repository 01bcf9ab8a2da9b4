// VTK-HeaderTest-Exclude: vtkRaystageResources.cxx
#include "vtkRaystageResources.h"

#include "vtkRaystageBrickedVolume.h"
#include "vtkRaystageComponentTables.h"
#include "vtkRaystageFunctionTables.h"
#include "vtkRaystageMatrixUtilities.h"
#include "vtkRaystageModuleUniforms.h"
#include "vtkRaystageModules.h"
#include "vtkRaystageScalars.h"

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
#include <initializer_list>

namespace
{
float ClampedFinite(double v)
{
  return std::isfinite(v) ? static_cast<float>(std::min(std::max(v, 0.0), 1.0)) : 0.f;
}
} // namespace

//------------------------------------------------------------------------------
void vtkRaystageResource::BindTexture(vtkShaderProgram* program, const char* name)
{
  this->Texture->Activate();
  program->SetUniformi(name, this->Texture->GetTextureUnit());
}

void vtkRaystageResource::Release(vtkWindow* window)
{
  this->Texture->ReleaseGraphicsResources(window);
}

void vtkRaystageResource::ResetTexture(vtkOpenGLRenderWindow* window)
{
  vtkTextureObject* texture = this->Texture;
  texture->ReleaseGraphicsResources(window);
  texture->SetContext(window);
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
}

//------------------------------------------------------------------------------
vtkRaystageVolumeTexture::vtkRaystageVolumeTexture()
  : Bricks(new vtkRaystageBrickedVolume)
{
}

vtkRaystageVolumeTexture::~vtkRaystageVolumeTexture() = default;

void vtkRaystageVolumeTexture::SetBricking(double budgetBytes, int maximumBrickSize)
{
  this->BudgetBytes = budgetBytes;
  this->MaximumBrickSize = maximumBrickSize;
}

bool vtkRaystageVolumeTexture::IsBricked() const
{
  return !this->Bricks->GetLayout().IsSingleBrick();
}

raystage::BrickLayoutOptions vtkRaystageVolumeTexture::MakeBrickLayoutOptions(
  vtkOpenGLRenderWindow* window) const
{
  raystage::BrickLayoutOptions options;
  const int limit = vtkTextureObject::GetMaximumTextureSize3D(window);
  options.TextureLimit = limit > 1 ? limit : 2048;
  options.BudgetBytes = this->BudgetBytes;
  options.BytesPerVoxel = this->Format.BytesPerVoxel;
  options.MaximumBrickSize = this->MaximumBrickSize;
  if (this->SparseBricked && options.MaximumBrickSize <= 0)
  {
    options.MaximumBrickSize = raystage::BrickLayout::DefaultBrickSize;
  }
  return options;
}

bool vtkRaystageVolumeTexture::LayOutBricks(
  vtkOpenGLRenderWindow* window, vtkDataArray* scalars, int vectorMode, int component)
{
  const glm::ivec3 dims(this->Dimensions[0], this->Dimensions[1], this->Dimensions[2]);
  this->Bricks->SetVolume(raystage::BrickLayout::Choose(dims, this->MakeBrickLayoutOptions(window)),
    scalars, vectorMode, component, this->DataRange, this->Format);
  this->UploadedBudgetBytes = this->BudgetBytes;
  this->UploadedMaximumBrickSize = this->MaximumBrickSize;
  if (!this->IsBricked())
  {
    return false;
  }
  // The atlas is made by the first UpdateResidency, when the frame knows what is visible.
  this->Texture->ReleaseGraphicsResources(window);
  return true;
}

bool vtkRaystageVolumeTexture::IsWorthBricking(
  vtkOpenGLRenderWindow* window, const raystage::BlockOccupancy& occupancy)
{
  const double bytes = static_cast<double>(this->Format.BytesPerVoxel) * this->Dimensions[0] *
    this->Dimensions[1] * this->Dimensions[2];
  // Asked again only when what is visible changed (a new upload forgets).
  const std::array<size_t, 2> checked = { occupancy.OccupiedBlocks, occupancy.EmptyBlocks };
  // Components drawn together stay one texture (parts/volume/components is not bricked).
  if (!this->UploadedScalars || this->Format.Components > 1 || bytes < SparseBrickingBytes ||
    checked == this->SparseChecked)
  {
    return false;
  }
  this->SparseChecked = checked;
  raystage::BrickLayoutOptions options = this->MakeBrickLayoutOptions(window);
  options.MaximumBrickSize = raystage::BrickLayout::DefaultBrickSize;
  const glm::ivec3 dims(this->Dimensions[0], this->Dimensions[1], this->Dimensions[2]);
  const raystage::BrickLayout layout = raystage::BrickLayout::Choose(dims, options);
  if (occupancy.Layout.PointDims != layout.GetPointDims())
  {
    return false;
  }
  const std::vector<uint8_t> resident = raystage::ComputeResidentBricks(layout, occupancy);
  const size_t count = static_cast<size_t>(std::count(resident.begin(), resident.end(), 1));
  return 2 * count <= resident.size();
}

bool vtkRaystageVolumeTexture::UpdateResidency(
  vtkOpenGLRenderWindow* window, const raystage::BlockOccupancy* occupancy, std::string& error)
{
  if (!this->IsBricked())
  {
    const bool pending = this->SingleTexturePending;
    this->SingleTexturePending = false;
    this->SparseBricked = occupancy && this->IsWorthBricking(window, *occupancy);
    if (!this->SparseBricked ||
      !this->LayOutBricks(
        window, this->UploadedScalars, this->UploadedVectorMode, this->UploadedComponent))
    {
      return pending ? this->UploadSingleTexture(window, error) : true;
    }
  }
  const raystage::BrickLayout& layout = this->Bricks->GetLayout();
  std::vector<uint8_t> resident(layout.GetNumberOfBricks(), 1);
  if (occupancy && occupancy->Layout.PointDims == layout.GetPointDims())
  {
    resident = raystage::ComputeResidentBricks(layout, *occupancy);
  }
  return this->Bricks->UpdateResidency(window, this->Texture, resident, error);
}

double vtkRaystageVolumeTexture::GetResidentTextureBytes() const
{
  if (this->IsBricked())
  {
    return this->Bricks->GetResidentBytes();
  }
  return this->IsReady() ? static_cast<double>(this->Format.BytesPerVoxel) * this->Dimensions[0] *
      this->Dimensions[1] * this->Dimensions[2]
                         : 0.0;
}

int vtkRaystageVolumeTexture::GetNumberOfResidentBricks() const
{
  return this->IsBricked() ? this->Bricks->GetNumberOfResidentBricks() : (this->IsReady() ? 1 : 0);
}

int vtkRaystageVolumeTexture::GetNumberOfBricks() const
{
  return this->IsBricked() ? this->Bricks->GetNumberOfBricks() : 1;
}

int vtkRaystageVolumeTexture::GetNumberOfBrickUploads() const
{
  return this->Bricks->GetNumberOfBrickUploads();
}

//------------------------------------------------------------------------------
bool vtkRaystageVolumeTexture::Update(vtkOpenGLRenderWindow* window, vtkImageData* image,
                                      vtkDataArray* scalars, int vectorMode, int component,
                                      const vtkRaystageSharedRanges* shared, bool& changed,
                                      std::string& error)
{
  const vtkMTimeType dataTime = std::max(image->GetMTime(), scalars->GetMTime());
  const int mode = vectorMode == vtkRaystageVolumeUpload::ALL_COMPONENTS
    ? vectorMode
    : (vtkRaystageScalars::ReadsMagnitude(scalars, vectorMode) ? vtkRaystageScalars::MAGNITUDE
                                                                : vtkRaystageScalars::COMPONENT);
  component = vtkRaystageScalars::ReadComponent(scalars, vectorMode, component);
  const bool ready = this->UploadedScalars != nullptr &&
    (this->IsBricked() || this->SingleTexturePending || this->IsReady());
  changed = !ready || dataTime > this->UploadTime || scalars != this->UploadedScalars ||
    this->BudgetBytes != this->UploadedBudgetBytes ||
    this->MaximumBrickSize != this->UploadedMaximumBrickSize ||
    mode != this->UploadedMode || component != this->UploadedComponent ||
    (shared != nullptr) != this->SharedRange || (shared && *shared != this->Shared);
  if (!changed)
  {
    return true;
  }
  image->GetDimensions(this->Dimensions);
  if (!this->FindRange(scalars, vectorMode, component, shared ? shared->Value : nullptr, error))
  {
    this->UploadedScalars = nullptr;
    return false;
  }
  this->Shared = shared ? *shared : vtkRaystageSharedRanges();
  this->Format = vtkRaystageVolumeUpload::ChooseFormat(
    scalars, vectorMode, component, this->DataRange, shared);
  this->SparseBricked = false; // decided again by the next UpdateResidency
  this->SparseChecked = { 0, 0 };
  // Texels are uploaded by UpdateResidency, once the frame knows what is visible:
  // the bricks, or the one texture (unless it is worth cutting into bricks).
  const bool bricked = this->LayOutBricks(window, scalars, vectorMode, component);
  if (bricked && this->Format.Components > 1)
  {
    error = "Raystage: a volume of " + std::to_string(this->Format.Components) +
      " components drawn together must fit one 3D texture (the axes within "
      "GL_MAX_3D_TEXTURE_SIZE, the bytes within MaximumTextureMemory); it is not bricked.";
    this->UploadedScalars = nullptr;
    return false;
  }
  this->SingleTexturePending = !bricked;
  ++this->Version;
  this->UploadTime = dataTime;
  this->UploadedScalars = scalars;
  this->UploadedMode = mode;
  this->UploadedVectorMode = vectorMode;
  this->UploadedComponent = component;
  return true;
}

bool vtkRaystageVolumeTexture::UploadSingleTexture(vtkOpenGLRenderWindow* window, std::string& error)
{
  if (this->CreateSingleTexture(
        window, this->UploadedScalars, this->UploadedVectorMode, this->UploadedComponent))
  {
    return true;
  }
  error = "Raystage: could not create the 3D texture (" + std::to_string(this->Dimensions[0]) +
    " x " + std::to_string(this->Dimensions[1]) + " x " + std::to_string(this->Dimensions[2]) +
    ").";
  this->UploadedScalars = nullptr;
  return false;
}

bool vtkRaystageVolumeTexture::CreateSingleTexture(
  vtkOpenGLRenderWindow* window, vtkDataArray* scalars, int vectorMode, int component)
{
  this->ResetTexture(window);
  if (!vtkRaystageVolumeUpload::Allocate(this->Texture, this->Format, this->Dimensions))
  {
    return false;
  }
  const int origin[3] = { 0, 0, 0 };
  vtkRaystageVolumeUpload::UploadRegion(this->Texture, scalars, vectorMode, component,
    this->DataRange, this->Format, this->Dimensions, origin, this->Dimensions, origin);
  return true;
}

bool vtkRaystageVolumeTexture::FindRange(vtkDataArray* scalars, int vectorMode, int component,
  const double* sharedRange, std::string& error)
{
  // Pieces on several ranks normalise over the range they share.
  this->SharedRange = sharedRange != nullptr;
  if (sharedRange)
  {
    this->DataRange[0] = sharedRange[0];
    this->DataRange[1] = sharedRange[1];
  }
  else
  {
    vtkRaystageScalars::FindFiniteRange(scalars, vectorMode, component, this->DataRange);
  }
  if (this->DataRange[0] == this->DataRange[1] &&
    !vtkRaystageScalars::HasFiniteValue(scalars, vectorMode, component))
  {
    error = std::string("Raystage: the scalars '") +
      (scalars->GetName() ? scalars->GetName() : "(unnamed)") +
      "' hold no finite value (all NaN or Inf); nothing is drawn.";
    return false;
  }
  return true;
}

void vtkRaystageVolumeTexture::Bind(vtkShaderProgram* program)
{
  this->BindTexture(program, "in_volume");
  program->SetUniformf("in_volumeScale", static_cast<float>(this->Format.Scale));
  program->SetUniformf("in_volumeShift", static_cast<float>(this->Format.Shift));
  if (this->Format.Components > 1) // shaders/volume/components.glsl
  {
    float scale[4], shift[4];
    for (int c = 0; c < 4; ++c)
    {
      scale[c] = static_cast<float>(this->Format.ComponentScale[c]);
      shift[c] = static_cast<float>(this->Format.ComponentShift[c]);
    }
    program->SetUniform4f("in_componentsScale", scale);
    program->SetUniform4f("in_componentsShift", shift);
  }
  if (this->IsBricked())
  {
    this->Bricks->Bind(program);
  }
  const float dims[3] = { static_cast<float>(this->Dimensions[0]),
                          static_cast<float>(this->Dimensions[1]),
                          static_cast<float>(this->Dimensions[2]) };
  program->SetUniform3f("in_volumeDimensions", dims);
}

void vtkRaystageVolumeTexture::UnbindVolume()
{
  this->Unbind();
  if (this->IsBricked())
  {
    this->Bricks->Unbind();
  }
}

void vtkRaystageVolumeTexture::Release(vtkWindow* window)
{
  this->vtkRaystageResource::Release(window);
  this->Bricks->Release(window);
  this->UploadedScalars = nullptr;
}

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
vtkRaystageResourceSet::vtkRaystageResourceSet()
  : ComponentTables(new vtkRaystageComponentTables)
{
}

vtkRaystageResourceSet::~vtkRaystageResourceSet() = default;

bool vtkRaystageResourceSet::UpdateForModules(vtkOpenGLRenderWindow* window, unsigned needs,
                                              vtkImageData* image, vtkVolumeProperty* property,
                                              const char* gradientArrayName,
                                              double preIntegrationStep, double unitDistance)
{
  if ((needs & RS_NEEDS_TRANSFER_FUNCTION_2D) &&
      !this->Table2D.Update(window, property, image, this->Volume) && !this->Table2D.IsReady())
  {
    return false;
  }
  if ((needs & RS_NEEDS_GRADIENT_VOLUME) &&
      !this->Gradients.Update(window, image, gradientArrayName))
  {
    return false;
  }
  if (needs & RS_NEEDS_PRE_INTEGRATION)
  {
    this->PreIntegration.Update(window, this->Table1D, preIntegrationStep, unitDistance);
  }
  if (needs & RS_NEEDS_ISO_VALUES)
  {
    this->IsoValues.Update(window, property, this->Volume);
  }
  if (needs & RS_NEEDS_COMPONENT_TABLES)
  {
    this->ComponentTables->Update(window, property);
  }
  return true;
}

void vtkRaystageResourceSet::Bind(vtkShaderProgram* program, unsigned needs,
                                  vtkMatrix4x4* propMatrix)
{
  this->Volume.Bind(program);
  this->Table1D.Bind(program, this->Volume.GetDataRange());
  if (needs & RS_NEEDS_TRANSFER_FUNCTION_2D)
  {
    this->Table2D.Bind(program);
  }
  if (needs & RS_NEEDS_PRE_INTEGRATION)
  {
    this->PreIntegration.Bind(program);
  }
  if (needs & RS_NEEDS_ISO_VALUES)
  {
    this->IsoValues.Bind(program);
  }
  if (needs & RS_NEEDS_COMPONENT_TABLES)
  {
    this->ComponentTables->Bind(program, this->Volume.GetFormat());
  }
  if (needs & RS_NEEDS_GRADIENT_VOLUME)
  {
    this->Gradients.Bind(program, propMatrix);
  }
}

void vtkRaystageResourceSet::Unbind(unsigned needs)
{
  this->Volume.UnbindVolume();
  this->Table1D.Unbind();
  if (needs & RS_NEEDS_TRANSFER_FUNCTION_2D)
  {
    this->Table2D.Unbind();
  }
  if (needs & RS_NEEDS_PRE_INTEGRATION)
  {
    this->PreIntegration.Unbind();
  }
  if (needs & RS_NEEDS_ISO_VALUES)
  {
    this->IsoValues.Unbind();
  }
  if (needs & RS_NEEDS_COMPONENT_TABLES)
  {
    this->ComponentTables->Unbind();
  }
  if (needs & RS_NEEDS_GRADIENT_VOLUME)
  {
    this->Gradients.Unbind();
  }
}

void vtkRaystageResourceSet::Release(vtkWindow* window)
{
  for (vtkRaystageResource* resource : std::initializer_list<vtkRaystageResource*>{
         &this->Volume, &this->Table1D, &this->Table2D, &this->PreIntegration, &this->Gradients,
         &this->IsoValues, this->ComponentTables.get() })
  {
    resource->Release(window);
  }
}
