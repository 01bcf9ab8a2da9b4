// Empty-space skipping core without VTK or GL: the block min-max grid against brute force,
// conservative classification (1D, 2D, pre-integrated) against GPU-style lookups at random
// samples and segments, the Chebyshev distance field and the tight 26-DOP proxy. The
// timings of a 256^3 volume are bench/raystage-block-timings.
#include "RaystageChecks.h"
#include "AnalyticVolumes.h"
#include "BlockClassification.h"
#include "BlockMinMaxGrid.h"
#include "TightProxy.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace
{
using namespace raystage;

using raystage_checks::Check;

/// A float volume with the GPU's view of it: trilinear, clamp-to-edge, non-finite = 0.
struct Volume
{
  glm::ivec3 Dims;
  std::vector<float> Values;

  double At(int x, int y, int z) const
  {
    x = std::clamp(x, 0, this->Dims.x - 1);
    y = std::clamp(y, 0, this->Dims.y - 1);
    z = std::clamp(z, 0, this->Dims.z - 1);
    const float v = this->Values[(static_cast<size_t>(z) * this->Dims.y + y) * this->Dims.x + x];
    return std::isfinite(v) ? v : 0.0;
  }
  /// Trilinear interpolation at a voxel position, clamped to the volume.
  double Sample(glm::dvec3 p) const
  {
    p = glm::clamp(p, glm::dvec3(0.0), glm::dvec3(this->Dims - 1));
    const glm::ivec3 i = glm::min(glm::ivec3(glm::floor(p)), glm::max(this->Dims - 2, 0));
    const glm::dvec3 f = p - glm::dvec3(i);
    double value = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::ivec3 o(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
      const double w = (o.x ? f.x : 1 - f.x) * (o.y ? f.y : 1 - f.y) * (o.z ? f.z : 1 - f.z);
      if (w != 0.0)
      {
        value += w * this->At(i.x + o.x, i.y + o.y, i.z + o.z);
      }
    }
    return value;
  }
  /// What a shader's one-voxel central differences give (then times the transform).
  glm::dvec3 Gradient(const glm::dvec3& p, const glm::dmat3& transform) const
  {
    glm::dvec3 d;
    for (int axis = 0; axis < 3; ++axis)
    {
      glm::dvec3 e(0.0);
      e[axis] = 1.0;
      d[axis] = this->Sample(p + e) - this->Sample(p - e);
    }
    return transform * d;
  }
  float* Data() { return this->Values.data(); }
};

/// Smooth (so that block ranges are narrow and a missing apron shows) plus a little noise.
Volume RandomVolume(const glm::ivec3& dims, std::mt19937& rng)
{
  std::uniform_real_distribution<double> frequency(-0.6, 0.6);
  std::uniform_real_distribution<double> phase(0.0, 6.283);
  std::uniform_real_distribution<double> noise(0.0, 0.01);
  glm::dvec3 k[3];
  double phi[3];
  for (int i = 0; i < 3; ++i)
  {
    k[i] = glm::dvec3(frequency(rng), frequency(rng), frequency(rng));
    phi[i] = phase(rng);
  }
  Volume volume{ dims, std::vector<float>(static_cast<size_t>(dims.x) * dims.y * dims.z) };
  size_t index = 0;
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
      {
        double v = 0.5 + noise(rng);
        for (int i = 0; i < 3; ++i)
        {
          v += 0.15 * std::sin(glm::dot(k[i], glm::dvec3(x, y, z)) + phi[i]);
        }
        volume.Values[index++] = static_cast<float>(v);
      }
  // A few NaN and Inf voxels: they must count as 0.
  std::uniform_int_distribution<size_t> anywhere(0, volume.Values.size() - 1);
  for (size_t i = 0; i < 1 + volume.Values.size() / 1500; ++i)
  {
    volume.Values[anywhere(rng)] = i % 3 == 0 ? std::numeric_limits<float>::quiet_NaN()
      : i % 3 == 1                            ? std::numeric_limits<float>::infinity()
                                              : -std::numeric_limits<float>::infinity();
  }
  return volume;
}

using Blob = GaussianBlob;

/// Mostly zero: a few gaussian blobs (values in [0,1]).
Volume BlobVolume(const glm::ivec3& dims, const std::vector<Blob>& blobs)
{
  return Volume{ dims, SampleGaussianBlobs(dims, blobs) };
}

/// Every block whose region, grown by (almost) one voxel, contains the voxel position p:
/// the blocks a shader may attribute p to.
std::vector<glm::ivec3> BlocksNear(const BlockLayout& layout, const glm::dvec3& p)
{
  const double slack = 0.999;
  std::vector<glm::ivec3> blocks;
  const glm::ivec3 lo = layout.BlockOfVoxelPosition(p - slack);
  const glm::ivec3 hi = layout.BlockOfVoxelPosition(p + slack);
  for (int z = lo.z; z <= hi.z; ++z)
  {
    for (int y = lo.y; y <= hi.y; ++y)
    {
      for (int x = lo.x; x <= hi.x; ++x)
      {
        const glm::ivec3 b(x, y, z);
        const glm::dvec3 first = glm::dvec3(layout.FirstPoint(b)) - slack;
        const glm::dvec3 last = glm::dvec3(layout.LastPoint(b)) + slack;
        if (glm::all(glm::greaterThanEqual(p, first)) && glm::all(glm::lessThanEqual(p, last)))
        {
          blocks.push_back(b);
        }
      }
    }
  }
  return blocks;
}

// ---- min-max grid ---------------------------------------------------------------------

/// A block's value range and largest gradient length by brute force over its points and a
/// one-point apron.
void BruteForceBlockRanges(const Volume& volume, const BlockLayout& layout, const glm::ivec3& block,
  const glm::dmat3& gradientTransform, double& vmin, double& vmax, double& gmax)
{
  const glm::ivec3 lo = glm::max(layout.FirstPoint(block) - 1, 0);
  const glm::ivec3 hi = glm::min(layout.LastPoint(block) + 1, volume.Dims - 1);
  vmin = 1e30, vmax = -1e30, gmax = 0.0;
  for (int z = lo.z; z <= hi.z; ++z)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x)
      {
        vmin = std::min(vmin, volume.At(x, y, z));
        vmax = std::max(vmax, volume.At(x, y, z));
        gmax = std::max(gmax, glm::length(volume.Gradient(glm::dvec3(x, y, z), gradientTransform)));
      }
}

