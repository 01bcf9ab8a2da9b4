// Bricking core without VTK or GL: when a volume is one brick, the brick grid past the
// texture limit and the budget, seamless sampling through a CPU atlas (the rule of
// shaders/volume/bricked.glsl against plain trilinear interpolation of the whole volume),
// residency that covers every gradient tap of a visible sample, incremental atlas updates,
// and the page table.
#include "RaystageChecks.h"
#include "BlockClassification.h"
#include "BrickLayout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

namespace
{
using namespace raystage;

using raystage_checks::Check;

size_t Linear(const glm::ivec3& p, const glm::ivec3& dims)
{
  return (static_cast<size_t>(p.z) * dims.y + p.y) * dims.x + p.x;
}

/// Trilinear interpolation at texel position p of a grid (clamp to edge), as a GPU filters.
double Trilinear(const std::vector<float>& values, const glm::ivec3& dims, glm::dvec3 p)
{
  p = glm::clamp(p, glm::dvec3(0.0), glm::dvec3(dims - 1));
  const glm::ivec3 i(glm::floor(p));
  const glm::dvec3 f = p - glm::dvec3(i);
  double value = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const glm::ivec3 o(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
    const double w = (o.x ? f.x : 1 - f.x) * (o.y ? f.y : 1 - f.y) * (o.z ? f.z : 1 - f.z);
    const glm::ivec3 q = glm::min(i + o, dims - 1);
    value += w == 0.0 ? 0.0 : w * values[Linear(q, dims)];
  }
  return value;
}

std::vector<float> RandomVolume(const glm::ivec3& dims, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> value(0.f, 1.f);
  std::vector<float> values(static_cast<size_t>(dims.x) * dims.y * dims.z);
  for (float& v : values)
  {
    v = value(random);
  }
  return values;
}

int TestChoice()
{
  BrickLayoutOptions options;
  const BrickLayout fits = BrickLayout::Choose(glm::ivec3(128), options);
  int failures = Check(fits.IsSingleBrick() && fits.GetSlotTexels() == glm::ivec3(128) &&
      fits.GetNumberOfBricks() == 1,
    "a volume within the limit and budget is one brick, the whole texture");
  const BrickLayout wide = BrickLayout::Choose(glm::ivec3(2100, 64, 64), options);
  failures += Check(!wide.IsSingleBrick() && wide.GetBrickSize() == glm::ivec3(64, 63, 63) &&
      wide.GetBrickDims() == glm::ivec3(33, 1, 1),
    "2100 x 64 x 64 past 2048: 33 bricks of 64 cells along x, one along y and z");
  options.BudgetBytes = 16.0 * 1024 * 1024;
  const BrickLayout budget = BrickLayout::Choose(glm::ivec3(256), options);
  failures += Check(!budget.IsSingleBrick() && budget.GetBrickDims() == glm::ivec3(4),
    "256^3 float over a 16 MiB budget: bricks of 64 cells");
  options = BrickLayoutOptions();
  options.MaximumBrickSize = 32;
  const BrickLayout forced = BrickLayout::Choose(glm::ivec3(128), options);
  failures += Check(forced.GetBrickDims() == glm::ivec3(4) &&
      forced.GetSlotTexels() == glm::ivec3(33) &&
      forced.LastPoint(glm::ivec3(3)) == glm::ivec3(127) &&
      forced.BrickOfVoxelPosition(glm::dvec3(127.0)) == glm::ivec3(3) &&
      forced.BrickOfVoxelPosition(glm::dvec3(32.0)) == glm::ivec3(1),
    "forced 32 cells on 128^3: 4^3 bricks of 33^3 texels; the last point is the last brick's");
  bool threw = false;
  try
  {
    BrickLayout::Choose(glm::ivec3(0, 4, 4), options);
  }
  catch (const std::invalid_argument&)
  {
    threw = true;
  }
  failures += Check(threw, "no points: invalid_argument");
  return failures;
}

/// The bricked sampler of shaders/volume/bricked.glsl over a CPU atlas of every brick.
struct CpuAtlas
{
  BrickLayout Layout;
  BrickAtlas Atlas;
  glm::ivec3 Dims;
  std::vector<float> Texels;

