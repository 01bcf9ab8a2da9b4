#include "vtkRaystageBrickedVolume.h"

#include "vtkRaystageScalars.h"

#include "vtkDataArray.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkWindow.h"
#include "vtk_glew.h"

#include <algorithm>
#include <stdexcept>

namespace
{
void PrepareTexture(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, bool linear)
{
  texture->ReleaseGraphicsResources(window);
  texture->SetContext(window);
  const int filter = linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
  texture->SetMinificationFilter(filter);
  texture->SetMagnificationFilter(filter);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
}
} // namespace

vtkRaystageBrickedVolume::vtkRaystageBrickedVolume() = default;
vtkRaystageBrickedVolume::~vtkRaystageBrickedVolume() = default;

void vtkRaystageBrickedVolume::SetVolume(const raystage::BrickLayout& layout,
  vtkDataArray* scalars, int vectorMode, int component, const double range[2],
  const vtkRaystageVolumeFormat& format)
{
  this->Format = format;
  this->Layout = layout;
  this->Atlas = raystage::BrickAtlas();
  this->Resident.clear();
  this->Scalars = scalars;
  this->VectorMode = vectorMode;
  this->Component = component;
  std::copy(range, range + 2, this->Range);
  // A point of the brick: inside the range of each of its blocks, hence invisible where the
  // brick was left out for having no visible block near it.
  const glm::ivec3 dims = layout.GetPointDims();
  this->Constants.assign(layout.GetNumberOfBricks(), 0.f);
  for (size_t i = 0; i < this->Constants.size(); ++i)
  {
    const glm::ivec3 p = layout.FirstPoint(layout.BrickOfIndex(i));
    const vtkIdType id = (static_cast<vtkIdType>(p.z) * dims.y + p.y) * dims.x + p.x;
    vtkRaystageScalars::ReadNormalisedTuples(
      scalars, vectorMode, component, format.Normalisation, id, 1, &this->Constants[i]);
  }
}

bool vtkRaystageBrickedVolume::UpdateResidency(vtkOpenGLRenderWindow* window,
  vtkTextureObject* atlas, const std::vector<uint8_t>& resident, std::string& error)
{
  if (resident == this->Resident && atlas->GetHandle() && this->PageTable->GetHandle())
  {
    return true;
  }
  raystage::AtlasChange change;
  try
  {
    change = this->Atlas.Update(
      this->Layout, resident, vtkTextureObject::GetMaximumTextureSize3D(window));
  }
  catch (const std::exception& e)
  {
    error = std::string("Raystage: ") + e.what() + " (" +
      std::to_string(std::count(resident.begin(), resident.end(), 1)) + " bricks of " +
      std::to_string(this->Layout.GetSlotTexels().x) + "^3 texels; GL_MAX_3D_TEXTURE_SIZE " +
      std::to_string(vtkTextureObject::GetMaximumTextureSize3D(window)) + ").";
    this->Resident.clear();
    return false;
  }
  if ((change.Reallocated || !atlas->GetHandle()) && !this->AllocateAtlas(window, atlas))
  {
    error = "Raystage: could not allocate the brick atlas.";
    this->Resident.clear();
    return false;
  }
  atlas->Activate(); // a unit of its own: binding on the active unit would replace another's
  {
    vtkRaystageUnpackAlignment alignment;
    std::vector<unsigned char> layer;
    for (size_t index : change.Uploads)
    {
      this->UploadBrick(atlas, index, layer);
    }
  }
  atlas->Deactivate();
  this->BrickUploads += static_cast<int>(change.Uploads.size());
  this->Resident = resident;
  this->UploadPageTable(window);
  return true;
}

bool vtkRaystageBrickedVolume::AllocateAtlas(
  vtkOpenGLRenderWindow* window, vtkTextureObject* atlas)
{
  PrepareTexture(atlas, window, true);
  const glm::ivec3 texels = this->Atlas.GetAtlasTexels();
  const int size[3] = { texels.x, texels.y, texels.z };
  return vtkRaystageVolumeUpload::Allocate(atlas, this->Format, size);
}

