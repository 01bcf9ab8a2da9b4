#include "ErrorTargetSteps.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace raystage
{

namespace
{
/// Points [First, Last] of block b's range along an axis: its own and a one-point apron.
struct Window
{
  int First;
  int Last;
  Window(const BlockLayout& layout, int axis, int b)
    : First(std::max(0, b * layout.BlockSize - 1))
    , Last(std::min(layout.PointDims[axis] - 1, (b + 1) * layout.BlockSize + 1))
  {
  }
};

/// Blocks along an axis whose windows hold both point p and p + 1 (up to three).
void BlocksHolding(const BlockLayout& layout, int axis, int p, int& first, int& last)
{
  const int B = layout.BlockSize;
  first = std::max(0, (p + 1 - 1) / B - 1);
  last = std::min(layout.BlockDims[axis] - 1, (p + 1) / B + 1);
  while (first <= last && Window(layout, axis, first).Last < p + 1)
  {
    ++first;
  }
  while (last >= first && Window(layout, axis, last).First > p)
  {
    --last;
  }
}

/// Blocks along an axis whose windows hold point p.
void BlocksHoldingPoint(const BlockLayout& layout, int axis, int p, int& first, int& last)
{
  const int B = layout.BlockSize;
  first = std::max(0, p / B - 1);
  last = std::min(layout.BlockDims[axis] - 1, p / B + 1);
  while (first <= last && Window(layout, axis, first).Last < p)
  {
    ++first;
  }
  while (last >= first && Window(layout, axis, last).First > p)
  {
    --last;
  }
}

/// Scans one layer of blocks (bz) from a slab holding its z window; per block and axis maxima.
class DifferenceScanner
{
public:
  DifferenceScanner(const BlockLayout& layout, float nonFinite)
    : Layout(layout)
    , NonFinite(nonFinite)
  {
  }

  void Scan(const float* slab, int slabZ, int bz, std::vector<glm::vec3>& maxima) const
  {
    const glm::ivec3& n = this->Layout.PointDims;
    const Window zw(this->Layout, 2, bz);
    auto at = [&](int x, int y, int z) {
      const float v = slab[(static_cast<size_t>(z - slabZ) * n.y + y) * n.x + x];
      return std::isfinite(v) ? v : this->NonFinite;
    };
    for (int z = zw.First; z <= zw.Last; ++z)
    {
      for (int y = 0; y < n.y; ++y)
      {
        for (int x = 0; x < n.x; ++x)
        {
          const float v = at(x, y, z);
          const float dx = x + 1 < n.x ? std::abs(at(x + 1, y, z) - v) : 0.0f;
          const float dy = y + 1 < n.y ? std::abs(at(x, y + 1, z) - v) : 0.0f;
          const float dz = z + 1 <= zw.Last ? std::abs(at(x, y, z + 1) - v) : 0.0f;
          this->Merge(glm::ivec3(x, y, z), glm::vec3(dx, dy, dz), bz, maxima);
        }
      }
    }
  }

private:
  // Each axis's difference goes to the blocks whose windows hold both of its points.
  void Merge(const glm::ivec3& p, const glm::vec3& d, int bz, std::vector<glm::vec3>& maxima) const
  {
    int range[3][2];
    for (int axis = 0; axis < 2; ++axis)
    {
      BlocksHoldingPoint(this->Layout, axis, p[axis], range[axis][0], range[axis][1]);
    }
    for (int axis = 0; axis < 3; ++axis)
    {
      if (d[axis] <= 0.0f)
      {
        continue;
      }
      int lo[2], hi[2];
      for (int other = 0; other < 2; ++other)
      {
        if (other == axis)
        {
          BlocksHolding(this->Layout, other, p[other], lo[other], hi[other]);
        }
        else
        {
          lo[other] = range[other][0];
          hi[other] = range[other][1];
        }
      }
      const Window zw(this->Layout, 2, bz);
      if (axis == 2 && !(p.z >= zw.First && p.z + 1 <= zw.Last))
      {
        continue;
      }
      for (int by = lo[1]; by <= hi[1]; ++by)
      {
        for (int bx = lo[0]; bx <= hi[0]; ++bx)
        {
          glm::vec3& m = maxima[(static_cast<size_t>(bz) * this->Layout.BlockDims.y + by) *
              this->Layout.BlockDims.x + bx];
          m[axis] = std::max(m[axis], d[axis]);
        }
      }
    }
  }

  const BlockLayout& Layout;
  float NonFinite;
};
} // namespace

std::vector<float> BuildBlockDifferenceBounds(
  const BlockMinMaxGrid::SlabSource& source, const BlockLayout& layout, float nonFiniteValue)
{
  if (!source || layout.PointDims.x < 1 || layout.PointDims.y < 1 || layout.PointDims.z < 1)
  {
    throw std::invalid_argument("BuildBlockDifferenceBounds: no values or empty dimensions");
  }
  const glm::ivec3& n = layout.PointDims;
  const size_t layer = static_cast<size_t>(n.x) * n.y;
  std::vector<glm::vec3> maxima(layout.GetNumberOfBlocks(), glm::vec3(0.0f));
  const DifferenceScanner scanner(layout, nonFiniteValue);
  std::vector<float> slab;
  for (int bz = 0; bz < layout.BlockDims.z; ++bz)
  {
    const Window zw(layout, 2, bz);
    const int count = zw.Last - zw.First + 1;
    slab.resize(layer * count);
    source(zw.First, count, slab.data());
    scanner.Scan(slab.data(), zw.First, bz, maxima);
  }
  std::vector<float> bounds(maxima.size());
  std::transform(maxima.begin(), maxima.end(), bounds.begin(),
    [](const glm::vec3& m) { return glm::length(m); });
  return bounds;
}

std::vector<float> BuildBlockDifferenceBounds(
  const float* values, const BlockLayout& layout, float nonFiniteValue)
{
  if (!values)
  {
    throw std::invalid_argument("BuildBlockDifferenceBounds: no values");
  }
  const size_t layer = static_cast<size_t>(layout.PointDims.x) * layout.PointDims.y;
  return BuildBlockDifferenceBounds(
    [values, layer](int zFirst, int zCount, float* out) {
      std::copy(values + zFirst * layer, values + (zFirst + zCount) * layer, out);
    },
    layout, nonFiniteValue);
}

IntegrandBound::IntegrandBound(const std::vector<float>& rgba)
{
  if (rgba.size() < 8 || rgba.size() % 4 != 0)
  {
    throw std::invalid_argument("IntegrandBound: the table needs at least 2 RGBA entries");
  }
  this->TableSize = static_cast<int>(rgba.size() / 4);
  const double du = 1.0 / (this->TableSize - 1);
  auto kappa = [](double a) { return -std::log(1.0 - std::clamp(a, 0.0, OpacityCap)); };
  this->Intervals.resize(this->TableSize - 1);
  for (int k = 0; k + 1 < this->TableSize; ++k)
  {
    const float* e0 = &rgba[4 * k];
    const float* e1 = &rgba[4 * k + 4];
    const double aMax = std::clamp(static_cast<double>(std::max(e0[3], e1[3])), 0.0, OpacityCap);
    const double kappaMax = kappa(aMax);
    // d kappa / du on the linear piece of a: (da/du) / (1 - a), largest at the larger a.
    const double kappaSlope = std::abs(e1[3] - e0[3]) / du / (1.0 - aMax);
    double emission = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double colorSlope = std::abs(e1[c] - e0[c]) / du;
      const double colorMax = std::max(std::abs(e0[c]), std::abs(e1[c]));
      emission = std::max(emission, colorSlope * kappaMax + colorMax * kappaSlope);
    }
    const double l = emission + kappaSlope;
    this->Intervals[k] = std::isfinite(l) ? l : 1e30;
  }
  this->SparseMax.push_back(this->Intervals);
  for (size_t width = 2; width <= this->Intervals.size(); width *= 2)
  {
    const std::vector<double>& below = this->SparseMax.back();
    std::vector<double> level(this->Intervals.size() - width + 1);
    for (size_t i = 0; i < level.size(); ++i)
    {
      level[i] = std::max(below[i], below[i + width / 2]);
    }
    this->SparseMax.push_back(std::move(level));
  }
}

