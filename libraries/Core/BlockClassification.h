/**
 * @file BlockClassification.h
 * @brief Which blocks of a BlockMinMaxGrid a transfer function makes invisible.
 *
 * Plain C++ with GLM: no VTK, no OpenGL. Redone on every transfer-function change: each block
 * query is O(1) thanks to prefix counts of the non-zero opacity entries.
 *
 * The opacity tables are modelled as the GPU samples them (see
 * shaders/classification/transfer_function_1d.glsl): u = value * Scale + Shift, clamped to
 * [0,1], then linear interpolation between the N entries at u = k / (N - 1). Over a value
 * interval the interpolated opacity is zero exactly when every entry from floor(u_lo (N-1))
 * to ceil(u_hi (N-1)) is zero (the entries straddling the ends blend into the interval).
 */
#ifndef RaystageBlockClassification_h
#define RaystageBlockClassification_h

#include "BlockMinMaxGrid.h"

#include <cstdint>
#include <vector>

namespace raystage
{

/// u = value * Scale + Shift maps a (normalised) value to the table's [0,1].
struct TableMapping
{
  double Scale = 1.0;
  double Shift = 0.0;

  /// The table spans [lo, hi] of the value (hi > lo).
  static TableMapping FromRange(double lo, double hi)
  {
    return { 1.0 / (hi - lo), -lo / (hi - lo) };
  }
  double operator()(double value) const { return value * this->Scale + this->Shift; }
};

/// Where the N entries of a table sit along its coordinate u in [0,1].
enum class TableSampling
{
  /// Entry k at u = k / (N - 1), looked up at (u * (N - 1) + 0.5) / N: the 1D and the
  /// pre-integration tables (transfer_function_1d.glsl, pre_integrated.glsl).
  EntriesAtEnds,
  /// Entry k at u = (k + 0.5) / N, an image looked up at u itself with clamp-to-edge: the 2D
  /// transfer function (transfer_function_2d.glsl, pixel k covers [k, k + 1] / N).
  TexelCentres,
};

/// Inclusive range [First, Last] of table entries.
struct EntrySpan
{
  int First;
  int Last;
};

/**
 * @brief The entries a linear-filtering lookup may blend for any value of [lo, hi].
 *
 * The span is widened by a small tolerance (1e-3 entry) so that float rounding on the GPU
 * at an exact entry position cannot reach a neighbour the span leaves out.
 */
EntrySpan SpanOfValues(double lo, double hi, const TableMapping& mapping, int tableSize,
  TableSampling sampling = TableSampling::EntriesAtEnds);

/// @brief A 1D opacity table with O(1) "transparent over this value interval" queries.
class OpacityTable1D
{
public:
  /// Entries at u = k / (N - 1); an entry counts as non-zero unless it is <= 0 (NaN counts).
  explicit OpacityTable1D(std::vector<float> opacities, const TableMapping& mapping = {});

  int GetSize() const { return static_cast<int>(this->Opacities.size()); }
  const TableMapping& GetMapping() const { return this->Mapping; }
  const std::vector<float>& GetOpacities() const { return this->Opacities; }

  /// True if no entry of the span is non-zero.
  bool IsTransparent(const EntrySpan& span) const
  {
    return this->NonZeroBefore[span.Last + 1] == this->NonZeroBefore[span.First];
  }
  /// True if the GPU lookup gives zero opacity for every value of [lo, hi].
  bool IsTransparentOver(double lo, double hi) const
  {
    return this->IsTransparent(SpanOfValues(lo, hi, this->Mapping, this->GetSize()));
  }
  /// The GPU lookup: clamp, then linear interpolation between entries.
  double Sample(double value) const;

private:
  std::vector<float> Opacities;
  TableMapping Mapping;
  std::vector<uint32_t> NonZeroBefore; // NonZeroBefore[k] = non-zero entries among 0..k-1
};

/**
 * @brief A 2D opacity table over (value, gradient magnitude) with O(1) rectangle queries.
 *
 * Width entries along the value (u), Height along the gradient magnitude (w), stored
 * value-fastest: opacities[j * Width + i]. Sampled bilinearly with both coordinates clamped,
 * by default as an image (TableSampling::TexelCentres), like transfer_function_2d.glsl.
 * The gradient magnitude is in the units of BlockMinMaxGrid::GetGradientMagnitudeRanges().
 */
class OpacityTable2D
{
public:
  OpacityTable2D(std::vector<float> opacities, int width, int height,
    const TableMapping& valueMapping = {}, const TableMapping& gradientMapping = {},
    TableSampling sampling = TableSampling::TexelCentres);

