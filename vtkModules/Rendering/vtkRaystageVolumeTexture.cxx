// VTK-HeaderTest-Exclude: vtkRaystageVolumeTexture.cxx
#include "vtkRaystageVolumeTexture.h"

#include "vtkRaystageBrickedVolume.h"
#include "vtkRaystageScalars.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>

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

