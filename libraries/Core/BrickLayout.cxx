#include "BrickLayout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace raystage
{

namespace
{
int CeilDiv(int a, int b)
{
  return (a + b - 1) / b;
}
} // namespace

BrickLayout BrickLayout::Choose(const glm::ivec3& pointDims, const BrickLayoutOptions& options)
{
  if (glm::any(glm::lessThan(pointDims, glm::ivec3(1))) || options.TextureLimit < 2 ||
    options.BytesPerVoxel < 1)
  {
    throw std::invalid_argument("BrickLayout: dimensions must be positive, the texture limit at "
                                "least 2 and the bytes per voxel at least 1");
  }
  BrickLayout layout;
  layout.PointDims = pointDims;
  const double bytes = static_cast<double>(pointDims.x) * pointDims.y * pointDims.z *
    options.BytesPerVoxel;
  const bool overLimit = glm::any(glm::greaterThan(pointDims, glm::ivec3(options.TextureLimit)));
  const bool overBudget = options.BudgetBytes > 0.0 && bytes > options.BudgetBytes;
  if (!overLimit && !overBudget && options.MaximumBrickSize <= 0)
  {
    layout.BrickSize = glm::max(pointDims - 1, glm::ivec3(1));
    return layout;
  }
  int size = options.MaximumBrickSize > 0 ? options.MaximumBrickSize : DefaultBrickSize;
  size = std::max(1, std::min(size, options.TextureLimit - 1));
  for (int axis = 0; axis < 3; ++axis)
  {
    const int cells = pointDims[axis] - 1;
    layout.BrickSize[axis] = std::max(1, std::min(size, cells));
    layout.BrickDims[axis] = std::max(1, CeilDiv(cells, layout.BrickSize[axis]));
  }
  layout.Single = layout.GetNumberOfBricks() == 1;
  return layout;
}

glm::ivec3 BrickLayout::GetSlotTexels() const
{
  return this->Single ? this->PointDims : glm::min(this->BrickSize + 1, this->PointDims);
}

glm::ivec3 BrickLayout::BrickOfIndex(size_t index) const
{
  const size_t plane = static_cast<size_t>(this->BrickDims.x) * this->BrickDims.y;
  return glm::ivec3(static_cast<int>(index % this->BrickDims.x),
    static_cast<int>((index / this->BrickDims.x) % this->BrickDims.y),
    static_cast<int>(index / plane));
}

glm::ivec3 BrickLayout::LastPoint(const glm::ivec3& brick) const
{
  return glm::min((brick + 1) * this->BrickSize, this->PointDims - 1);
}

glm::ivec3 BrickLayout::BrickOfVoxelPosition(const glm::dvec3& p) const
{
  const glm::dvec3 clamped = glm::clamp(p, glm::dvec3(0.0), glm::dvec3(this->PointDims - 1));
  const glm::ivec3 brick(glm::floor(clamped / glm::dvec3(this->BrickSize)));
  return glm::clamp(brick, glm::ivec3(0), this->BrickDims - 1);
}

//------------------------------------------------------------------------------
std::vector<uint8_t> ComputeResidentBricks(
  const BrickLayout& layout, const BlockOccupancy& occupancy, int dilation)
{
  const BlockLayout& blocks = occupancy.Layout;
  if (blocks.PointDims != layout.GetPointDims() ||
    occupancy.Occupied.size() != blocks.GetNumberOfBlocks())
  {
    throw std::invalid_argument("ComputeResidentBricks: the occupancy is for another volume");
  }
  const glm::ivec3 last = layout.GetPointDims() - 1;
  const int b = blocks.BlockSize;
  std::vector<uint8_t> resident(layout.GetNumberOfBricks(), 0);
  for (size_t i = 0; i < resident.size(); ++i)
  {
    const glm::ivec3 brick = layout.BrickOfIndex(i);
    const glm::ivec3 lo = glm::max(layout.FirstPoint(brick) - dilation, glm::ivec3(0));
    const glm::ivec3 hi = glm::min(layout.LastPoint(brick) + dilation, last);
    // Block j spans points [j*b, min((j+1)*b, n-1)]: it meets [lo, hi] when j*b <= hi and
    // (j+1)*b >= lo.
    const glm::ivec3 first = glm::max((lo + b - 1) / b - 1, glm::ivec3(0));
    const glm::ivec3 final = glm::min(hi / b, blocks.BlockDims - 1);
    for (int z = first.z; z <= final.z && !resident[i]; ++z)
    {
      for (int y = first.y; y <= final.y && !resident[i]; ++y)
      {
        for (int x = first.x; x <= final.x && !resident[i]; ++x)
        {
          resident[i] = occupancy.IsOccupied(glm::ivec3(x, y, z)) ? 1 : 0;
        }
      }
    }
  }
  return resident;
}

//------------------------------------------------------------------------------
glm::ivec3 BrickAtlas::PackSlots(
  size_t count, const glm::ivec3& maxSlots, const glm::ivec3& texels)
{
  glm::ivec3 best(0);
  size_t bestTotal = 0;
  long long bestExtent = 0;
  const size_t n = std::max<size_t>(count, 1);
  for (size_t sx = 1; sx <= std::min<size_t>(maxSlots.x, n); ++sx)
  {
    const size_t rows = (n + sx - 1) / sx;
    for (size_t sy = 1; sy <= std::min<size_t>(maxSlots.y, rows); ++sy)
    {
      const size_t sz = (n + sx * sy - 1) / (sx * sy);
      if (sz > static_cast<size_t>(maxSlots.z))
      {
        continue;
      }
      const size_t total = sx * sy * sz;
      const long long extent = std::max({ static_cast<long long>(sx) * texels.x,
        static_cast<long long>(sy) * texels.y, static_cast<long long>(sz) * texels.z });
      if (bestTotal == 0 || total < bestTotal || (total == bestTotal && extent < bestExtent))
      {
        best = glm::ivec3(static_cast<int>(sx), static_cast<int>(sy), static_cast<int>(sz));
        bestTotal = total;
        bestExtent = extent;
      }
    }
  }
  return best;
}

AtlasChange BrickAtlas::Update(
  const BrickLayout& layout, const std::vector<uint8_t>& resident, int textureLimit)
{
  if (resident.size() != layout.GetNumberOfBricks())
  {
    throw std::invalid_argument("BrickAtlas: one resident flag per brick is needed");
  }
  const glm::ivec3 texels = layout.GetSlotTexels();
  const glm::ivec3 maxSlots = glm::ivec3(textureLimit) / texels;
  if (glm::any(glm::lessThan(maxSlots, glm::ivec3(1))))
  {
    throw std::length_error("BrickAtlas: a brick is larger than the texture limit");
  }
  const size_t count = static_cast<size_t>(std::count(resident.begin(), resident.end(), 1));
  const size_t needed = std::max<size_t>(count, 1);
  // Memory for what is visible: an atlas over 1.1 x what is needed shrinks
  // when a tighter packing exists (a residency change then re-uploads the
  // resident bricks once).
  const glm::ivec3 tight = PackSlots(needed, maxSlots, texels);
  const size_t tightCapacity = static_cast<size_t>(tight.x) * tight.y * tight.z;
  const bool oversized = 10 * this->GetCapacity() > 11 * needed && tightCapacity > 0 &&
    tightCapacity < this->GetCapacity();
  if (texels != this->SlotTexels || layout.GetBrickDims() != this->BrickDims ||
    this->Slots.size() != resident.size() || needed > this->GetCapacity() || oversized)
  {
    this->SlotTexels = texels;
    this->BrickDims = layout.GetBrickDims();
    return this->Repack(resident, maxSlots);
  }
  // Keep the slots of bricks that stay; free the others; fill free slots with new ones.
  std::vector<uint8_t> used(this->GetCapacity(), 0);
  for (size_t i = 0; i < resident.size(); ++i)
  {
    int& slot = this->Slots[i];
    slot = resident[i] ? slot : NoSlot;
    if (slot != NoSlot)
    {
      used[slot] = 1;
    }
  }
  AtlasChange change;
  size_t next = 0;
  for (size_t i = 0; i < resident.size(); ++i)
  {
    if (resident[i] && this->Slots[i] == NoSlot)
    {
      while (used[next])
      {
        ++next;
      }
      used[next] = 1;
      this->Slots[i] = static_cast<int>(next);
      change.Uploads.push_back(i);
    }
  }
  this->Resident = count;
  return change;
}

AtlasChange BrickAtlas::Repack(const std::vector<uint8_t>& resident, const glm::ivec3& maxSlots)
{
  const size_t count = static_cast<size_t>(std::count(resident.begin(), resident.end(), 1));
  const glm::ivec3 grid = PackSlots(count, maxSlots, this->SlotTexels);
  if (grid.x == 0)
  {
    this->Slots.clear();
    this->SlotGrid = glm::ivec3(0);
    throw std::length_error("BrickAtlas: the resident bricks do not fit one 3D texture");
  }
  this->SlotGrid = grid;
  this->Slots.assign(resident.size(), NoSlot);
  AtlasChange change;
  change.Reallocated = true;
  int slot = 0;
  for (size_t i = 0; i < resident.size(); ++i)
  {
    if (resident[i])
    {
      this->Slots[i] = slot++;
      change.Uploads.push_back(i);
    }
  }
  this->Resident = count;
  return change;
}

glm::ivec3 BrickAtlas::SlotOffset(int slot) const
{
  const int sx = this->SlotGrid.x, sy = this->SlotGrid.y;
  return glm::ivec3(slot % sx, (slot / sx) % sy, slot / (sx * sy)) * this->SlotTexels;
}

std::vector<glm::vec4> BrickAtlas::PageTable(const std::vector<float>& constants) const
{
  std::vector<glm::vec4> table(this->Slots.size(), glm::vec4(0.f));
  for (size_t i = 0; i < table.size(); ++i)
  {
    if (this->Slots[i] != NoSlot)
    {
      table[i] = glm::vec4(glm::vec3(this->SlotOffset(this->Slots[i])), -1.f);
    }
    else
    {
      table[i].w = i < constants.size() ? std::max(constants[i], 0.f) : 0.f;
    }
  }
  return table;
}

} // namespace raystage