  CpuAtlas(const std::vector<float>& volume, const glm::ivec3& dims, int brickSize, int limit)
  {
    BrickLayoutOptions options;
    options.MaximumBrickSize = brickSize;
    options.TextureLimit = limit;
    this->Layout = BrickLayout::Choose(dims, options);
    this->Atlas.Update(
      this->Layout, std::vector<uint8_t>(this->Layout.GetNumberOfBricks(), 1), limit);
    this->Dims = this->Atlas.GetAtlasTexels();
    this->Texels.assign(static_cast<size_t>(this->Dims.x) * this->Dims.y * this->Dims.z, 0.f);
    for (size_t b = 0; b < this->Layout.GetNumberOfBricks(); ++b)
    {
      const glm::ivec3 brick = this->Layout.BrickOfIndex(b);
      const glm::ivec3 first = this->Layout.FirstPoint(brick), last = this->Layout.LastPoint(brick);
      const glm::ivec3 offset = this->Atlas.SlotOffset(this->Atlas.GetSlots()[b]);
      for (int z = first.z; z <= last.z; ++z)
        for (int y = first.y; y <= last.y; ++y)
          for (int x = first.x; x <= last.x; ++x)
          {
            const glm::ivec3 p(x, y, z);
            this->Texels[Linear(offset + p - first, this->Dims)] = volume[Linear(p, dims)];
          }
    }
  }
  double Sample(const glm::dvec3& t) const
  {
    const glm::dvec3 p =
      glm::clamp(t, glm::dvec3(0.0), glm::dvec3(1.0)) * glm::dvec3(this->Layout.GetPointDims() - 1);
    const glm::ivec3 brick = this->Layout.BrickOfVoxelPosition(p);
    const glm::ivec3 offset = this->Atlas.SlotOffset(this->Atlas.GetSlots()[this->Layout.Index(brick)]);
    return Trilinear(this->Texels, this->Dims,
      glm::dvec3(offset) + p - glm::dvec3(brick * this->Layout.GetBrickSize()));
  }
};

int TestSeamless()
{
  int failures = 0;
  const glm::ivec3 dims(70, 45, 33);
  const std::vector<float> volume = RandomVolume(dims, 7);
  for (int size : { 16, 7, 2 })
  {
    const CpuAtlas atlas(volume, dims, size, 256);
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(-0.01, 1.01);
    double worst = 0.0;
    std::vector<glm::dvec3> positions;
    for (int i = 0; i < 20000; ++i)
    {
      positions.emplace_back(unit(random), unit(random), unit(random));
    }
    // Brick borders exactly, and the last points.
    for (int k = 0; k <= dims.x; k += size)
    {
      positions.emplace_back(k / double(dims.x - 1), 0.5, 1.0);
      positions.emplace_back(1.0, k / double(dims.y - 1), k / double(dims.z - 1));
    }
    for (const glm::dvec3& t : positions)
    {
      const glm::dvec3 p = glm::clamp(t, glm::dvec3(0.0), glm::dvec3(1.0)) * glm::dvec3(dims - 1);
      worst = std::max(worst, std::abs(atlas.Sample(t) - Trilinear(volume, dims, p)));
    }
    char what[160];
    std::snprintf(what, sizeof(what),
      "bricks of %d cells (atlas %d x %d x %d within 256): bricked = whole trilinear, "
      "max |diff| %.2e",
      size, atlas.Dims.x, atlas.Dims.y, atlas.Dims.z, worst);
    failures += Check(worst < 1e-12 && glm::all(glm::lessThanEqual(atlas.Dims, glm::ivec3(256))),
      what);
  }
  return failures;
}

BlockOccupancy RandomOccupancy(const glm::ivec3& dims, double fraction, unsigned seed)
{
  BlockOccupancy occupancy;
  occupancy.Layout = BlockLayout(dims, 8);
  occupancy.Occupied.assign(occupancy.Layout.GetNumberOfBlocks(), 0);
  std::mt19937 random(seed);
  std::bernoulli_distribution visible(fraction);
  for (uint8_t& o : occupancy.Occupied)
  {
    o = visible(random) ? 1 : 0;
  }
  return occupancy;
}

int TestResidency()
{
  const glm::ivec3 dims(70, 45, 33);
  BrickLayoutOptions options;
  options.MaximumBrickSize = 16;
  const BrickLayout layout = BrickLayout::Choose(dims, options);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  bool covered = true;
  size_t resident = 0, total = 0;
  for (unsigned seed = 0; seed < 20; ++seed)
  {
    const BlockOccupancy occupancy = RandomOccupancy(dims, 0.03, seed);
    const std::vector<uint8_t> flags = ComputeResidentBricks(layout, occupancy);
    resident += std::count(flags.begin(), flags.end(), 1);
    total += flags.size();
    for (size_t i = 0; i < occupancy.Occupied.size(); ++i)
    {
      if (!occupancy.Occupied[i])
      {
        continue;
      }
      const glm::ivec3 block = occupancy.Layout.BlockOfIndex(i);
      const glm::dvec3 a(occupancy.Layout.FirstPoint(block)), b(occupancy.Layout.LastPoint(block));
      for (int s = 0; s < 200; ++s)
      {
        // A sample in the visible block (a hair outside, as float rounding may put it), and
        // every tap of a one-voxel gradient stencil (Sobel's 26 neighbours include the rest).
        const glm::dvec3 p = a - 1e-3 + glm::dvec3(unit(random), unit(random), unit(random)) * (b - a + 2e-3);
        for (int tap = 0; tap < 27; ++tap)
        {
          const glm::dvec3 q = p + glm::dvec3(tap % 3 - 1, (tap / 3) % 3 - 1, tap / 9 - 1);
          covered = covered && flags[layout.Index(layout.BrickOfVoxelPosition(q))] != 0;
        }
      }
    }
  }
  char what[160];
  std::snprintf(what, sizeof(what),
    "every gradient tap of a sample in a visible block reads a resident brick (%zu of %zu "
    "bricks resident at 3%% visible blocks)",
    resident, total);
  int failures = Check(covered && resident < total, what);
  BlockOccupancy corner = RandomOccupancy(dims, 0.0, 0);
  corner.Occupied[0] = 1; // points [0, 8]^3: dilated by 2, reaches no brick past 16 + 2
  const std::vector<uint8_t> flags = ComputeResidentBricks(layout, corner);
  failures += Check(std::count(flags.begin(), flags.end(), 1) == 1 && flags[0] == 1,
    "one visible corner block: only its brick is resident");
  corner.Occupied[0] = 0;
  corner.Occupied[corner.Layout.Index(glm::ivec3(1, 0, 0))] = 1; // points 8..16 along x
  const std::vector<uint8_t> border = ComputeResidentBricks(layout, corner);
  failures += Check(border[0] && border[1] && std::count(border.begin(), border.end(), 1) == 2,
    "a visible block ending on a brick border makes the neighbour resident too");
  return failures;
}

int TestAtlasUpdates()
{
  BrickLayoutOptions options;
  options.MaximumBrickSize = 32;
  const BrickLayout layout = BrickLayout::Choose(glm::ivec3(128), options);
  std::vector<uint8_t> resident(layout.GetNumberOfBricks(), 0);
  for (size_t i = 0; i < resident.size(); i += 4)
  {
    resident[i] = 1; // 16 of 64
  }
  BrickAtlas atlas;
  const AtlasChange first = atlas.Update(layout, resident, 2048);
  int failures = Check(first.Reallocated && first.Uploads.size() == 16 &&
      atlas.GetCapacity() == 16 && atlas.GetNumberOfResidentBricks() == 16 &&
      glm::all(glm::lessThanEqual(atlas.GetAtlasTexels(), glm::ivec3(2048))),
    "16 resident bricks: an atlas of exactly 16 slots, all uploaded");
  const std::vector<int> before = atlas.GetSlots();
  resident[4] = 0;
  resident[5] = 1;
  const AtlasChange swap = atlas.Update(layout, resident, 2048);
  bool kept = true;
  for (size_t i = 0; i < resident.size(); ++i)
  {
    kept = kept && (i == 4 || i == 5 || atlas.GetSlots()[i] == before[i]);
  }
  failures += Check(!swap.Reallocated && swap.Uploads == std::vector<size_t>{ 5 } && kept &&
      atlas.GetSlots()[5] == before[4] && atlas.GetSlots()[4] == BrickAtlas::NoSlot,
    "one brick out, one in: the new one takes the freed slot, nothing else moves");
  resident[6] = 1;
  const AtlasChange grow = atlas.Update(layout, resident, 2048);
  failures += Check(grow.Reallocated && grow.Uploads.size() == 17 && atlas.GetCapacity() >= 17,
    "one more than the atlas holds: repacked, every resident brick uploaded");
  std::fill(resident.begin(), resident.end(), 0);
  resident[63] = 1;
  const AtlasChange shrink = atlas.Update(layout, resident, 2048);
  failures += Check(shrink.Reallocated && atlas.GetCapacity() == 1,
    "down to one brick: the atlas shrinks to one slot");
  std::vector<float> constants(resident.size(), 0.25f);
  const std::vector<glm::vec4> table = atlas.PageTable(constants);
  failures += Check(table[63] == glm::vec4(0.f, 0.f, 0.f, -1.f) && table[0].w == 0.25f,
    "page table: offset and -1 for resident bricks, the constant for the others");
  bool threw = false;
  try
  {
    atlas.Update(layout, std::vector<uint8_t>(layout.GetNumberOfBricks(), 1), 40);
  }
  catch (const std::length_error&)
  {
    threw = true;
  }
  failures += Check(threw, "64 bricks of 33^3 texels within a limit of 40: length_error");
  return failures;
}

} // namespace

int TestBrickLayout(int, char*[])
{
  return raystage_checks::RunTest(
    { TestChoice, TestSeamless, TestResidency, TestAtlasUpdates }, "all ok");
}
