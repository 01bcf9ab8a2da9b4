/**
 * @file BlockMinMaxGrid.h
 * @brief Per-block value (and gradient-magnitude) ranges of a volume, for empty-space skipping.
 *
 * Plain C++ with GLM: no VTK, no OpenGL. The volume is a grid of points (x fastest);
 * blocks cover the *cells* between points: block b along an axis spans points
 * [b*B, min((b+1)*B, n-1)], i.e. texture coordinates [b*B/(n-1), min(1, (b+1)*B/(n-1))]
 * (texture coordinate 0 and 1 are the first and last point centres). Neighbouring blocks
 * share their boundary points.
 *
 * Each block's range is taken over its points plus a one-point apron on every side (clamped
 * to the volume). Any trilinear sample within one voxel of the block's region therefore
 * interpolates only points inside the range, so it lies in [Min, Max]: this absorbs both the
 * interpolation across the block boundary and the imprecision of a shader that computes the
 * block of a sample position with floor() in float (or of GPU filtering near a boundary).
 */
#ifndef RaystageBlockMinMaxGrid_h
#define RaystageBlockMinMaxGrid_h

#include <glm/glm.hpp>

#include <cstddef>
#include <functional>
#include <vector>

namespace raystage
{

/// A closed interval [Min, Max].
struct ValueRange
{
  float Min;
  float Max;
};

/**
 * @brief How a volume of points is cut into blocks of BlockSize cells per axis.
 *
 * BlockDims = ceil((n - 1) / B) per axis (at least 1, also for a single point layer).
 * Block indices are x fastest, like the volume.
 */
struct BlockLayout
{
  glm::ivec3 PointDims{ 1 };
  int BlockSize = 8;
  glm::ivec3 BlockDims{ 1 };

  BlockLayout() = default;
  BlockLayout(const glm::ivec3& pointDims, int blockSize);

  size_t GetNumberOfBlocks() const
  {
    return static_cast<size_t>(this->BlockDims.x) * this->BlockDims.y * this->BlockDims.z;
  }
  size_t Index(const glm::ivec3& block) const
  {
    return (static_cast<size_t>(block.z) * this->BlockDims.y + block.y) * this->BlockDims.x +
      block.x;
  }
  glm::ivec3 BlockOfIndex(size_t index) const;

  /// First and last point of the block's region (inclusive; shared with the neighbours).
  glm::ivec3 FirstPoint(const glm::ivec3& block) const { return block * this->BlockSize; }
  glm::ivec3 LastPoint(const glm::ivec3& block) const;

  /// The block's region in texture space [0,1]^3 (a flat axis spans [0,1]).
  glm::dvec3 TextureMin(const glm::ivec3& block) const;
  glm::dvec3 TextureMax(const glm::ivec3& block) const;

  /// The block holding a point given in voxel (point index) coordinates: floor(p / B), clamped.
  glm::ivec3 BlockOfVoxelPosition(const glm::dvec3& voxel) const;
  /// The same for a texture coordinate t (voxel position t * (n - 1)).
  glm::ivec3 BlockOfTextureCoordinate(const glm::dvec3& t) const;
};

/// Settings of BlockMinMaxGrid::Build.
struct BlockGridOptions
{
  /// Cells per block and axis (>= 2 so that the apron stays within the 26 neighbours).
  int BlockSize = 8;
  /// Also record per-block ranges of the gradient magnitude (for 2D transfer functions).
  bool GradientMagnitude = false;
  /**
   * The gradient is GradientTransform * (v[x+1] - v[x-1], v[y+1] - v[y-1], v[z+1] - v[z-1])
   * with indices clamped to the volume. The default 0.5 * identity is the central difference
   * in normalised value per voxel (index) step. To match shaders/gradient/central_difference.glsl
   * (which divides by 2h in texture space, h = 1 / (n - 1), then applies in_gradientToWorld)
   * use in_gradientToWorld * diag((n - 1) / 2).
   */
  glm::mat3 GradientTransform{ 0.5f };
  /// Worker threads (over z-slabs of blocks); 0 = std::thread::hardware_concurrency().
  int Threads = 0;
  /**
   * Layers of blocks (along z) a worker scans per slab. Build from a SlabSource holds one
   * slab of points per worker: (SlabBlocks * BlockSize + 3) layers of dims.x * dims.y
   * floats, 2 more with GradientMagnitude; the apron layers are read twice.
   */
  int SlabBlocks = 2;
  /// NaN and +-Inf voxels count as this value (0 = the lowest normalised value).
  float NonFiniteValue = 0.0f;
};

/**
 * @brief Min-max of the scalar values (and optionally the gradient magnitude) per block.
 *
 * Built once per volume; the transfer-function-dependent classification
 * (BlockClassification.h) only reads the ranges, so it is cheap to redo.
 */
class BlockMinMaxGrid
{
public:
  BlockMinMaxGrid() = default;