void vtkRaystageBrickedVolume::UploadBrick(
  vtkTextureObject* atlas, size_t index, std::vector<unsigned char>& layer)
{
  const raystage::BrickLayout& layout = this->Layout;
  const glm::ivec3 brick = layout.BrickOfIndex(index);
  const glm::ivec3 first = layout.FirstPoint(brick), last = layout.LastPoint(brick);
  const glm::ivec3 slot = layout.GetSlotTexels();
  const glm::ivec3 offset = this->Atlas.SlotOffset(this->Atlas.GetSlots()[index]);
  const glm::ivec3 dims = layout.GetPointDims();
  if (vtkRaystageVolumeUpload::ReadsInPlace(this->Scalars, this->Format))
  {
    // 8/16-bit texels straight from the array, one call per brick. A partial
    // brick's slot texels past its last point are not written: a sample at the
    // last point lies on a texel centre, so they get rounding-size weights, and
    // they hold finite integers (no NaN can come from them).
    const glm::ivec3 size = last - first + 1;
    vtkRaystageVolumeUpload::UploadRegion(atlas, this->Scalars, this->VectorMode,
      this->Component, this->Range, this->Format, &dims.x, &first.x, &size.x, &offset.x);
    return;
  }
  const int points = last.x - first.x + 1;
  const size_t texel = static_cast<size_t>(this->Format.BytesPerVoxel);
  layer.resize(static_cast<size_t>(slot.x) * slot.y * texel);
  for (int z = 0; z < slot.z; ++z)
  {
    const int sz = std::min(first.z + z, last.z);
    for (int y = 0; y < slot.y; ++y)
    {
      const int sy = std::min(first.y + y, last.y);
      unsigned char* row = &layer[static_cast<size_t>(y) * slot.x * texel];
      const vtkIdType start = (static_cast<vtkIdType>(sz) * dims.y + sy) * dims.x + first.x;
      vtkRaystageVolumeUpload::ReadTexels(this->Scalars, this->VectorMode, this->Component,
        this->Range, this->Format, start, points, row);
      for (int x = points; x < slot.x; ++x) // past a partial brick's end: its last point
      {
        std::copy(row + (points - 1) * texel, row + points * texel, row + x * texel);
      }
    }
    glTexSubImage3D(GL_TEXTURE_3D, 0, offset.x, offset.y, offset.z + z, slot.x, slot.y, 1, GL_RED,
      vtkRaystageVolumeUpload::GetPixelType(this->Format), layer.data());
  }
}

void vtkRaystageBrickedVolume::UploadPageTable(vtkOpenGLRenderWindow* window)
{
  std::vector<glm::vec4> table = this->Atlas.PageTable(this->Constants);
  const glm::ivec3 bricks = this->Layout.GetBrickDims();
  PrepareTexture(this->PageTable, window, false);
  this->PageTable->Create3DFromRaw(static_cast<unsigned int>(bricks.x),
    static_cast<unsigned int>(bricks.y), static_cast<unsigned int>(bricks.z), 4, VTK_FLOAT,
    table.data());
}

void vtkRaystageBrickedVolume::Bind(vtkShaderProgram* program)
{
  this->PageTable->Activate();
  program->SetUniformi("in_pageTable", this->PageTable->GetTextureUnit());
  const glm::vec3 bricks(this->Layout.GetBrickDims());
  const glm::vec3 size(this->Layout.GetBrickSize());
  const glm::vec3 atlas(this->Atlas.GetAtlasTexels());
  program->SetUniform3f("in_brickGridDimensions", &bricks.x);
  program->SetUniform3f("in_brickSize", &size.x);
  program->SetUniform3f("in_atlasDimensions", &atlas.x);
}

void vtkRaystageBrickedVolume::Unbind()
{
  this->PageTable->Deactivate();
}

void vtkRaystageBrickedVolume::Release(vtkWindow* window)
{
  this->PageTable->ReleaseGraphicsResources(window);
  this->Resident.clear();
  this->Atlas = raystage::BrickAtlas();
}

double vtkRaystageBrickedVolume::GetResidentBytes() const
{
  const glm::dvec3 texels(this->Atlas.GetAtlasTexels());
  return static_cast<double>(this->Format.BytesPerVoxel) * texels.x * texels.y * texels.z +
    16.0 * this->Layout.GetNumberOfBricks();
}