/// The worst excesses of random samples over a block's ranges.
struct SampleExcess
{
  double Value = 0.0;
  double Gradient = 0.0;
  double SlackLow = 0.0; // how much of the gradient box lower bound is used (tightness)
};

/// Random samples within one voxel of the block's region stay in its ranges.
void SampleWithinRanges(const Volume& volume, const BlockLayout& layout, const glm::ivec3& block,
  const glm::dmat3& gradientTransform, const ValueRange& value, const ValueRange& gradient,
  std::mt19937& rng, SampleExcess& excess)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const glm::dvec3 first = glm::max(glm::dvec3(layout.FirstPoint(block)) - 1.0, glm::dvec3(0.0));
  const glm::dvec3 last =
    glm::min(glm::dvec3(layout.LastPoint(block)) + 1.0, glm::dvec3(volume.Dims - 1));
  for (int i = 0; i < 400; ++i)
  {
    const glm::dvec3 p = first + (last - first) * glm::dvec3(unit(rng), unit(rng), unit(rng));
    const double v = volume.Sample(p);
    const double g = glm::length(volume.Gradient(p, gradientTransform));
    excess.Value = std::max({ excess.Value, value.Min - v, v - value.Max });
    excess.Gradient = std::max({ excess.Gradient, gradient.Min - g, g - gradient.Max });
    excess.SlackLow = std::max(excess.SlackLow, static_cast<double>(gradient.Min));
  }
}

/// Whether two ranges are equal bit for bit (no NaN in ranges).
bool SameRange(const ValueRange& a, const ValueRange& b)
{
  return a.Min == b.Min && a.Max == b.Max;
}

int CheckRangesAgainstBruteForce(
  const glm::ivec3& dims, int blockSize, const glm::mat3& transform, const char* what)
{
  std::mt19937 rng(7);
  const Volume volume = RandomVolume(dims, rng);
  BlockGridOptions options;
  options.BlockSize = blockSize;
  options.GradientMagnitude = true;
  options.GradientTransform = transform;
  options.Threads = 2;
  const BlockMinMaxGrid grid = BlockMinMaxGrid::Build(volume.Values.data(), dims, options);
  options.Threads = 1;
  const BlockMinMaxGrid serial = BlockMinMaxGrid::Build(volume.Values.data(), dims, options);
  const BlockLayout& layout = grid.GetLayout();
  bool ok = dims != glm::ivec3(37, 20, 9) || layout.BlockDims == glm::ivec3(5, 3, 1); // ceil(36/8)...

  const glm::dmat3 gradientTransform(transform);
  SampleExcess excess;
  for (size_t index = 0; index < layout.GetNumberOfBlocks(); ++index)
  {
    const glm::ivec3 block = layout.BlockOfIndex(index);
    double vmin, vmax, gmax;
    BruteForceBlockRanges(volume, layout, block, gradientTransform, vmin, vmax, gmax);
    const ValueRange value = grid.GetValueRanges()[index];
    const ValueRange gradient = grid.GetGradientMagnitudeRanges()[index];
    ok = ok && value.Min == static_cast<float>(vmin) && value.Max == static_cast<float>(vmax);
    ok = ok && std::abs(gradient.Max - gmax) < 1e-5 && gradient.Min >= 0.0f &&
      gradient.Min <= gradient.Max;
    ok = ok && SameRange(value, serial.GetValueRanges()[index]) &&
      SameRange(gradient, serial.GetGradientMagnitudeRanges()[index]);
    SampleWithinRanges(volume, layout, block, gradientTransform, value, gradient, rng, excess);
  }
  ok = ok && excess.Value <= 1e-6 && excess.Gradient <= 1e-5;
  std::printf("%s: %zu blocks of %d over %dx%dx%d, worst value excess %.2g, worst gradient "
              "excess %.2g, largest gradient lower bound %.3f\n",
    what, layout.GetNumberOfBlocks(), blockSize, dims.x, dims.y, dims.z, excess.Value,
    excess.Gradient, excess.SlackLow);
  return Check(ok, what);
}

