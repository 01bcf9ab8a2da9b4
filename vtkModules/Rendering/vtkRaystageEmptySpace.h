/**
 * @class   vtkRaystageEmptySpace
 * @brief   The GPU side of empty-space skipping for vtkRaystageMapper.
 *
 * Holds the block min-max grid of the uploaded volume (RaystageCore's
 * BlockMinMaxGrid), classifies its blocks for the current transfer function
 * and classification (only when either changed), uploads the Chebyshev
 * distance of each block to the nearest visible one as an R8 3D texture for
 * shaders/skipping/*.glsl, and keeps the planes of the tight hull of the
 * visible blocks (texture space) for the default proxy.
 */
#ifndef vtkRaystageEmptySpace_h
#define vtkRaystageEmptySpace_h

#include "vtkNew.h"
#include "vtkTextureObject.h"

#include <memory>
#include <string>
#include <vector>

class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkWindow;
namespace raystage
{
class BlockMinMaxGrid;
struct BlockOccupancy;
}

class vtkRaystageEmptySpace
{
public:
  vtkRaystageEmptySpace();
  ~vtkRaystageEmptySpace();
  vtkRaystageEmptySpace(const vtkRaystageEmptySpace&) = delete;
  void operator=(const vtkRaystageEmptySpace&) = delete;

  /// Voxels per block and axis.
  static constexpr int BlockSize = 8;

  /// Builds the block grid of a volume normalised to [0,1] (once per upload).
  void SetVolume(const float* values, const int dimensions[3]);

  /**
   * Classifies the blocks for a classification ("transfer_function_1d",
   * "pre_integrated", "intensity"; others count every block visible) under
   * the 1D table (RGBA entries, u = value * valueToTable[0] + valueToTable[1])
   * and uploads the distance texture. Does nothing when neither changed since
   * the last call (tableTime says when the table changed). False without a
   * grid or on upload failure.
   */
  bool Classify(vtkOpenGLRenderWindow* window, const std::string& classification,
    const std::vector<float>& table, unsigned long tableTime, const double valueToTable[2],
    int preIntegrationSize);

  /// Blocks found empty by the last classification (0 to 1).
  double GetEmptyFraction() const { return this->EmptyFraction; }

  /// Tight hull of the visible blocks: 4 doubles (nx, ny, nz, d) per plane.
  const std::vector<double>& GetTightPlanes() const { return this->TightPlanes; }

  /// Classifications run so far (the lazy-pass counter).
  int GetNumberOfClassifications() const { return this->Classifications; }

  /// The distance texture (no handle before the first classification).
  vtkTextureObject* GetDistanceTexture() { return this->DistanceTexture; }

  /// in_blockDistance, in_blockGridDimensions, in_blockSize (texture must be active).
  void SetUniforms(vtkShaderProgram* program);

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  raystage::BlockOccupancy ClassifyByTable(bool preIntegrated, const std::vector<float>& table,
    const double valueToTable[2], int preIntegrationSize) const;
  bool UploadDistances(vtkOpenGLRenderWindow* window, const raystage::BlockOccupancy& occupancy);
  void KeepTightPlanes(const raystage::BlockOccupancy& occupancy);

  std::unique_ptr<raystage::BlockMinMaxGrid> Grid;
  vtkNew<vtkTextureObject> DistanceTexture;
  std::string Key; // what the texture was classified for
  int GridDimensions[3] = { 0, 0, 0 };
  std::vector<double> TightPlanes;
  double EmptyFraction = 0.0;
  int Classifications = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageEmptySpace.h