  int GetWidth() const { return this->Width; }
  int GetHeight() const { return this->Height; }

  /// True if the lookup is zero over the whole rectangle value x gradientMagnitude.
  bool IsTransparentOver(const ValueRange& value, const ValueRange& gradientMagnitude) const;
  /// The GPU lookup: clamp, then bilinear interpolation.
  double Sample(double value, double gradientMagnitude) const;

private:
  std::vector<float> Opacities;
  int Width;
  int Height;
  TableMapping ValueMapping;
  TableMapping GradientMapping;
  TableSampling Sampling;
  // Summed-area table of non-zero entries, (Width + 1) x (Height + 1), zero first row/column.
  std::vector<uint32_t> NonZeroArea;
};

/**
 * @brief Result of a classification: one byte per block, 1 = must sample, 0 = empty.
 *
 * Upload Occupied as a BlockDims-sized R8 3D texture and read it with texelFetch at the
 * block index floor(t * (PointDims - 1) / BlockSize) (blocks are not aligned with the
 * volume's texels, so normalised texture coordinates would be wrong).
 */
struct BlockOccupancy
{
  BlockLayout Layout;
  std::vector<uint8_t> Occupied;
  size_t OccupiedBlocks = 0;
  size_t EmptyBlocks = 0;

  bool IsOccupied(const glm::ivec3& block) const
  {
    return this->Occupied[this->Layout.Index(block)] != 0;
  }
  double GetEmptyFraction() const
  {
    return this->Occupied.empty() ? 0.0
                                  : static_cast<double>(this->EmptyBlocks) / this->Occupied.size();
  }
};

/// @brief 1D transfer function: a block is empty if the opacity is zero over its value range.
BlockOccupancy ClassifyBlocks(const BlockMinMaxGrid& grid, const OpacityTable1D& table);

/**
 * @brief 2D transfer function: empty if zero over value range x gradient-magnitude range.
 * @throws std::invalid_argument if the grid was built without gradient magnitudes.
 */
BlockOccupancy ClassifyBlocks(const BlockMinMaxGrid& grid, const OpacityTable2D& table);

/**
 * @brief Pre-integrated 1D transfer function: classification of ray *segments*.
 *
 * A segment between samples s_f, s_b has non-zero pre-integrated opacity only if the 1D
 * opacity is non-zero somewhere in [min(s_f,s_b), max(s_f,s_b)]. A block is classified
 * with the union of its value range and those of its 26 neighbours (the "dilated" range).
 * Guarantee: a segment with non-zero opacity whose two ends lie in the same or in
 * neighbouring blocks (true whenever the step is shorter than BlockSize voxels) has BOTH end
 * blocks occupied. Hence the shader may drop every segment that has at least one end in an
 * empty block. Proof: say the end in block A is in an empty block and the other end is in A
 * or a neighbour N of A. s_f and s_b both lie in range(A) U range(N), which is inside A's
 * dilated range, so [min, max] of the segment is inside it too, where the opacity is zero.
 * (Classifying with each block's own range only is not enough: a segment from a block of
 * low values to one of high values spans values that neither block holds.)
 *
 * @param preIntegrationTableSize resolution M of the M x M pre-integration table when it
 *   differs from the 1D table (0 = same as the 1D table). Its bilinear lookup blends the
 *   entries around (s_f, s_b), so the value interval is first widened to that table's grid.
 */
BlockOccupancy ClassifyBlocksPreIntegrated(
  const BlockMinMaxGrid& grid, const OpacityTable1D& table, int preIntegrationTableSize = 0);

/**
 * @brief Chebyshev distance (in blocks) from each block to the nearest occupied block.
 *
 * 0 for occupied blocks, capped at 255; 255 everywhere if no block is occupied. A value d > 0
 * means every block within Chebyshev distance d - 1 is empty, so a ray may jump to the exit
 * of the box of blocks [b - (d - 1), b + (d - 1)] (which is b's own box for d = 1). Blocks
 * outside the grid count as empty. Upload as an R8UI (or R8 * 255) 3D texture of BlockDims.
 */
std::vector<uint8_t> ComputeEmptyBlockDistance(const BlockOccupancy& occupancy);

} // namespace raystage

#endif