/// One block's ranges in the grid's own float arithmetic (min and max are exact in any
/// order, so this is the reference bit for bit): values over the block and its apron, the
/// gradient box and largest squared length of the clamped central differences.
void ExactBlockRanges(const Volume& volume, const BlockLayout& layout, const glm::ivec3& block,
  const glm::mat3& transform, ValueRange& value, ValueRange& gradient)
{
  auto at = [&volume](int x, int y, int z) { return static_cast<float>(volume.At(x, y, z)); };
  const glm::ivec3 lo = glm::max(layout.FirstPoint(block) - 1, 0);
  const glm::ivec3 hi = glm::min(layout.LastPoint(block) + 1, layout.PointDims - 1);
  const float inf = std::numeric_limits<float>::infinity();
  value = { inf, -inf };
  glm::vec3 gmin(inf), gmax(-inf);
  float length2 = 0.0f;
  for (int z = lo.z; z <= hi.z; ++z)
    for (int y = lo.y; y <= hi.y; ++y)
      for (int x = lo.x; x <= hi.x; ++x)
      {
        value = { std::min(value.Min, at(x, y, z)), std::max(value.Max, at(x, y, z)) };
        const glm::vec3 g = transform *
          glm::vec3(at(x + 1, y, z) - at(x - 1, y, z), at(x, y + 1, z) - at(x, y - 1, z),
            at(x, y, z + 1) - at(x, y, z - 1));
        gmin = glm::min(gmin, g);
        gmax = glm::max(gmax, g);
        length2 = std::max(length2, glm::dot(g, g));
      }
  gradient = { glm::length(glm::clamp(glm::vec3(0.0f), gmin, gmax)), std::sqrt(length2) };
}

bool SameRanges(const std::vector<ValueRange>& a, const std::vector<ValueRange>& b)
{
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), SameRange);
}

/// The grid built from a slab source (several slab depths and thread counts) against the
/// one built from the whole vector and the exact reference, bit for bit; every slab asked
/// for lies in the volume and holds at most SlabBlocks * B + 5 layers.
int CheckSlabSource(const glm::ivec3& dims, int blockSize, const glm::mat3& transform)
{
  std::mt19937 rng(11);
  const Volume volume = RandomVolume(dims, rng);
  BlockGridOptions options;
  options.BlockSize = blockSize;
  options.GradientTransform = transform;
  const BlockLayout layout(dims, blockSize);
  std::vector<ValueRange> exactValues(layout.GetNumberOfBlocks());
  std::vector<ValueRange> exactGradients(layout.GetNumberOfBlocks());
  for (size_t i = 0; i < layout.GetNumberOfBlocks(); ++i)
  {
    ExactBlockRanges(
      volume, layout, layout.BlockOfIndex(i), transform, exactValues[i], exactGradients[i]);
  }
  const size_t slice = static_cast<size_t>(dims.x) * dims.y;
  bool ok = true;
  for (int gradient = 0; gradient < 2; ++gradient)
  {
    options.GradientMagnitude = gradient != 0;
    options.SlabBlocks = 2;
    const BlockMinMaxGrid whole = BlockMinMaxGrid::Build(volume.Values.data(), dims, options);
    for (int slabBlocks : { 1, 2, 3, 7, 1000 })
    {
      for (int threads : { 1, 2, 3 })
      {
        options.SlabBlocks = slabBlocks;
        options.Threads = threads;
        std::atomic<bool> inside{ true };
        const int most = slabBlocks * blockSize + 5;
        const BlockMinMaxGrid slabs = BlockMinMaxGrid::Build(
          [&](int zFirst, int zCount, float* out) {
            inside = inside && zFirst >= 0 && zCount >= 1 && zFirst + zCount <= dims.z &&
              zCount <= most;
            std::copy_n(volume.Values.data() + zFirst * slice, zCount * slice, out);
          },
          dims, options);
        ok = ok && inside && SameRanges(slabs.GetValueRanges(), whole.GetValueRanges()) &&
          SameRanges(slabs.GetValueRanges(), exactValues) &&
          slabs.HasGradientMagnitude() == options.GradientMagnitude &&
          SameRanges(slabs.GetGradientMagnitudeRanges(), whole.GetGradientMagnitudeRanges()) &&
          (!options.GradientMagnitude ||
            SameRanges(slabs.GetGradientMagnitudeRanges(), exactGradients));
      }
    }
  }
  std::printf("slab source, %dx%dx%d, B = %d: slab depths 1, 2, 3, 7, all; 1-3 threads\n", dims.x,
    dims.y, dims.z, blockSize);
  return Check(ok, "slab-built grid equals the vector-built one and the exact reference");
}

