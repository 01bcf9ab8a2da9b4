#include "BlockClassification.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace raystage
{
namespace
{
// Widening of a span, in table entries: covers float rounding of the GPU's texture
// coordinate (u * (N - 1) + 0.5) / N at an exact entry position.
constexpr double SpanTolerance = 1e-3;

bool CountsAsNonZero(float opacity)
{
  return !(opacity <= 0.0f); // NaN counts as visible: conservative
}

/// Position of table coordinate u (clamped to [0,1]) in entries, clamped to the table.
double EntryPosition(double u, int tableSize, TableSampling sampling)
{
  const double last = tableSize - 1;
  const double x = sampling == TableSampling::EntriesAtEnds ? std::clamp(u, 0.0, 1.0) * last
                                                            : std::clamp(u, 0.0, 1.0) * tableSize - 0.5;
  return std::clamp(x, 0.0, last);
}

/// Entries blended for table coordinates u in [u0, u1].
EntrySpan SpanOfTableCoordinates(double u0, double u1, int tableSize,
  TableSampling sampling = TableSampling::EntriesAtEnds, double tolerance = SpanTolerance)
{
  if (!(u0 <= u1)) // also catches NaN
  {
    if (std::isnan(u0) || std::isnan(u1))
    {
      return { 0, tableSize - 1 };
    }
    std::swap(u0, u1);
  }
  const double last = tableSize - 1;
  const double x0 = EntryPosition(u0, tableSize, sampling);
  const double x1 = EntryPosition(u1, tableSize, sampling);
  return { static_cast<int>(std::clamp(std::floor(x0 - tolerance), 0.0, last)),
    static_cast<int>(std::clamp(std::ceil(x1 + tolerance), 0.0, last)) };
}

/// The 1D lookup of the GPU: clamp u, then linear interpolation between entries.
double SampleLinear(const std::vector<float>& entries, int offset, int stride, int size, double u,
  TableSampling sampling = TableSampling::EntriesAtEnds)
{
  const double x = EntryPosition(u, size, sampling);
  const int k = std::min(static_cast<int>(x), size - 1);
  const int k1 = std::min(k + 1, size - 1);
  const double f = x - k;
  return (1.0 - f) * entries[offset + k * stride] + f * entries[offset + k1 * stride];
}

BlockOccupancy MakeOccupancy(const BlockLayout& layout)
{
  BlockOccupancy occupancy;
  occupancy.Layout = layout;
  occupancy.Occupied.assign(layout.GetNumberOfBlocks(), 0);
  return occupancy;
}

void CountBlocks(BlockOccupancy& occupancy)
{
  occupancy.OccupiedBlocks = static_cast<size_t>(
    std::count(occupancy.Occupied.begin(), occupancy.Occupied.end(), uint8_t(1)));
  occupancy.EmptyBlocks = occupancy.Occupied.size() - occupancy.OccupiedBlocks;
}

/// Calls line(first, stride, count) for every line of blocks along an axis.
template <typename LineFunction>
void ForEachLine(const BlockLayout& layout, int axis, LineFunction&& line)
{
  const glm::ivec3 dims = layout.BlockDims;
  const size_t strides[3] = { 1, static_cast<size_t>(dims.x), static_cast<size_t>(dims.x) * dims.y };
  const int u = axis == 0 ? 1 : 0; // the two other axes
  const int v = axis == 2 ? 1 : 2;
  for (int j = 0; j < dims[v]; ++j)
  {
    for (int i = 0; i < dims[u]; ++i)
    {
      line(i * strides[u] + j * strides[v], strides[axis], dims[axis]);
    }
  }
}

/// Each block's range united with its 26 neighbours' (a separable 3x3x3 min / max filter).
std::vector<ValueRange> DilateRanges(const BlockLayout& layout, std::vector<ValueRange> ranges)
{
  std::vector<ValueRange> pass(ranges.size());
  for (int axis = 0; axis < 3; ++axis)
  {
    ForEachLine(layout, axis, [&](size_t first, size_t stride, int count) {
      for (int k = 0; k < count; ++k)
      {
        ValueRange r = ranges[first + k * stride];
        for (int n = std::max(0, k - 1); n <= std::min(count - 1, k + 1); ++n)
        {
          r.Min = std::min(r.Min, ranges[first + n * stride].Min);
          r.Max = std::max(r.Max, ranges[first + n * stride].Max);
        }
        pass[first + k * stride] = r;
      }
    });
    std::swap(ranges, pass);
  }
  return ranges;
}

/**
 * One pass of the separable Chebyshev distance transform along an axis:
 * out(i) = min over j of max(|i - j|, in(j)). (min over c of max(|dx|,|dy|,|dz|) splits into
 * nested one-axis minimisations because max(a, min f) = min max(a, f).)
 */
void ChebyshevPass(const BlockLayout& layout, int axis, std::vector<int>& distance)
{
  std::vector<int> line(layout.BlockDims[axis]);
  ForEachLine(layout, axis, [&](size_t first, size_t stride, int n) {
    for (int i = 0; i < n; ++i)
    {
      line[i] = distance[first + i * stride];
    }
    for (int i = 0; i < n; ++i)
    {
      int best = line[i];
      // Candidates at offset r cost at least r: stop once r reaches the best so far.
      for (int r = 1; r < best && (i - r >= 0 || i + r < n); ++r)
      {
        if (i - r >= 0)
        {
          best = std::min(best, std::max(r, line[i - r]));
        }
        if (i + r < n)
        {
          best = std::min(best, std::max(r, line[i + r]));
        }
      }
      distance[first + i * stride] = best;
    }
  });
}
} // namespace

EntrySpan SpanOfValues(
  double lo, double hi, const TableMapping& mapping, int tableSize, TableSampling sampling)
{
  return SpanOfTableCoordinates(mapping(lo), mapping(hi), tableSize, sampling);
}

OpacityTable1D::OpacityTable1D(std::vector<float> opacities, const TableMapping& mapping)
  : Opacities(std::move(opacities))
  , Mapping(mapping)
{
  if (this->Opacities.empty())
  {
    throw std::invalid_argument("OpacityTable1D: empty table");
  }
  this->NonZeroBefore.assign(this->Opacities.size() + 1, 0);
  for (size_t k = 0; k < this->Opacities.size(); ++k)
  {
    this->NonZeroBefore[k + 1] = this->NonZeroBefore[k] + (CountsAsNonZero(this->Opacities[k]) ? 1 : 0);
  }
}

double OpacityTable1D::Sample(double value) const
{
  return SampleLinear(this->Opacities, 0, 1, this->GetSize(), this->Mapping(value));
}

OpacityTable2D::OpacityTable2D(std::vector<float> opacities, int width, int height,
  const TableMapping& valueMapping, const TableMapping& gradientMapping, TableSampling sampling)
  : Opacities(std::move(opacities))
  , Width(width)
  , Height(height)
  , ValueMapping(valueMapping)
  , GradientMapping(gradientMapping)
  , Sampling(sampling)
{
  if (width < 1 || height < 1 || this->Opacities.size() != static_cast<size_t>(width) * height)
  {
    throw std::invalid_argument("OpacityTable2D: table size does not match width x height");
  }
  const size_t stride = static_cast<size_t>(width) + 1;
  this->NonZeroArea.assign(stride * (height + 1), 0);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      const uint32_t here = CountsAsNonZero(this->Opacities[j * static_cast<size_t>(width) + i]) ? 1 : 0;
      this->NonZeroArea[(j + 1) * stride + i + 1] = here + this->NonZeroArea[j * stride + i + 1] +
        this->NonZeroArea[(j + 1) * stride + i] - this->NonZeroArea[j * stride + i];
    }
  }
}