  /**
   * Fills `out` with the values of the points whose z is in [zFirst, zFirst + zCount),
   * x fastest (dims.x * dims.y * zCount floats): a slab of the volume Build(const float*)
   * would read. Build calls it from its worker threads, several at once (for different
   * slabs), so it must be safe to call concurrently. An exception it throws stops the
   * build and is rethrown by Build.
   */
  using SlabSource = std::function<void(int zFirst, int zCount, float* out)>;

  /**
   * @brief Scans the volume (float, x fastest, dims.x * dims.y * dims.z values).
   * @throws std::invalid_argument for non-positive dims, a null pointer or BlockSize < 2.
   */
  static BlockMinMaxGrid Build(
    const float* values, const glm::ivec3& dims, const BlockGridOptions& options = {});

  /**
   * @brief The same grid, bit for bit, with the values read a slab at a time from `source`
   * (no copy of the whole volume: each worker holds one slab, see SlabBlocks).
   * @throws std::invalid_argument as Build(const float*) (an empty source counts as null),
   * and for SlabBlocks < 1; what `source` throws.
   */
  static BlockMinMaxGrid Build(
    const SlabSource& source, const glm::ivec3& dims, const BlockGridOptions& options = {});

  const BlockLayout& GetLayout() const { return this->Layout; }
  const std::vector<ValueRange>& GetValueRanges() const { return this->ValueRanges; }
  bool HasGradientMagnitude() const { return !this->GradientRanges.empty(); }

  /**
   * Per-block range of the magnitude of the gradient a shader computes at any sample within
   * one voxel of the block, the gradient being GradientTransform * (f(p + e_i) - f(p - e_i))_i
   * on the trilinear interpolant f (one-voxel steps, clamp-to-edge addressing). Such a
   * one-voxel difference of a trilinear interpolant is exactly the trilinear interpolation
   * of the per-point clamped differences, so the sample's gradient is a convex combination
   * of the per-point gradients of the block and its apron. Hence Max is the largest
   * per-point magnitude (the norm is convex) and Min the distance from the origin to the
   * box spanned by the per-point gradient components (0 when the box holds the origin; the
   * magnitudes of the points themselves would NOT bound it from below: opposite gradients
   * cancel). Units: those of GradientTransform applied to differences of the normalised
   * value; with the default, normalised value per voxel step.
   */
  const std::vector<ValueRange>& GetGradientMagnitudeRanges() const { return this->GradientRanges; }

  ValueRange GetValueRange(const glm::ivec3& block) const
  {
    return this->ValueRanges[this->Layout.Index(block)];
  }

private:
  /// Points [zFirst, zFirst + zCount) as a pointer to the first of them (x fastest), using
  /// `buffer` (the calling worker's own) when they must be copied.
  using SlabLoader =
    std::function<const float*(int zFirst, int zCount, std::vector<float>& buffer)>;
  static BlockMinMaxGrid BuildFromSlabs(
    const SlabLoader& load, const glm::ivec3& dims, const BlockGridOptions& options);

  BlockLayout Layout;
  std::vector<ValueRange> ValueRanges;
  std::vector<ValueRange> GradientRanges;
};

} // namespace raystage

#endif