/// What a slab source throws reaches the caller; bad settings are refused.
int CheckSlabSourceErrors()
{
  const glm::ivec3 dims(20, 20, 40);
  BlockGridOptions options;
  options.Threads = 2;
  bool thrown = false;
  try
  {
    BlockMinMaxGrid::Build(
      [](int zFirst, int, float*) {
        if (zFirst > 10)
        {
          throw std::runtime_error("read failed");
        }
      },
      dims, options);
  }
  catch (const std::runtime_error&)
  {
    thrown = true;
  }
  bool refused = false;
  try
  {
    options.SlabBlocks = 0;
    BlockMinMaxGrid::Build([](int, int, float*) {}, dims, options);
  }
  catch (const std::invalid_argument&)
  {
    refused = true;
  }
  bool empty = false;
  try
  {
    BlockMinMaxGrid::Build(BlockMinMaxGrid::SlabSource(), dims, BlockGridOptions{});
  }
  catch (const std::invalid_argument&)
  {
    empty = true;
  }
  return Check(thrown && refused && empty, "slab source errors (thrown, SlabBlocks 0, empty)");
}

int CheckLayout()
{
  const BlockLayout layout(glm::ivec3(17, 16, 1), 8);
  bool ok = layout.BlockDims == glm::ivec3(2, 2, 1);
  ok = ok && layout.LastPoint(glm::ivec3(1, 1, 0)) == glm::ivec3(16, 15, 0);
  ok = ok && layout.TextureMax(glm::ivec3(1, 1, 0)) == glm::dvec3(1.0, 1.0, 1.0);
  ok = ok && layout.TextureMin(glm::ivec3(1, 1, 0)) == glm::dvec3(0.5, 8.0 / 15.0, 0.0);
  ok = ok && layout.BlockOfTextureCoordinate(glm::dvec3(1.0, 0.5, 0.5)) == glm::ivec3(1, 0, 0);
  ok = ok && layout.BlockOfTextureCoordinate(glm::dvec3(0.5, 0.55, 0.0)) == glm::ivec3(1, 1, 0);
  return Check(ok, "block layout: dims, last points, texture extents, lookup");
}

// ---- classification --------------------------------------------------------------------

/// Independent model of the GPU's 1D lookup (entries at k / (N - 1)).
double Lookup1D(const std::vector<float>& table, const TableMapping& mapping, double value)
{
  const double x = std::clamp(mapping(value), 0.0, 1.0) * (table.size() - 1);
  const size_t k = std::min(static_cast<size_t>(x), table.size() - 1);
  const double f = x - k;
  return (1 - f) * table[k] + (f > 0 ? f * table[k + 1] : 0.0);
}

/// Largest interpolated opacity over table coordinates [a, b] (piecewise linear: the ends and
/// the entries in between).
double MaxOver(const std::vector<float>& table, double a, double b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  const TableMapping identity;
  double best = std::max(Lookup1D(table, identity, a), Lookup1D(table, identity, b));
  for (size_t k = 0; k < table.size(); ++k)
  {
    const double u = static_cast<double>(k) / (table.size() - 1);
    if (u > a && u < b)
    {
      best = std::max(best, static_cast<double>(table[k]));
    }
  }
  return best;
}

/// The GPU's pre-integrated lookup: an M x M table whose entry (i, j) is non-zero iff the
/// 1D function is non-zero over [u_i, u_j], sampled bilinearly at (u_f, u_b).
bool PreIntegratedVisible(
  const std::vector<float>& table, const TableMapping& mapping, int m, double front, double back)
{
  const double xf = std::clamp(mapping(front), 0.0, 1.0) * (m - 1);
  const double xb = std::clamp(mapping(back), 0.0, 1.0) * (m - 1);
  for (int i = static_cast<int>(xf); i <= std::min(static_cast<int>(xf) + 1, m - 1); ++i)
  {
    for (int j = static_cast<int>(xb); j <= std::min(static_cast<int>(xb) + 1, m - 1); ++j)
    {
      const double wi = 1.0 - std::abs(xf - i);
      const double wj = 1.0 - std::abs(xb - j);
      if (wi > 0 && wj > 0 && MaxOver(table, static_cast<double>(i) / (m - 1), static_cast<double>(j) / (m - 1)) > 0)
      {
        return true;
      }
    }
  }
  return false;
}