bool OpacityTable2D::IsTransparentOver(
  const ValueRange& value, const ValueRange& gradientMagnitude) const
{
  const EntrySpan u =
    SpanOfValues(value.Min, value.Max, this->ValueMapping, this->Width, this->Sampling);
  const EntrySpan w = SpanOfValues(gradientMagnitude.Min, gradientMagnitude.Max,
    this->GradientMapping, this->Height, this->Sampling);
  const size_t stride = static_cast<size_t>(this->Width) + 1;
  const auto at = [&](int j, int i) { return this->NonZeroArea[j * stride + i]; };
  const uint32_t count =
    at(w.Last + 1, u.Last + 1) - at(w.First, u.Last + 1) - at(w.Last + 1, u.First) + at(w.First, u.First);
  return count == 0;
}

double OpacityTable2D::Sample(double value, double gradientMagnitude) const
{
  const double w = EntryPosition(this->GradientMapping(gradientMagnitude), this->Height, this->Sampling);
  const int j = std::min(static_cast<int>(w), this->Height - 1);
  const int j1 = std::min(j + 1, this->Height - 1);
  const double f = w - j;
  const double u = this->ValueMapping(value);
  return (1.0 - f) * SampleLinear(this->Opacities, j * this->Width, 1, this->Width, u, this->Sampling) +
    f * SampleLinear(this->Opacities, j1 * this->Width, 1, this->Width, u, this->Sampling);
}

