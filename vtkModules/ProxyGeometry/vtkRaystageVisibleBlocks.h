/**
 * @class   vtkRaystageVisibleBlocks
 * @brief   Which 8^3-voxel blocks of a volume can be seen, and the tight hull of those.
 *
 * The CPU half of empty-space skipping, no OpenGL: shared by vtkRaystageMapper
 * (through vtkRaystageEmptySpace, which uploads the distance texture) and by
 * vtkRaystageProxyGeometry's Tight option, so both classify blocks the same way.
 *
 * SetVolume() takes the values normalised to [0,1] (vtkRaystageScalars::
 * ReadNormalised()) and builds RaystageCore's BlockMinMaxGrid once; Classify()
 * is cheap to redo when the transfer function changes and gives a
 * raystage::BlockOccupancy; ComputeTightPlanes() turns it into the planes of the
 * 26-DOP around the visible blocks (RaystageCore's TightProxy), texture space.
 * ClassifyBy2D() does the same for a 2D transfer function over (value, gradient
 * magnitude), with the gradient-magnitude grid built on first use.
 */
#ifndef vtkRaystageVisibleBlocks_h
#define vtkRaystageVisibleBlocks_h

#include "RaystageProxyGeometryModule.h" // for export macro

// Plain C++ (GLM) API: hidden from VTK's wrapping tools, which would parse all of GLM.
#ifndef __VTK_WRAP__

#include "BlockClassification.h" // RaystageCore: raystage::BlockOccupancy

#include <memory>
#include <vector>

namespace raystage
{
class BlockMinMaxGrid;
}

class RAYSTAGEPROXYGEOMETRY_EXPORT vtkRaystageVisibleBlocks
{
public:
  vtkRaystageVisibleBlocks();
  ~vtkRaystageVisibleBlocks();
  vtkRaystageVisibleBlocks(const vtkRaystageVisibleBlocks&) = delete;
  void operator=(const vtkRaystageVisibleBlocks&) = delete;

  /// Voxels per block and axis.
  static constexpr int BlockSize = 8;

  /// How samples get their opacity (the 1D classifications of vtkRaystageMapper).
  enum ClassificationKind
  {
    TRANSFER_FUNCTION_1D, ///< opacity table lookup of the value
    PRE_INTEGRATED,       ///< pre-integrated table: ray segments between two values
    INTENSITY             ///< opacity = value (the table is not read)
  };

  /**
   * The volume: values normalised to [0,1] (NaN/Inf count as 0), x fastest,
   * dimensions[0] * dimensions[1] * dimensions[2] of them. Builds the block
   * grid; the values are kept for the gradient-magnitude grid of ClassifyBy2D().
   * False (and no volume) for bad dimensions or a wrong number of values.
   */
  bool SetVolume(std::vector<float> values, const int dimensions[3]);
  bool HasVolume() const { return this->Grid != nullptr; }

  /**
   * Blocks that can be visible under an opacity table of N entries at
   * u = k / (N - 1) with u = value * valueToTable[0] + valueToTable[1] (u
   * clamped to [0,1], linear interpolation: transfer_function_1d.glsl).
   * preIntegrationSize: M of the M x M pre-integration table (0 = N).
   * Every block visible without a volume or with an empty table (not INTENSITY).
   */
  raystage::BlockOccupancy Classify(ClassificationKind kind, const std::vector<float>& opacities,
    const double valueToTable[2], int preIntegrationSize = 0) const;

  /**
   * Blocks that can be visible under a 2D opacity table (width x height, value
   * fastest, texel centres, transfer_function_2d.glsl) looked up at
   * (value * valueTo2D[0] + valueTo2D[1], |g| * gradientTo2D[0] + gradientTo2D[1])
   * where g = differenceToGradient (row-major 3x3) applied to the central
   * differences v[i+1] - v[i-1] of the normalised values.
   */
  raystage::BlockOccupancy ClassifyBy2D(const std::vector<float>& opacity, int width, int height,
    const double valueTo2D[2], const double gradientTo2D[2], const double differenceToGradient[9]);

  /// Every block of the volume visible (for classifications the grid does not model).
  raystage::BlockOccupancy AllVisible() const;

  /**
   * The tight hull of the visible blocks in texture space, 4 doubles
   * (nx, ny, nz, d) per plane keeping n . t + d >= 0; one plane that cuts the
   * whole box away when no block is visible.
   */
  static std::vector<double> ComputeTightPlanes(const raystage::BlockOccupancy& occupancy);

  /**
   * The whole path for one 1D opacity table: SetVolume(), Classify(), ComputeTightPlanes().
   * Empty for a bad volume.
   */
  static std::vector<double> ComputeTightPlanes(std::vector<float> values, const int dimensions[3],
    ClassificationKind kind, const std::vector<float>& opacities, const double valueToTable[2],
    int preIntegrationSize = 0);

private:
  std::unique_ptr<raystage::BlockMinMaxGrid> Grid;
  std::vector<float> Values;
  int Dimensions[3] = { 0, 0, 0 };
  // The grid with gradient-magnitude ranges for ClassifyBy2D and its transform.
  std::unique_ptr<raystage::BlockMinMaxGrid> GradientGrid;
  std::vector<double> GradientGridTransform;
};

#endif // __VTK_WRAP__
#endif
// VTK-HeaderTest-Exclude: vtkRaystageVisibleBlocks.h