/// Independent model of the 2D lookup of transfer_function_2d.glsl (an image, texel centres).
double Lookup2D(const std::vector<float>& table, int width, int height, double u, double w)
{
  const auto position = [](double c, int n) {
    return std::clamp(std::clamp(c, 0.0, 1.0) * n - 0.5, 0.0, static_cast<double>(n - 1));
  };
  const double x = position(u, width);
  const double y = position(w, height);
  const int i = std::min(static_cast<int>(x), width - 1);
  const int j = std::min(static_cast<int>(y), height - 1);
  const double fx = x - i;
  const double fy = y - j;
  const auto at = [&](int a, int b) {
    return static_cast<double>(table[std::min(b, height - 1) * width + std::min(a, width - 1)]);
  };
  return (1 - fy) * ((1 - fx) * at(i, j) + fx * at(i + 1, j)) +
    fy * ((1 - fx) * at(i, j + 1) + fx * at(i + 1, j + 1));
}

std::vector<float> SpikyTable(int size, int firstAllowed, std::mt19937& rng)
{
  std::vector<float> table(size, 0.0f);
  std::uniform_int_distribution<int> spikes(1, 3);
  std::uniform_int_distribution<int> where(firstAllowed, size - 1);
  std::uniform_real_distribution<float> height(0.05f, 1.0f);
  for (int s = spikes(rng); s > 0; --s)
  {
    table[where(rng)] = height(rng);
  }
  return table;
}

TableMapping RandomMapping(std::mt19937& rng)
{
  std::uniform_real_distribution<double> lo(-0.1, 0.3);
  std::uniform_real_distribution<double> hi(0.6, 1.2);
  return rng() % 2 ? TableMapping{} : TableMapping::FromRange(lo(rng), hi(rng));
}

/// Random voxel positions: half uniform over the volume, half near the blobs.
struct SamplePositions
{
  glm::ivec3 Dims;
  std::vector<Blob> Blobs;
  std::mt19937 Rng{ 11 };

  glm::dvec3 Next()
  {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    glm::dvec3 p;
    if (this->Rng() % 2)
    {
      p = glm::dvec3(unit(this->Rng), unit(this->Rng), unit(this->Rng)) * glm::dvec3(this->Dims - 1);
    }
    else
    {
      const Blob& blob = this->Blobs[this->Rng() % this->Blobs.size()];
      std::normal_distribution<double> offset(0.0, 2.5 * blob.Sigma);
      p = blob.Center + glm::dvec3(offset(this->Rng), offset(this->Rng), offset(this->Rng));
    }
    return glm::clamp(p, glm::dvec3(0.0), glm::dvec3(this->Dims - 1));
  }
};

const std::vector<Blob> SparseBlobs = {
  { { 20, 15, 12 }, 3.0, 1.0 },
  { { 70, 60, 50 }, 2.5, 0.7 },
  { { 50, 20, 55 }, 1.5, 0.45 },
};
const glm::ivec3 SparseDims(97, 78, 69); // not multiples of 8 (in cells either)

int CheckClassification1D(const Volume& volume, const BlockMinMaxGrid& grid)
{
  const BlockLayout& layout = grid.GetLayout();
  std::mt19937 rng(3);
  SamplePositions positions{ volume.Dims, SparseBlobs };
  size_t visibleSamples = 0;
  size_t violations = 0;
  double emptiest = 0.0;
  for (int trial = 0; trial < 60; ++trial)
  {
    const int sizes[] = { 8, 33, 64, 256 };
    const int n = sizes[trial % 4];
    const std::vector<float> opacities = SpikyTable(n, 1, rng);
    const TableMapping mapping = RandomMapping(rng);
    const BlockOccupancy occupancy = ClassifyBlocks(grid, OpacityTable1D(opacities, mapping));
    emptiest = std::max(emptiest, occupancy.GetEmptyFraction());
    for (int s = 0; s < 20000; ++s)
    {
      const glm::dvec3 p = positions.Next();
      if (Lookup1D(opacities, mapping, volume.Sample(p)) > 0.0)
      {
        ++visibleSamples;
        for (const glm::ivec3& block : BlocksNear(layout, p))
        {
          violations += occupancy.IsOccupied(block) ? 0 : 1;
        }
      }
    }
  }
  // A transfer function of the blobs' upper values: most of the volume is empty.
  std::vector<float> ramp(64, 0.0f);
  for (int k = 13; k < 64; ++k) // u >= 0.2
  {
    ramp[k] = static_cast<float>(k) / 63.0f;
  }
  const BlockOccupancy sparse = ClassifyBlocks(grid, OpacityTable1D(ramp));
  std::printf("1D: %zu visible samples over 60 random spike tables, %zu in empty blocks; "
              "ramp u >= 0.2: %zu of %zu blocks empty (%.1f%%)\n",
    visibleSamples, violations, sparse.EmptyBlocks, sparse.Occupied.size(),
    100.0 * sparse.GetEmptyFraction());
  const bool ok = violations == 0 && visibleSamples > 1000 && sparse.GetEmptyFraction() > 0.6 &&
    sparse.OccupiedBlocks > 0 && sparse.OccupiedBlocks + sparse.EmptyBlocks == sparse.Occupied.size();
  return Check(ok, "1D classification conservative and not trivial");
}