BlockOccupancy ClassifyBlocks(const BlockMinMaxGrid& grid, const OpacityTable1D& table)
{
  BlockOccupancy occupancy = MakeOccupancy(grid.GetLayout());
  const std::vector<ValueRange>& ranges = grid.GetValueRanges();
  for (size_t i = 0; i < ranges.size(); ++i)
  {
    occupancy.Occupied[i] = table.IsTransparentOver(ranges[i].Min, ranges[i].Max) ? 0 : 1;
  }
  CountBlocks(occupancy);
  return occupancy;
}

BlockOccupancy ClassifyBlocks(const BlockMinMaxGrid& grid, const OpacityTable2D& table)
{
  if (!grid.HasGradientMagnitude())
  {
    throw std::invalid_argument(
      "ClassifyBlocks: a 2D transfer function needs a grid built with GradientMagnitude");
  }
  BlockOccupancy occupancy = MakeOccupancy(grid.GetLayout());
  const std::vector<ValueRange>& values = grid.GetValueRanges();
  const std::vector<ValueRange>& gradients = grid.GetGradientMagnitudeRanges();
  for (size_t i = 0; i < values.size(); ++i)
  {
    occupancy.Occupied[i] = table.IsTransparentOver(values[i], gradients[i]) ? 0 : 1;
  }
  CountBlocks(occupancy);
  return occupancy;
}

BlockOccupancy ClassifyBlocksPreIntegrated(
  const BlockMinMaxGrid& grid, const OpacityTable1D& table, int preIntegrationTableSize)
{
  const BlockLayout& layout = grid.GetLayout();
  const std::vector<ValueRange> dilated = DilateRanges(layout, grid.GetValueRanges());
  const TableMapping& mapping = table.GetMapping();
  const int n = table.GetSize();
  const int m = preIntegrationTableSize > 1 ? preIntegrationTableSize : n;
  BlockOccupancy occupancy = MakeOccupancy(layout);
  for (size_t i = 0; i < dilated.size(); ++i)
  {
    // Entry (i, j) of the M x M pre-integration table integrates the 1D function over
    // [u_i, u_j], and its bilinear lookup blends the entries around (s_f, s_b): widen the
    // interval to that table's grid, then ask which 1D entries the widened interval blends.
    EntrySpan span = SpanOfValues(dilated[i].Min, dilated[i].Max, mapping, m);
    if (m != n)
    {
      // Grid points of the M table are exact rationals: only double rounding to absorb.
      span = SpanOfTableCoordinates(static_cast<double>(span.First) / (m - 1),
        static_cast<double>(span.Last) / (m - 1), n, TableSampling::EntriesAtEnds, 1e-9);
    }
    occupancy.Occupied[i] = table.IsTransparent(span) ? 0 : 1;
  }
  CountBlocks(occupancy);
  return occupancy;
}

std::vector<uint8_t> ComputeEmptyBlockDistance(const BlockOccupancy& occupancy)
{
  constexpr int Cap = 255;
  std::vector<int> distance(occupancy.Occupied.size());
  for (size_t i = 0; i < distance.size(); ++i)
  {
    distance[i] = occupancy.Occupied[i] ? 0 : Cap;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    ChebyshevPass(occupancy.Layout, axis, distance);
  }
  return std::vector<uint8_t>(distance.begin(), distance.end());
}

} // namespace raystage