double IntegrandBound::Over(const EntrySpan& span) const
{
  const int first = std::max(0, span.First);
  const int last = std::min(this->TableSize - 1, span.Last) - 1; // intervals first..last
  if (last < first)
  {
    return 0.0;
  }
  const int count = last - first + 1;
  int level = 0;
  while ((2 << level) <= count)
  {
    ++level;
  }
  const std::vector<double>& row = this->SparseMax[level];
  return std::max(row[first], row[last + 1 - (1 << level)]);
}

std::vector<float> ChooseStepLengths(const BlockMinMaxGrid& grid,
  const std::vector<float>& differences, const IntegrandBound& bound,
  const StepLengthOptions& options)
{
  const std::vector<ValueRange>& ranges = grid.GetValueRanges();
  if (differences.size() != ranges.size())
  {
    throw std::invalid_argument("ChooseStepLengths: one difference bound per block is needed");
  }
  std::vector<float> lengths(ranges.size());
  const double scale = std::abs(options.Mapping.Scale);
  for (size_t b = 0; b < ranges.size(); ++b)
  {
    const EntrySpan span =
      SpanOfValues(ranges[b].Min, ranges[b].Max, options.Mapping, bound.GetTableSize());
    const double slope = bound.Over(span) * scale * differences[b] * options.VoxelOverUnit;
    const double h =
      slope > 0.0 ? std::sqrt(options.Calibration * options.Target / slope) : options.MaximumLength;
    lengths[b] = static_cast<float>(std::clamp(h, 0.0, options.MaximumLength));
  }
  return lengths;
}

double ErrorBudget::Termination(double userThreshold, double target)
{
  return std::min(userThreshold, 1.0 - TerminationShare * target);
}

} // namespace raystage