int CheckClassification2D(const Volume& volume, const BlockMinMaxGrid& grid)
{
  const BlockLayout& layout = grid.GetLayout();
  float largestGradient = 0.0f;
  for (const ValueRange& g : grid.GetGradientMagnitudeRanges())
  {
    largestGradient = std::max(largestGradient, g.Max);
  }
  std::mt19937 rng(5);
  SamplePositions positions{ volume.Dims, SparseBlobs };
  std::uniform_real_distribution<double> gradientReach(0.3, 1.2);
  const glm::dmat3 centralDifference(0.5);
  size_t visibleSamples = 0;
  size_t violations = 0;
  for (int trial = 0; trial < 60; ++trial)
  {
    const int sizes[] = { 16, 32, 50 };
    const int width = sizes[trial % 3];
    const int height = sizes[(trial / 3) % 3];
    std::vector<float> opacities(static_cast<size_t>(width) * height, 0.0f);
    std::uniform_int_distribution<int> column(1, width - 1);
    std::uniform_int_distribution<int> row(0, height - 1);
    for (int s = 1 + static_cast<int>(rng() % 3); s > 0; --s)
    {
      opacities[row(rng) * width + column(rng)] = 0.5f;
    }
    const TableMapping valueMapping = RandomMapping(rng);
    const TableMapping gradientMapping = TableMapping::FromRange(0.0, largestGradient * gradientReach(rng));
    const BlockOccupancy occupancy =
      ClassifyBlocks(grid, OpacityTable2D(opacities, width, height, valueMapping, gradientMapping));
    for (int s = 0; s < 20000; ++s)
    {
      const glm::dvec3 p = positions.Next();
      const double u = valueMapping(volume.Sample(p));
      const double w = gradientMapping(glm::length(volume.Gradient(p, centralDifference)));
      if (Lookup2D(opacities, width, height, u, w) > 0.0)
      {
        ++visibleSamples;
        for (const glm::ivec3& block : BlocksNear(layout, p))
        {
          violations += occupancy.IsOccupied(block) ? 0 : 1;
        }
      }
    }
  }
  // Visible where the value is above about 0.23, whatever the gradient.
  const int width = 32, height = 8;
  std::vector<float> band(width * height, 0.0f);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 8; i < width; ++i) // texel 8 is centred at u = 8.5 / 32, blends in from 7.5 / 32
    {
      band[j * width + i] = 0.3f;
    }
  }
  const BlockOccupancy sparse = ClassifyBlocks(grid,
    OpacityTable2D(band, width, height, {}, TableMapping::FromRange(0.0, largestGradient)));
  std::printf("2D: %zu visible samples over 60 random spike tables, %zu in empty blocks "
              "(largest block gradient %.3f per voxel); value band: %.1f%% blocks empty\n",
    visibleSamples, violations, largestGradient, 100.0 * sparse.GetEmptyFraction());
  const bool ok = violations == 0 && visibleSamples > 1000 && sparse.GetEmptyFraction() > 0.6;
  return Check(ok, "2D classification conservative and not trivial");
}

int CheckClassificationPreIntegrated(const Volume& volume, const BlockMinMaxGrid& grid)
{
  const BlockLayout& layout = grid.GetLayout();
  std::mt19937 rng(9);
  SamplePositions positions{ volume.Dims, SparseBlobs };
  std::uniform_real_distribution<double> length(0.05, 0.99 * layout.BlockSize);
  std::normal_distribution<double> direction(0.0, 1.0);
  size_t visibleSegments = 0;
  size_t violations = 0;
  size_t naiveViolations = 0; // what classifying with each block's own range would miss
  for (int trial = 0; trial < 60; ++trial)
  {
    const int sizes[] = { 8, 33, 64, 256 };
    const int n = sizes[trial % 4];
    const int m = trial % 3 == 0 ? n : (trial % 3 == 1 ? 2 * n + 1 : std::max(4, n / 2 + 3));
    const std::vector<float> opacities = SpikyTable(n, 1, rng);
    const TableMapping mapping = RandomMapping(rng);
    const OpacityTable1D table(opacities, mapping);
    const BlockOccupancy occupancy = ClassifyBlocksPreIntegrated(grid, table, m == n ? 0 : m);
    const BlockOccupancy naive = ClassifyBlocks(grid, table);
    for (int s = 0; s < 20000; ++s)
    {
      const glm::dvec3 p0 = positions.Next();
      const glm::dvec3 d = glm::normalize(glm::dvec3(direction(rng), direction(rng), direction(rng)));
      const glm::dvec3 p1 = p0 + d * length(rng);
      if (glm::any(glm::lessThan(p1, glm::dvec3(0.0))) ||
        glm::any(glm::greaterThan(p1, glm::dvec3(volume.Dims - 1))))
      {
        continue;
      }
      if (PreIntegratedVisible(opacities, mapping, m, volume.Sample(p0), volume.Sample(p1)))
      {
        ++visibleSegments;
        const glm::ivec3 b0 = layout.BlockOfVoxelPosition(p0);
        const glm::ivec3 b1 = layout.BlockOfVoxelPosition(p1);
        // The shader drops a segment with an end in an empty block: both must be occupied.
        violations += occupancy.IsOccupied(b0) && occupancy.IsOccupied(b1) ? 0 : 1;
        naiveViolations += naive.IsOccupied(b0) && naive.IsOccupied(b1) ? 0 : 1;
      }
    }
  }
  std::vector<float> ramp(64, 0.0f);
  for (int k = 13; k < 64; ++k)
  {
    ramp[k] = static_cast<float>(k) / 63.0f;
  }
  const BlockOccupancy sparse = ClassifyBlocksPreIntegrated(grid, OpacityTable1D(ramp));
  std::printf("pre-integrated: %zu visible segments, %zu dropped by the dilated classification, "
              "%zu would be by each block's own range; ramp u >= 0.2: %.1f%% blocks empty\n",
    visibleSegments, violations, naiveViolations, 100.0 * sparse.GetEmptyFraction());
  const bool ok = violations == 0 && visibleSegments > 1000 && sparse.GetEmptyFraction() > 0.6;
  return Check(ok, "pre-integrated classification conservative and not trivial");
}

