/**
 * @file    vtkRaystageVolumeTexture.h
 * @brief   The scalars as a 3D texture (one, or bricks in an atlas): the resource every frame reads.
 */
#ifndef vtkRaystageVolumeTexture_h
#define vtkRaystageVolumeTexture_h

#include "vtkRaystageResource.h"
#include "vtkRaystageVolumeUpload.h" // for vtkRaystageVolumeFormat, vtkRaystageSharedRanges

#include "vtkType.h" // for vtkMTimeType

#include <array>  // for std::array
#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkDataArray;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkRaystageBrickedVolume;
class vtkShaderProgram;
class vtkWindow;

namespace raystage
{
struct BlockOccupancy;
struct BrickLayoutOptions;
}

/**
 * The scalars as a 3D texture in their own precision (vtkRaystageVolumeUpload):
 * the shader's value, texel * in_volumeScale + in_volumeShift, is the scalar
 * normalised to [0,1] over the finite data range. One texture, or, when raystage::BrickLayout cuts the volume into bricks (an
 * axis past GL_MAX_3D_TEXTURE_SIZE, over the byte budget, or a forced brick
 * size), an atlas of the resident bricks with a page table
 * (vtkRaystageBrickedVolume; the program then samples with parts/volume/bricked).
 */
class vtkRaystageVolumeTexture : public vtkRaystageResource
{
public:
  vtkRaystageVolumeTexture();
  ~vtkRaystageVolumeTexture() override;

  /**
   * Bricking settings for the next Update: the bytes the volume may take as
   * one texture (0: no budget) and the cells per brick to use at most (0:
   * automatic; forces bricking). A change makes the next Update lay out anew.
   */
  void SetBricking(double budgetBytes, int maximumBrickSize);
  /// More than one brick: the program must sample with parts/volume/bricked, after UpdateResidency.
  bool IsBricked() const;
  /**
   * Uploads the texels after an Update. Bricked volumes: makes resident the
   * bricks with a visible block of `occupancy` within two points
   * (raystage::ComputeResidentBricks), or every brick for nullptr, and uploads
   * what is new. A one-texture volume of at least SparseBrickingBytes is cut
   * into bricks (before its texture is uploaded, when it is new) once
   * `occupancy` leaves at most half of them resident: memory for what is
   * visible. It stays bricked until new data is uploaded. False with `error`
   * when the texture cannot be made.
   */
  bool UpdateResidency(
    vtkOpenGLRenderWindow* window, const raystage::BlockOccupancy* occupancy, std::string& error);
  ///@{
  /// Texture bytes in use, bricks resident and bricks (1 and 1 for one texture).
  double GetResidentTextureBytes() const;
  int GetNumberOfResidentBricks() const;
  int GetNumberOfBricks() const;
  int GetNumberOfBrickUploads() const;
  ///@}

  /**
   * Prepares an upload of `scalars` (one component or, by mode/component, of
   * a vector) if they, their values, the mode or the shared range changed
   * since the last upload: range, format and brick layout, with the texels
   * left to UpdateResidency (so the block grid is built before the texture
   * takes its memory). The values are normalised over their own finite
   * range, or over the ranges of `shared` when given (all ranks' pieces of
   * one dataset: the value's, and each component's for components drawn
   * together). False with `error` set when there is no finite value.
   */
  bool Update(vtkOpenGLRenderWindow* window, vtkImageData* image, vtkDataArray* scalars,
    int vectorMode, int component, const vtkRaystageSharedRanges* shared, bool& changed,
    std::string& error);

  const double* GetDataRange() const { return this->DataRange; }
  const int* GetDimensions() const { return this->Dimensions; }
  const vtkRaystageVolumeFormat& GetFormat() const { return this->Format; }

  /// in_volume, in_volumeDimensions, in_volumeScale/Shift (and the page table's when bricked).
  void Bind(vtkShaderProgram* program);
  void UnbindVolume();
  void Release(vtkWindow* window) override;

  /// One-texture volumes smaller than this stay one texture however sparse (bricks cost time).
  static constexpr double SparseBrickingBytes = 64.0 * 1024.0 * 1024.0;

private:
  /// Whether one texture is to be cut into bricks under `occupancy` (see UpdateResidency).
  bool IsWorthBricking(vtkOpenGLRenderWindow* window, const raystage::BlockOccupancy& occupancy);
  raystage::BrickLayoutOptions MakeBrickLayoutOptions(vtkOpenGLRenderWindow* window) const;
  /// Lays out the bricks; false when the volume is one texture (uploaded by Update itself).
  bool LayOutBricks(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, int vectorMode,
    int component);
  bool CreateSingleTexture(vtkOpenGLRenderWindow* window, vtkDataArray* scalars, int vectorMode,
    int component);
  /// CreateSingleTexture of the prepared upload; false with `error` set.
  bool UploadSingleTexture(vtkOpenGLRenderWindow* window, std::string& error);
  // The range to normalise over (found or shared); false when there is no finite value.
  bool FindRange(vtkDataArray* scalars, int vectorMode, int component, const double* sharedRange,
    std::string& error);

  std::unique_ptr<vtkRaystageBrickedVolume> Bricks;
  double BudgetBytes = 0;
  int MaximumBrickSize = 0;
  double UploadedBudgetBytes = -1;
  int UploadedMaximumBrickSize = -1;
  vtkMTimeType UploadTime = 0;
  vtkDataArray* UploadedScalars = nullptr; // identity only
  int UploadedMode = -2;
  int UploadedVectorMode = -1;
  int UploadedComponent = -1;
  bool SparseBricked = false;        // cut into bricks by UpdateResidency, not by size
  bool SingleTexturePending = false; // prepared by Update, for UpdateResidency to upload
  std::array<size_t, 2> SparseChecked = { { 0, 0 } }; // occupancy IsWorthBricking last saw
  double DataRange[2] = { 0, 1 };
  bool SharedRange = false; // DataRange (and the component ranges) were given, not found
  vtkRaystageSharedRanges Shared; // what was given, when SharedRange
  int Dimensions[3] = { 0, 0, 0 };
  vtkRaystageVolumeFormat Format;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageVolumeTexture.h
