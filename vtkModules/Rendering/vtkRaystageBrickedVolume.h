/**
 * @file    vtkRaystageBrickedVolume.h
 * @brief   A volume cut into bricks: the atlas uploads and the page table (vtkRaystageVolumeTexture).
 *
 * When raystage::BrickLayout cuts the volume into more than one brick (an axis
 * past GL_MAX_3D_TEXTURE_SIZE, the volume over the mapper's
 * MaximumTextureMemory, or a forced brick size), the volume texture becomes an
 * atlas of the resident bricks and this class keeps it: which bricks are
 * resident (the visible blocks' bricks, or all of them), their slots
 * (raystage::BrickAtlas), the page table texture read by
 * shaders/volume/bricked.glsl, and the uploads. Each brick is read from the
 * scalars row by row in the single texture's format (vtkRaystageVolumeUpload::
 * ReadTexels: R8/R16 for 8/16-bit integers, R32F otherwise) and sent one layer at a time with
 * glTexSubImage3D: no full-size copy. Slot texels past a partial brick's last
 * point repeat it (clamp-to-edge within the slot).
 */
#ifndef vtkRaystageBrickedVolume_h
#define vtkRaystageBrickedVolume_h

#include "BrickLayout.h" // RaystageCore
#include "vtkRaystageVolumeUpload.h" // for vtkRaystageVolumeFormat

#include "vtkNew.h"
#include "vtkTextureObject.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkWindow;

class vtkRaystageBrickedVolume
{
public:
  vtkRaystageBrickedVolume();
  ~vtkRaystageBrickedVolume();
  vtkRaystageBrickedVolume(const vtkRaystageBrickedVolume&) = delete;
  void operator=(const vtkRaystageBrickedVolume&) = delete;

  /**
   * A new volume (or layout): its scalars (read as vtkRaystageScalars::
   * ReadNormalisedTuples with the mode, component and range), and no brick resident.
   */
  void SetVolume(const raystage::BrickLayout& layout, vtkDataArray* scalars, int vectorMode,
    int component, const double range[2], const vtkRaystageVolumeFormat& format);
  const raystage::BrickLayout& GetLayout() const { return this->Layout; }

  /**
   * Makes exactly the flagged bricks resident (one flag per brick), uploading
   * those not in the atlas yet into `atlas` (the volume texture), and rebuilds
   * the page table. Nothing is done when the flags are those of the last call.
   * False with `error` set when the resident bricks do not fit one 3D texture.
   */
  bool UpdateResidency(vtkOpenGLRenderWindow* window, vtkTextureObject* atlas,
    const std::vector<uint8_t>& resident, std::string& error);

  /// in_pageTable, in_brickGridDimensions, in_brickSize, in_atlasDimensions (the atlas is bound
  /// by the owner as in_volume).
  void Bind(vtkShaderProgram* program);
  void Unbind();
  void Release(vtkWindow* window);

  /// Texture bytes resident: the atlas and the page table.
  double GetResidentBytes() const;
  int GetNumberOfResidentBricks() const { return static_cast<int>(this->Atlas.GetNumberOfResidentBricks()); }
  int GetNumberOfBricks() const { return static_cast<int>(this->Layout.GetNumberOfBricks()); }
  /// Bricks uploaded so far (a residency change uploads only what is new).
  int GetNumberOfBrickUploads() const { return this->BrickUploads; }

private:
  bool AllocateAtlas(vtkOpenGLRenderWindow* window, vtkTextureObject* atlas);
  void UploadBrick(vtkTextureObject* atlas, size_t index, std::vector<unsigned char>& layer);
  void UploadPageTable(vtkOpenGLRenderWindow* window);

  raystage::BrickLayout Layout;
  raystage::BrickAtlas Atlas;
  std::vector<uint8_t> Resident; // of the last UpdateResidency
  std::vector<float> Constants;  // each brick's first point: what it reads as when not resident
  vtkDataArray* Scalars = nullptr;
  int VectorMode = -1;
  int Component = 0;
  double Range[2] = { 0, 1 };
  vtkRaystageVolumeFormat Format; // texels of the atlas
  vtkNew<vtkTextureObject> PageTable;
  int BrickUploads = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageBrickedVolume.h