int CheckSpans()
{
  // Entries at k / 4: a value range strictly between entries 1 and 2 blends exactly those.
  const EntrySpan inner = SpanOfValues(0.3, 0.45, {}, 5);
  // An exact entry position also takes both neighbours (GPU rounding).
  const EntrySpan exact = SpanOfValues(0.5, 0.5, {}, 5);
  const EntrySpan flipped = SpanOfValues(0.1, 0.2, TableMapping{ -1.0, 1.0 }, 5);
  const EntrySpan texels = SpanOfValues(0.0, 0.3, {}, 4, TableSampling::TexelCentres);
  std::vector<float> table = { 0, 0, 0, 1, 0 };
  const OpacityTable1D one(table);
  const bool ok = inner.First == 1 && inner.Last == 2 && exact.First == 1 && exact.Last == 3 &&
    flipped.First == 3 && flipped.Last == 4 && texels.First == 0 && texels.Last == 1 &&
    one.IsTransparentOver(0.0, 0.49) && !one.IsTransparentOver(0.0, 0.51) &&
    !one.IsTransparentOver(0.99, 1.5) && one.Sample(0.75) == 1.0;
  return Check(ok, "table spans: straddling entries, negative scale, texel centres");
}

// ---- distance field ---------------------------------------------------------------------

std::vector<uint8_t> BruteForceDistance(const BlockOccupancy& occupancy)
{
  const BlockLayout& layout = occupancy.Layout;
  std::vector<uint8_t> distance(occupancy.Occupied.size(), 255);
  for (size_t i = 0; i < distance.size(); ++i)
  {
    const glm::ivec3 a = layout.BlockOfIndex(i);
    int best = 255;
    for (size_t j = 0; j < distance.size(); ++j)
    {
      if (occupancy.Occupied[j])
      {
        const glm::ivec3 d = glm::abs(layout.BlockOfIndex(j) - a);
        best = std::min(best, std::max({ d.x, d.y, d.z }));
      }
    }
    distance[i] = static_cast<uint8_t>(best);
  }
  return distance;
}

int CheckDistanceField(const BlockOccupancy& sparse)
{
  bool ok = ComputeEmptyBlockDistance(sparse) == BruteForceDistance(sparse);
  std::mt19937 rng(13);
  BlockOccupancy random;
  random.Layout = BlockLayout(glm::ivec3(81, 57, 41), 8); // 10 x 7 x 5 blocks
  random.Occupied.resize(random.Layout.GetNumberOfBlocks());
  for (uint8_t& o : random.Occupied)
  {
    o = rng() % 30 == 0 ? 1 : 0;
  }
  ok = ok && ComputeEmptyBlockDistance(random) == BruteForceDistance(random);
  std::fill(random.Occupied.begin(), random.Occupied.end(), 0);
  const std::vector<uint8_t> none = ComputeEmptyBlockDistance(random);
  ok = ok && std::all_of(none.begin(), none.end(), [](uint8_t d) { return d == 255; });
  BlockOccupancy line; // 300 blocks in a row: the far end is capped at 255
  line.Layout = BlockLayout(glm::ivec3(300 * 8 + 1, 2, 2), 8);
  line.Occupied.assign(300, 0);
  line.Occupied[0] = 1;
  const std::vector<uint8_t> capped = ComputeEmptyBlockDistance(line);
  ok = ok && capped[0] == 0 && capped[17] == 17 && capped[255] == 255 && capped[299] == 255;
  return Check(ok, "Chebyshev block distance equals brute force (sparse, random, none, capped)");
}

// ---- tight proxy ------------------------------------------------------------------------

