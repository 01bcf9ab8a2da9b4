#include "BlockMinMaxGrid.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace raystage
{

BlockLayout::BlockLayout(const glm::ivec3& pointDims, int blockSize)
  : PointDims(pointDims)
  , BlockSize(blockSize)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    const int cells = pointDims[axis] - 1;
    this->BlockDims[axis] = std::max(1, (cells + blockSize - 1) / blockSize);
  }
}

glm::ivec3 BlockLayout::BlockOfIndex(size_t index) const
{
  const size_t nx = static_cast<size_t>(this->BlockDims.x);
  const size_t ny = static_cast<size_t>(this->BlockDims.y);
  return glm::ivec3(static_cast<int>(index % nx), static_cast<int>((index / nx) % ny),
    static_cast<int>(index / (nx * ny)));
}

glm::ivec3 BlockLayout::LastPoint(const glm::ivec3& block) const
{
  return glm::min((block + 1) * this->BlockSize, this->PointDims - 1);
}

glm::dvec3 BlockLayout::TextureMin(const glm::ivec3& block) const
{
  glm::dvec3 t(0.0);
  const glm::ivec3 first = this->FirstPoint(block);
  for (int axis = 0; axis < 3; ++axis)
  {
    const int cells = this->PointDims[axis] - 1;
    t[axis] = cells > 0 ? static_cast<double>(first[axis]) / cells : 0.0;
  }
  return t;
}

glm::dvec3 BlockLayout::TextureMax(const glm::ivec3& block) const
{
  glm::dvec3 t(1.0);
  const glm::ivec3 last = this->LastPoint(block);
  for (int axis = 0; axis < 3; ++axis)
  {
    const int cells = this->PointDims[axis] - 1;
    t[axis] = cells > 0 ? static_cast<double>(last[axis]) / cells : 1.0;
  }
  return t;
}

glm::ivec3 BlockLayout::BlockOfVoxelPosition(const glm::dvec3& voxel) const
{
  glm::ivec3 block;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double b = std::floor(voxel[axis] / this->BlockSize);
    block[axis] = static_cast<int>(std::clamp(b, 0.0, static_cast<double>(this->BlockDims[axis] - 1)));
  }
  return block;
}

glm::ivec3 BlockLayout::BlockOfTextureCoordinate(const glm::dvec3& t) const
{
  return this->BlockOfVoxelPosition(t * glm::dvec3(glm::max(this->PointDims - 1, 0)));
}

namespace
{
/// Range statistics of a set of points: their values, and the box and largest length of
/// their gradient vectors.
struct PointStats
{
  float ValueMin = std::numeric_limits<float>::infinity();
  float ValueMax = -std::numeric_limits<float>::infinity();
  glm::vec3 GradientMin{ std::numeric_limits<float>::infinity() };
  glm::vec3 GradientMax{ -std::numeric_limits<float>::infinity() };
  float GradientLength2Max = 0.0f;

  void MergeValues(const PointStats& other)
  {
    this->ValueMin = std::min(this->ValueMin, other.ValueMin);
    this->ValueMax = std::max(this->ValueMax, other.ValueMax);
  }
  void Merge(const PointStats& other)
  {
    this->MergeValues(other);
    this->GradientMin = glm::min(this->GradientMin, other.GradientMin);
    this->GradientMax = glm::max(this->GradientMax, other.GradientMax);
    this->GradientLength2Max = std::max(this->GradientLength2Max, other.GradientLength2Max);
  }

  ValueRange GradientMagnitudeRange() const
  {
    // The closest point of the box [GradientMin, GradientMax] to the origin.
    const glm::vec3 closest = glm::clamp(glm::vec3(0.0f), this->GradientMin, this->GradientMax);
    return { glm::length(closest), std::sqrt(this->GradientLength2Max) };
  }
};

/// Points [First, Last] a block's range is taken over along one axis: its own points and
/// one point of apron each side, so that a sample up to one voxel outside the block's region
/// interpolates only these points.
struct ApronWindow
{
  int First;
  int Last;

  ApronWindow(const BlockLayout& layout, int axis, int block)
    : First(std::max(0, block * layout.BlockSize - 1))
    , Last(std::min(layout.PointDims[axis] - 1,
        std::min((block + 1) * layout.BlockSize, layout.PointDims[axis] - 1) + 1))
  {
  }
  bool Contains(int point) const { return point >= this->First && point <= this->Last; }
};

/// Points [First, First + Count) along z that the blocks [bzFirst, bzLast] (and, for the
/// gradient, their central differences) read.
struct SlabPoints
{
  int First;
  int Count;

