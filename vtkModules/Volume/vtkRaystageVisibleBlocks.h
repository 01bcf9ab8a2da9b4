/**
 * @class   vtkRaystageVisibleBlocks
 * @brief   Which 8^3-voxel blocks of a volume can be seen, and the tight hull of those.
 *
 * The CPU half of empty-space skipping, no OpenGL: shared by vtkRaystageMapper
 * (through vtkRaystageEmptySpace, which uploads the distance texture) and by
 * vtkRaystageProxyGeometry's Tight option, so both classify blocks the same way.
 *
 * SetVolume() takes the scalar array with the range it is normalised over
 * (as vtkRaystageScalars::ReadNormalised() normalises it) and builds RaystageCore's
 * BlockMinMaxGrid once, reading the array a slab at a time (no copy of the
 * volume; threaded by the core over slabs); Classify()
 * is cheap to redo when the transfer function changes and gives a
 * raystage::BlockOccupancy; ComputeTightPlanes() turns it into the planes of the
 * 26-DOP around the visible blocks (RaystageCore's TightProxy), texture space.
 * ClassifyBy2D() does the same for a 2D transfer function over (value, gradient
 * magnitude), with the gradient-magnitude grid built on first use from the
 * same array (a reference to it is kept, not its values; rebuilt when the
 * array was modified since).
 */
#ifndef vtkRaystageVisibleBlocks_h
#define vtkRaystageVisibleBlocks_h

#include "RaystageVolumeModule.h" // for export macro

// Plain C++ (GLM) API: hidden from VTK's wrapping tools, which would parse all of GLM.
#ifndef __VTK_WRAP__

#include "vtkRaystageBlockRule.h" // for vtkRaystageBlockRule
#include "BlockClassification.h" // RaystageCore: raystage::BlockOccupancy
#include "vtkRaystageScalars.h"  // for vtkRaystageScalars::Normalisation
#include "vtkSmartPointer.h"      // for the array kept
#include "vtkType.h"              // for vtkMTimeType

#include <memory>
#include <vector>

class vtkDataArray;

namespace raystage
{
class BlockMinMaxGrid;
struct BlockGridOptions;
}

class RAYSTAGEVOLUME_EXPORT vtkRaystageVisibleBlocks
{
public:
  vtkRaystageVisibleBlocks();
  ~vtkRaystageVisibleBlocks();
  vtkRaystageVisibleBlocks(const vtkRaystageVisibleBlocks&) = delete;
  void operator=(const vtkRaystageVisibleBlocks&) = delete;

  /// Voxels per block and axis.
  static constexpr int BlockSize = 8;

  /**
   * The volume: one value per tuple of `scalars` (a component or the magnitude,
   * as vtkRaystageScalars reads them with vectorMode and vectorComponent),
   * normalised over `range` bit for bit as vtkRaystageScalars::ReadNormalised()
   * (NaN/Inf count as 0), points x fastest over `dimensions`. Builds the block
   * grid from slabs of the array (vtkRaystageScalars::ReadNormalisedTuples());
   * keeps a reference to the array (not a copy) for the gradient-magnitude grid
   * of ClassifyBy2D(). Call it again when the values change. False (and no
   * volume) for no array, bad dimensions or a number of tuples that does not
   * match them.
   */
  bool SetVolume(vtkDataArray* scalars, int vectorMode, int vectorComponent,
    const double range[2], const int dimensions[3]);
  bool HasVolume() const { return this->Grid != nullptr; }

  /**
   * Blocks that can be visible under an opacity table of N entries at
   * u = k / (N - 1) with u = value * valueToTable[0] + valueToTable[1] (u
   * clamped to [0,1], linear interpolation: transfer_function_1d.glsl).
   * preIntegrationSize: M of the M x M pre-integration table (0 = N).
   * Rules Table1D, PreIntegrated and Intensity (Table2D: ClassifyBy2D). Every
   * block visible for other rules, without a volume or with an empty table
   * (not Intensity).
   */
  raystage::BlockOccupancy Classify(vtkRaystageBlockRule rule, const std::vector<float>& opacities,
    const double valueToTable[2], int preIntegrationSize = 0) const;

  /**
   * Blocks that can be visible under a 2D opacity table (width x height, value
   * fastest, texel centres, transfer_function_2d.glsl) looked up at
   * (value * valueTo2D[0] + valueTo2D[1], |g| * gradientTo2D[0] + gradientTo2D[1])
   * where g = differenceToGradient (row-major 3x3) applied to the central
   * differences v[i+1] - v[i-1] of the normalised values. The gradient grid is
   * built on first use, and again for another transform or when the array was
   * modified since (every block visible if it no longer matches the dimensions).
   */
  raystage::BlockOccupancy ClassifyBy2D(const std::vector<float>& opacity, int width, int height,
    const double valueTo2D[2], const double gradientTo2D[2], const double differenceToGradient[9]);

  ///@{
  /// The value grid and the gradient-magnitude grid (null before SetVolume() and
  /// before the first ClassifyBy2D()): for tests and statistics.
  const raystage::BlockMinMaxGrid* GetGrid() const { return this->Grid.get(); }
  const raystage::BlockMinMaxGrid* GetGradientGrid() const { return this->GradientGrid.get(); }
  ///@}

  /**
   * Per block (the grid's order), the bound of the value's derivative along a unit
   * direction of index space (raystage::BuildBlockDifferenceBounds): what the
   * error-targeted step lengths read. Built on first use from the array (again
   * after SetVolume() or when the array was modified); empty without a volume.
   */
  const std::vector<float>& GetDifferenceBounds();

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
  static std::vector<double> ComputeTightPlanes(vtkDataArray* scalars, int vectorMode,
    int vectorComponent, const double range[2], const int dimensions[3], vtkRaystageBlockRule rule,
    const std::vector<float>& opacities, const double valueToTable[2], int preIntegrationSize = 0);

private:
  // A grid of the array's current values, read a slab at a time; null on failure.
  std::unique_ptr<raystage::BlockMinMaxGrid> BuildGrid(
    const raystage::BlockGridOptions& options) const;
  bool GradientGridIsCurrent(const std::vector<double>& transform) const;

  std::unique_ptr<raystage::BlockMinMaxGrid> Grid;
  // The volume's array (a reference, not a copy) and how its values are read.
  vtkSmartPointer<vtkDataArray> Scalars;
  int VectorMode = -1;
  int VectorComponent = 0;
  vtkRaystageScalars::Normalisation Normalisation; // found once per SetVolume()
  int Dimensions[3] = { 0, 0, 0 };
  // The grid with gradient-magnitude ranges for ClassifyBy2D, its transform and
  // the array's modification time it was built at.
  std::unique_ptr<raystage::BlockMinMaxGrid> GradientGrid;
  std::vector<double> GradientGridTransform;
  vtkMTimeType GradientGridTime = 0;
  // The difference bounds and the array's modification time they were built at.
  std::vector<float> DifferenceBounds;
  vtkMTimeType DifferenceBoundsTime = 0;
};

#endif // __VTK_WRAP__
#endif
// VTK-HeaderTest-Exclude: vtkRaystageVisibleBlocks.h