int CheckTightProxy(const BlockOccupancy& sparse)
{
  const ConvexProxy hull = ComputeTightProxy(sparse);
  bool ok = !hull.IsEmpty();
  const TriangleMesh mesh = hull.Triangulate();
  const double volume = SignedVolume(mesh);
  glm::dvec3 center(0.0);
  for (const glm::dvec3& p : mesh.Points)
  {
    center += p / static_cast<double>(mesh.Points.size());
  }
  // Every corner of every occupied block is inside every face of the hull.
  double worst = -1e30;
  double occupiedVolume = 0.0;
  const BlockLayout& layout = sparse.Layout;
  for (size_t index = 0; index < sparse.Occupied.size(); ++index)
  {
    if (!sparse.Occupied[index])
    {
      continue;
    }
    const glm::ivec3 block = layout.BlockOfIndex(index);
    const glm::dvec3 lo = layout.TextureMin(block);
    const glm::dvec3 hi = layout.TextureMax(block);
    occupiedVolume += (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
    for (int corner = 0; corner < 8; ++corner)
    {
      const glm::dvec3 c(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
      for (const auto& face : hull.GetFaces())
      {
        glm::dvec3 normal(0.0), faceCenter(0.0);
        for (size_t i = 0; i < face.size(); ++i)
        {
          normal += glm::cross(face[i], face[(i + 1) % face.size()]);
          faceCenter += face[i] / static_cast<double>(face.size());
        }
        normal = glm::normalize(normal);
        if (glm::dot(normal, faceCenter - center) < 0)
        {
          normal = -normal;
        }
        worst = std::max(worst, glm::dot(normal, c - faceCenter));
      }
    }
  }
  ok = ok && worst <= 1e-9 && volume < 0.9 && volume >= occupiedVolume - 1e-12;
  std::printf("tight proxy: %zu faces, volume %.4f of the unit cube (occupied blocks %.4f), "
              "worst corner outside a face %.2g\n",
    hull.GetFaces().size(), volume, occupiedVolume, worst);

  // One occupied block: the 26-DOP of a box is the box.
  BlockOccupancy single = sparse;
  std::fill(single.Occupied.begin(), single.Occupied.end(), 0);
  const glm::ivec3 last = layout.BlockDims - 1; // a clamped, smaller block at the far corner
  single.Occupied[layout.Index(last)] = 1;
  const glm::dvec3 size = layout.TextureMax(last) - layout.TextureMin(last);
  const double singleVolume = SignedVolume(ComputeTightProxy(single).Triangulate());
  ok = ok && std::abs(singleVolume - size.x * size.y * size.z) < 1e-7;
  std::fill(single.Occupied.begin(), single.Occupied.end(), 0);
  ok = ok && ComputeTightProxy(single).IsEmpty() && ComputeTightProxyPlanes(single).empty();
  return Check(ok, "tight proxy contains the occupied blocks, smaller than the cube; box; empty");
}

} // namespace

int TestBlockGrid(int, char*[])
{
  int failures = 0;
  failures += CheckLayout();
  const glm::mat3 central(0.5f);
  const glm::mat3 skewed(0.9f, 0.1f, -0.3f, 0.0f, 0.4f, 0.2f, 0.5f, -0.2f, 1.5f); // e.g. world axes
  failures += CheckRangesAgainstBruteForce({ 37, 20, 9 }, 8, central, "min-max with apron");
  failures += CheckRangesAgainstBruteForce(
    { 37, 20, 9 }, 8, skewed, "min-max with apron, general gradient transform");
  failures += CheckRangesAgainstBruteForce({ 5, 3, 1 }, 2, central, "min-max, flat volume, B = 2");
  failures += CheckRangesAgainstBruteForce({ 18, 17, 30 }, 5, skewed, "min-max, B = 5");
  failures += CheckSpans();
  failures += CheckSlabSource({ 37, 20, 29 }, 8, skewed);
  failures += CheckSlabSource({ 33, 41, 65 }, 8, central); // 64 cells along z: 8 block layers
  failures += CheckSlabSource({ 18, 17, 30 }, 5, skewed);
  failures += CheckSlabSource({ 5, 3, 1 }, 2, central);
  failures += CheckSlabSourceErrors();

  const Volume sparse = BlobVolume(SparseDims, SparseBlobs);
  BlockGridOptions options;
  options.GradientMagnitude = true;
  const BlockMinMaxGrid grid = BlockMinMaxGrid::Build(sparse.Values.data(), sparse.Dims, options);
  failures += CheckClassification1D(sparse, grid);
  failures += CheckClassification2D(sparse, grid);
  failures += CheckClassificationPreIntegrated(sparse, grid);

  std::vector<float> ramp(64, 0.0f);
  std::fill(ramp.begin() + 13, ramp.end(), 1.0f);
  const BlockOccupancy occupancy = ClassifyBlocks(grid, OpacityTable1D(ramp));
  failures += CheckDistanceField(occupancy);
  failures += CheckTightProxy(occupancy);
  std::printf("%s\n", failures == 0 ? "all ok" : "FAILED");
  return failures == 0 ? 0 : 1;
}