  SlabPoints(const BlockLayout& layout, int bzFirst, int bzLast, bool gradient)
  {
    const int extra = gradient ? 1 : 0;
    const int last = layout.PointDims.z - 1;
    this->First = std::max(0, ApronWindow(layout, 2, bzFirst).First - extra);
    this->Count = std::min(last, ApronWindow(layout, 2, bzLast).Last + extra) - this->First + 1;
  }
};

/**
 * Scans one z-layer of blocks row by row: each row of points is loaded (values, gradients)
 * once, reduced over the x windows of the blocks, then merged into the blocks whose y window
 * holds the row. Each point is read once per block layer whose z window holds it (about
 * (B + 3) / B times in all), instead of once per block window in all three axes. The points
 * come from a slab (SetPoints) that holds every z the layer reads.
 */
class SlabScanner
{
public:
  SlabScanner(const BlockLayout& layout, const BlockGridOptions& options)
    : Layout(layout)
    , Options(options)
    , RowValues(layout.PointDims.x)
    , RowGradients(options.GradientMagnitude ? layout.PointDims.x : 0)
    , RowStats(layout.BlockDims.x)
    , Blocks(static_cast<size_t>(layout.BlockDims.x) * layout.BlockDims.y)
  {
  }

  /// The points of z = firstZ, firstZ + 1, ... (x fastest) from `first` on.
  void SetPoints(const float* first, int firstZ)
  {
    this->Points = first;
    this->PointsZ = firstZ;
  }

  /// The statistics of the blocks (0..nbx-1, 0..nby-1, bz), x fastest.
  const std::vector<PointStats>& Scan(int bz)
  {
    std::fill(this->Blocks.begin(), this->Blocks.end(), PointStats{});
    const ApronWindow zWindow(this->Layout, 2, bz);
    for (int z = zWindow.First; z <= zWindow.Last; ++z)
    {
      for (int y = 0; y < this->Layout.PointDims.y; ++y)
      {
        this->LoadRow(y, z);
        this->ReduceRow();
        this->MergeRow(y);
      }
    }
    return this->Blocks;
  }

private:
  float Sanitized(float v) const { return std::isfinite(v) ? v : this->Options.NonFiniteValue; }

  const float* Row(int y, int z) const
  {
    const glm::ivec3& dims = this->Layout.PointDims;
    y = std::clamp(y, 0, dims.y - 1);
    z = std::clamp(z, 0, dims.z - 1);
    return this->Points + (static_cast<size_t>(z - this->PointsZ) * dims.y + y) * dims.x;
  }

  void LoadRow(int y, int z)
  {
    const int nx = this->Layout.PointDims.x;
    const float* row = this->Row(y, z);
    for (int x = 0; x < nx; ++x)
    {
      this->RowValues[x] = this->Sanitized(row[x]);
    }
    if (!this->Options.GradientMagnitude)
    {
      return;
    }
    // Clamped central differences: what the shader's one-voxel differences with
    // clamp-to-edge addressing interpolate to (see GetGradientMagnitudeRanges()).
    const float* yMinus = this->Row(y - 1, z);
    const float* yPlus = this->Row(y + 1, z);
    const float* zMinus = this->Row(y, z - 1);
    const float* zPlus = this->Row(y, z + 1);
    const glm::mat3& transform = this->Options.GradientTransform;
    for (int x = 0; x < nx; ++x)
    {
      const glm::vec3 difference(
        this->RowValues[std::min(x + 1, nx - 1)] - this->RowValues[std::max(x - 1, 0)],
        this->Sanitized(yPlus[x]) - this->Sanitized(yMinus[x]),
        this->Sanitized(zPlus[x]) - this->Sanitized(zMinus[x]));
      this->RowGradients[x] = transform * difference;
    }
  }

  void ReduceRow()
  {
    for (int bx = 0; bx < this->Layout.BlockDims.x; ++bx)
    {
      const ApronWindow window(this->Layout, 0, bx);
      PointStats stats;
      float lo = stats.ValueMin;
      float hi = stats.ValueMax;
      for (int x = window.First; x <= window.Last; ++x)
      {
        lo = std::min(lo, this->RowValues[x]);
        hi = std::max(hi, this->RowValues[x]);
      }
      stats.ValueMin = lo;
      stats.ValueMax = hi;
      if (this->Options.GradientMagnitude)
      {
        for (int x = window.First; x <= window.Last; ++x)
        {
          const glm::vec3& g = this->RowGradients[x];
          stats.GradientMin = glm::min(stats.GradientMin, g);
          stats.GradientMax = glm::max(stats.GradientMax, g);
          stats.GradientLength2Max = std::max(stats.GradientLength2Max, glm::dot(g, g));
        }
      }
      this->RowStats[bx] = stats;
    }
  }

  void MergeRow(int y)
  {
    const int nbx = this->Layout.BlockDims.x;
    const int B = this->Layout.BlockSize;
    // Candidate blocks whose window may hold row y (windows overlap: up to three for B = 2).
    const int first = std::max(0, (y - 1) / B - 1);
    const int last = std::min(this->Layout.BlockDims.y - 1, (y + 1) / B);
    for (int by = first; by <= last; ++by)
    {
      if (!ApronWindow(this->Layout, 1, by).Contains(y))
      {
        continue;
      }
      PointStats* blocks = this->Blocks.data() + static_cast<size_t>(by) * nbx;
      if (this->Options.GradientMagnitude)
      {
        for (int bx = 0; bx < nbx; ++bx)
        {
          blocks[bx].Merge(this->RowStats[bx]);
        }
      }
      else
      {
        for (int bx = 0; bx < nbx; ++bx)
        {
          blocks[bx].MergeValues(this->RowStats[bx]);
        }
      }
    }
  }

