/**
 * @class   vtkRaystageEmptySpace
 * @brief   The GPU side of empty-space skipping for vtkRaystageMapper.
 *
 * Classifies the blocks of the uploaded volume for the current transfer
 * function and classification (only when either changed) with
 * vtkRaystageVisibleBlocks (the CPU half, shared with vtkRaystageProxyGeometry's
 * Tight option), uploads the Chebyshev distance of each block to the nearest
 * visible one as an R8 3D texture for shaders/skipping/*.glsl, and keeps the
 * planes of the tight hull of the visible blocks (texture space) for the
 * default proxy.
 */
#ifndef vtkRaystageEmptySpace_h
#define vtkRaystageEmptySpace_h

#include "vtkNew.h"
#include "vtkRaystageBlockRule.h"     // for vtkRaystageBlockRule
#include "vtkRaystageVisibleBlocks.h" // for the block classification
#include "vtkTextureObject.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkWindow;

class vtkRaystageEmptySpace
{
public:
  vtkRaystageEmptySpace();
  ~vtkRaystageEmptySpace();
  vtkRaystageEmptySpace(const vtkRaystageEmptySpace&) = delete;
  void operator=(const vtkRaystageEmptySpace&) = delete;

  /// Voxels per block and axis.
  static constexpr int BlockSize = vtkRaystageVisibleBlocks::BlockSize;

  /**
   * Builds the block grid of the uploaded volume (once per upload) straight
   * from its array, normalised over `range` as the texture's values
   * (vtkRaystageVisibleBlocks::SetVolume()). A reference to the array, not a
   * copy, is kept for the gradient-magnitude ranges a 2D transfer function
   * needs (built on its first use).
   */
  void SetVolume(vtkDataArray* scalars, int vectorMode, int vectorComponent, const double range[2],
    const int dimensions[3]);

  /**
   * The 2D transfer function's opacity (width x height, value fastest, read at
   * texel centres) with the shader's mappings of the normalised value and the
   * gradient magnitude to its coordinates. `time` says when any of it changed.
   */
  void SetTransferFunction2D(const std::vector<float>& opacity, int width, int height,
    const double valueTo2D[2], const double gradientTo2D[2], unsigned long time);

  /**
   * The map from the volume's per-point central differences (v[i+1] - v[i-1]
   * per axis, normalised values) to the shader's world gradient
   * (central_difference.glsl), row-major 3x3.
   */
  void SetDifferenceToGradient(const double matrix[9]);

  /**
   * Classifies the blocks by a classification module's rule (the 2D one with
   * the function of SetTransferFunction2D; NotSkippable counts every block
   * visible) under
   * the 1D table (RGBA entries, u = value * valueToTable[0] + valueToTable[1])
   * and uploads the distance texture. Does nothing when neither changed since
   * the last call (tableTime says when the table changed). False without a
   * grid or on upload failure.
   */
  bool Classify(vtkOpenGLRenderWindow* window, vtkRaystageBlockRule rule,
    const std::vector<float>& table, unsigned long tableTime, const double valueToTable[2],
    int preIntegrationSize);

  /// The blocks that can be visible by the last classification (bricks' residency).
  const raystage::BlockOccupancy& GetOccupancy() const { return this->Occupancy; }

  /// Blocks found empty by the last classification (0 to 1).
  double GetEmptyFraction() const { return this->EmptyFraction; }

  /// Tight hull of the visible blocks: 4 doubles (nx, ny, nz, d) per plane.
  const std::vector<double>& GetTightPlanes() const { return this->TightPlanes; }

  /// The block grid and its difference bounds (the error target's step lengths).
  vtkRaystageVisibleBlocks& GetBlocks() { return this->Blocks; }
  /// Changes at each SetVolume().
  int GetVolumeVersion() const { return this->VolumeVersion; }

  /// Classifications run so far (the lazy-pass counter).
  int GetNumberOfClassifications() const { return this->Classifications; }

  /// The distance texture (no handle before the first classification).
  vtkTextureObject* GetDistanceTexture() { return this->DistanceTexture; }

  /// in_blockDistance, in_blockGridDimensions, in_blockSize (texture must be active).
  void SetUniforms(vtkShaderProgram* program);

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  raystage::BlockOccupancy ClassifyBlocks(vtkRaystageBlockRule rule,
    const std::vector<float>& table, const double valueToTable[2], int preIntegrationSize);
  bool UploadDistances(vtkOpenGLRenderWindow* window, const raystage::BlockOccupancy& occupancy);

  vtkRaystageVisibleBlocks Blocks;
  // The 2D transfer function.
  std::vector<float> Opacity2D;
  int Size2D[2] = { 0, 0 };
  double ValueTo2D[2] = { 1, 0 };
  double GradientTo2D[2] = { 1, 0 };
  std::vector<double> DifferenceToGradient;
  unsigned long Time2D = 0;
  vtkNew<vtkTextureObject> DistanceTexture;
  std::string Key; // what the texture was classified for
  int GridDimensions[3] = { 0, 0, 0 };
  std::vector<double> TightPlanes;
  raystage::BlockOccupancy Occupancy;
  double EmptyFraction = 0.0;
  int Classifications = 0;
  int VolumeVersion = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageEmptySpace.h
