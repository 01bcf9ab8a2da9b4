/**
 * @file BrickLayout.h
 * @brief How a volume too large for one 3D texture is cut into bricks and packed into an atlas.
 *
 * Plain C++ with GLM: no VTK, no OpenGL. A volume of points (x fastest) that fits the
 * texture limit on every axis and the byte budget is one brick: today's single texture, with
 * no page table. Otherwise it is cut into bricks of S cells per axis (S per axis, at most the
 * default or forced size and never more than the axis has) that share one point layer with
 * their neighbour: brick b along an axis spans points [b*S, min((b+1)*S, n-1)], and a
 * trilinear sample at voxel position p is read from brick min(floor(p / S), bricks - 1), at
 * p - b*S within it. Every point such a sample interpolates lies in that brick, so bricks are
 * seamless without any further overlap (the sampler of shaders/volume/bricked.glsl).
 *
 * The resident bricks are packed into a 3D atlas of slots of (S+1)^3 texels (each axis of
 * the atlas within the texture limit). A page table, one entry per brick, gives each
 * resident brick its atlas offset and each other brick a constant value from its own range (the caller's: e.g. its first point).
 */
#ifndef RaystageBrickLayout_h
#define RaystageBrickLayout_h

#include "BlockClassification.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace raystage
{

/// Settings of BrickLayout::Choose.
struct BrickLayoutOptions
{
  /// Texels per axis one 3D texture holds (GL_MAX_3D_TEXTURE_SIZE).
  int TextureLimit = 2048;
  /// Bytes the volume may take as one texture before it is bricked (0: no budget).
  double BudgetBytes = 0.0;
  /// Bytes per voxel of the texture (1, 2 or 4).
  int BytesPerVoxel = 4;
  /// Cells per brick and axis to use at most (0: automatic); also forces bricking.
  int MaximumBrickSize = 0;
};

/**
 * @brief The bricks of a volume: their size, grid and point regions.
 *
 * Brick indices are x fastest, like the volume.
 */
class BrickLayout
{
public:
  /// Cells per brick and axis when bricking is needed and no size is forced.
  static constexpr int DefaultBrickSize = 64;

  BrickLayout() = default;

  /**
   * @brief The layout for a volume of pointDims points under the options.
   * @throws std::invalid_argument for non-positive dims, a limit under 2 or bytes per voxel < 1.
   */
  static BrickLayout Choose(const glm::ivec3& pointDims, const BrickLayoutOptions& options);

  /// One brick holding the whole volume: sampled as one texture, no page table.
  bool IsSingleBrick() const { return this->Single; }
  const glm::ivec3& GetPointDims() const { return this->PointDims; }
  /// Cells per brick and axis (S).
  const glm::ivec3& GetBrickSize() const { return this->BrickSize; }
  /// Bricks per axis.
  const glm::ivec3& GetBrickDims() const { return this->BrickDims; }
  /// Texels per axis of one atlas slot: S + 1 (the whole volume for a single brick).
  glm::ivec3 GetSlotTexels() const;
  size_t GetNumberOfBricks() const
  {
    return static_cast<size_t>(this->BrickDims.x) * this->BrickDims.y * this->BrickDims.z;
  }
  size_t Index(const glm::ivec3& brick) const
  {
    return (static_cast<size_t>(brick.z) * this->BrickDims.y + brick.y) * this->BrickDims.x +
      brick.x;
  }
  glm::ivec3 BrickOfIndex(size_t index) const;

  /// First and last point of a brick's region (inclusive; shared with the neighbours).
  glm::ivec3 FirstPoint(const glm::ivec3& brick) const { return brick * this->BrickSize; }
  glm::ivec3 LastPoint(const glm::ivec3& brick) const;

  /// The shader's rule: the brick a voxel position p (clamped to the volume) is read from.
  glm::ivec3 BrickOfVoxelPosition(const glm::dvec3& p) const;

private:
  bool Single = true;
  glm::ivec3 PointDims{ 1 };
  glm::ivec3 BrickSize{ 1 };
  glm::ivec3 BrickDims{ 1 };
};

/**
 * Points a brick's region is dilated by before asking whether a visible block touches it.
 *
 * Why 2 keeps gradients (and every other read) at visible samples exact: a sample is
 * only taken in a block the classification found visible (empty ones are skipped), at
 * voxel position p within that block's points [a, b]. Its gradient taps (central,
 * forward, backward differences and Sobel) lie at most one voxel away, in [a-1, b+1],
 * and each tap is read whole from the brick holding its position, so every brick whose
 * cells meet [a-1, b+1] must be resident: a dilation of 1 in exact arithmetic. The second
 * point absorbs the float rounding of the shader's block and brick indices (floor of a
 * float position, up to a voxel off at the block edges; the block grid's one-point
 * apron covers the same slack for the opacity). Reads beyond one voxel of a visible
 * sample (the pre-integrated entry and exit segments, MIP and friends) are not covered:
 * those configurations keep every brick resident.
 */
constexpr int BrickResidencyDilation = 2;

/**
 * @brief 1 for each brick that must be resident: a visible block lies within its region
 * dilated by `dilation` points.
 * @throws std::invalid_argument when the occupancy is for other point dimensions.
 */
std::vector<uint8_t> ComputeResidentBricks(const BrickLayout& layout,
  const BlockOccupancy& occupancy, int dilation = BrickResidencyDilation);

/// What BrickAtlas::Update changed.
struct AtlasChange
{
  bool Reallocated = false;    ///< a new atlas (size changed): every listed brick is new
  std::vector<size_t> Uploads; ///< bricks to upload into their slots
};

/**
 * @brief Slots of the resident bricks in a 3D atlas, and the page table.
 *
 * Update keeps the slots of bricks that stay resident and places newly resident ones in
 * free slots while the atlas has room and is at most 1.1 times what is needed (or no
 * tighter packing exists); else it packs all resident bricks into a new atlas of the
 * fewest slots within the limit.
 */
class BrickAtlas
{
public:
  /// Slot value of a non-resident brick.
  static constexpr int NoSlot = -1;

  /**
   * @brief Assigns slots for the resident flags (one per brick of `layout`).
   * @throws std::length_error when the resident bricks do not fit any atlas within the
   *   limit, std::invalid_argument for a wrong number of flags.
   */
  AtlasChange Update(const BrickLayout& layout, const std::vector<uint8_t>& resident,
    int textureLimit);

  /// Slots per axis and texels per axis of the atlas.
  const glm::ivec3& GetSlotGrid() const { return this->SlotGrid; }
  glm::ivec3 GetAtlasTexels() const { return this->SlotGrid * this->SlotTexels; }
  size_t GetCapacity() const
  {
    return static_cast<size_t>(this->SlotGrid.x) * this->SlotGrid.y * this->SlotGrid.z;
  }
  size_t GetNumberOfResidentBricks() const { return this->Resident; }
  /// The slot of each brick, NoSlot when not resident.
  const std::vector<int>& GetSlots() const { return this->Slots; }
  /// The texel offset of a slot in the atlas.
  glm::ivec3 SlotOffset(int slot) const;

  /**
   * The page table, one RGBA entry per brick (x fastest): resident bricks have their atlas
   * offset in texels in xyz and -1 in w; the others 0 in xyz and their constant (>= 0) in w.
   */
  std::vector<glm::vec4> PageTable(const std::vector<float>& constants) const;

  /// The fewest slots (x, y, z) holding `count` slots, each axis within maxSlots.
  static glm::ivec3 PackSlots(size_t count, const glm::ivec3& maxSlots, const glm::ivec3& texels);

private:
  AtlasChange Repack(const std::vector<uint8_t>& resident, const glm::ivec3& maxSlots);

  glm::ivec3 SlotTexels{ 0 };
  glm::ivec3 BrickDims{ 0 };
  glm::ivec3 SlotGrid{ 0 };
  std::vector<int> Slots;
  size_t Resident = 0;
};

} // namespace raystage

#endif