  const float* Points = nullptr;
  int PointsZ = 0;
  const BlockLayout& Layout;
  const BlockGridOptions& Options;
  std::vector<float> RowValues;
  std::vector<glm::vec3> RowGradients;
  std::vector<PointStats> RowStats;
  std::vector<PointStats> Blocks;
};

void CheckArguments(bool haveValues, const glm::ivec3& dims, const BlockGridOptions& options)
{
  if (!haveValues || dims.x < 1 || dims.y < 1 || dims.z < 1)
  {
    throw std::invalid_argument("BlockMinMaxGrid::Build: no values or empty dimensions");
  }
  if (options.BlockSize < 2)
  {
    throw std::invalid_argument("BlockMinMaxGrid::Build: BlockSize must be at least 2");
  }
  if (options.SlabBlocks < 1)
  {
    throw std::invalid_argument("BlockMinMaxGrid::Build: SlabBlocks must be at least 1");
  }
}

/// Runs work() on `threads` threads (this one among them) and rethrows the first exception.
void RunWorkers(int threads, const std::function<void()>& work, std::atomic<bool>& stop)
{
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto guarded = [&]() {
    try
    {
      work();
    }
    catch (...)
    {
      stop = true;
      const std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure)
      {
        failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> workers;
  for (int i = 1; i < threads; ++i)
  {
    workers.emplace_back(guarded);
  }
  guarded();
  for (std::thread& worker : workers)
  {
    worker.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}
} // namespace

BlockMinMaxGrid BlockMinMaxGrid::Build(
  const float* values, const glm::ivec3& dims, const BlockGridOptions& options)
{
  CheckArguments(values != nullptr, dims, options);
  const size_t layer = static_cast<size_t>(dims.x) * dims.y;
  // The whole volume is at hand: a slab is a pointer into it.
  return BuildFromSlabs(
    [values, layer](int zFirst, int, std::vector<float>&) { return values + zFirst * layer; },
    dims, options);
}

BlockMinMaxGrid BlockMinMaxGrid::Build(
  const SlabSource& source, const glm::ivec3& dims, const BlockGridOptions& options)
{
  CheckArguments(static_cast<bool>(source), dims, options);
  const size_t layer = static_cast<size_t>(dims.x) * dims.y;
  return BuildFromSlabs(
    [&source, layer](int zFirst, int zCount, std::vector<float>& buffer) {
      buffer.resize(layer * zCount);
      source(zFirst, zCount, buffer.data());
      return static_cast<const float*>(buffer.data());
    },
    dims, options);
}

BlockMinMaxGrid BlockMinMaxGrid::BuildFromSlabs(
  const SlabLoader& load, const glm::ivec3& dims, const BlockGridOptions& options)
{
  BlockMinMaxGrid grid;
  grid.Layout = BlockLayout(dims, options.BlockSize);
  const BlockLayout& layout = grid.Layout;
  grid.ValueRanges.resize(layout.GetNumberOfBlocks());
  if (options.GradientMagnitude)
  {
    grid.GradientRanges.resize(layout.GetNumberOfBlocks());
  }
  auto store = [&grid, &options](int bz, const std::vector<PointStats>& stats) {
    const size_t offset = grid.Layout.Index(glm::ivec3(0, 0, bz));
    for (size_t i = 0; i < stats.size(); ++i)
    {
      grid.ValueRanges[offset + i] = { stats[i].ValueMin, stats[i].ValueMax };
      if (options.GradientMagnitude)
      {
        grid.GradientRanges[offset + i] = stats[i].GradientMagnitudeRange();
      }
    }
  };

  // Work is handed out one slab of block layers at a time; slabs write disjoint parts of
  // the output, so no locking is needed.
  const int slabs = (layout.BlockDims.z + options.SlabBlocks - 1) / options.SlabBlocks;
  std::atomic<int> nextSlab{ 0 };
  std::atomic<bool> stop{ false };
  auto work = [&]() {
    SlabScanner scanner(layout, options);
    std::vector<float> buffer;
    for (int slab = nextSlab++; slab < slabs && !stop; slab = nextSlab++)
    {
      const int bzFirst = slab * options.SlabBlocks;
      const int bzLast = std::min(bzFirst + options.SlabBlocks, layout.BlockDims.z) - 1;
      const SlabPoints points(layout, bzFirst, bzLast, options.GradientMagnitude);
      scanner.SetPoints(load(points.First, points.Count, buffer), points.First);
      for (int bz = bzFirst; bz <= bzLast; ++bz)
      {
        store(bz, scanner.Scan(bz));
      }
    }
  };
  const int threads = options.Threads > 0 ? options.Threads
                                          : static_cast<int>(std::thread::hardware_concurrency());
  RunWorkers(std::clamp(threads, 1, slabs), work, stop);
  return grid;
}

} // namespace raystage
