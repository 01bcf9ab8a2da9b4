// raystage-block-timings: the time of the empty-space skipping core on a 256^3
// float volume of five gaussian blobs (most 8^3 blocks empty), plain C++ (no
// VTK, no GL): the block min-max grid (threaded and on one thread, with the
// gradient magnitude, from a slab source that copies slabs), block
// classification (1D, 2D and pre-integrated, mean of 20), the empty-block
// distance field and the tight proxy. Prints the figures; asserts nothing.
//
//   raystage-block-timings
#include "AnalyticVolumes.h"
#include "BlockClassification.h"
#include "BlockMinMaxGrid.h"
#include "TightProxy.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <thread>
#include <vector>

namespace
{
using namespace raystage;
using Clock = std::chrono::steady_clock;

const glm::ivec3 Dims(256);
constexpr int Repeats = 20; // classification and distance field: the mean of this many

double MillisecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct GridTimings
{
  double Build = 0.0, BuildSerial = 0.0, BuildGradient = 0.0, Slab = 0.0, SlabGradient = 0.0;
};

struct ClassifyTimings
{
  double Classify1D = 0.0, Classify2D = 0.0, ClassifyPreIntegrated = 0.0, Distance = 0.0;
  double Hull = 0.0, HullVolume = 0.0;
  int Farthest = 0;
  BlockOccupancy Occupancy1D, Occupancy2D, OccupancyPreIntegrated;
};

std::vector<float> BlobVolume256()
{
  return SampleGaussianBlobs(Dims,
    { { { 60, 70, 80 }, 12.0, 1.0 }, { { 180, 160, 90 }, 16.0, 0.8 },
      { { 128, 200, 190 }, 9.0, 0.9 }, { { 200, 60, 200 }, 14.0, 0.6 },
      { { 90, 180, 40 }, 7.0, 1.0 } });
}

/// The time of building the grid from a slab source that copies slabs (as the VTK side reads
/// its array).
double TimeSlabBuild(const std::vector<float>& volume, const BlockGridOptions& options)
{
  const size_t slice = static_cast<size_t>(Dims.x) * Dims.y;
  const BlockMinMaxGrid::SlabSource source = [&volume, slice](int zFirst, int zCount, float* out) {
    std::copy_n(volume.data() + zFirst * slice, zCount * slice, out);
  };
  const auto start = Clock::now();
  BlockMinMaxGrid::Build(source, Dims, options);
  return MillisecondsSince(start);
}

/// Builds the value grid and the grid with gradient magnitudes (returned), timing each build.
GridTimings TimeGridBuilds(
  const std::vector<float>& volume, BlockMinMaxGrid& values, BlockMinMaxGrid& withGradient)
{
  GridTimings t;
  BlockGridOptions options;
  auto start = Clock::now();
  values = BlockMinMaxGrid::Build(volume.data(), Dims, options);
  t.Build = MillisecondsSince(start);
  options.Threads = 1;
  start = Clock::now();
  BlockMinMaxGrid::Build(volume.data(), Dims, options);
  t.BuildSerial = MillisecondsSince(start);
  options.Threads = 0;
  options.GradientMagnitude = true;
  start = Clock::now();
  withGradient = BlockMinMaxGrid::Build(volume.data(), Dims, options);
  t.BuildGradient = MillisecondsSince(start);
  t.SlabGradient = TimeSlabBuild(volume, options);
  options.GradientMagnitude = false;
  t.Slab = TimeSlabBuild(volume, options);
  return t;
}

/// The mean time of `Repeats` calls of `compute`, its last result in `result`.
template <typename Result, typename Compute>
double TimeRepeated(Result& result, Compute compute)
{
  const auto start = Clock::now();
  for (int i = 0; i < Repeats; ++i)
  {
    result = compute();
  }
  return MillisecondsSince(start) / Repeats;
}

/// Opacity 0.5 from u >= 0.3 (256 entries).
OpacityTable1D StepTable1D()
{
  std::vector<float> ramp(256, 0.0f);
  for (int k = 77; k < 256; ++k) // u >= 0.3
  {
    ramp[k] = 0.5f;
  }
  return OpacityTable1D(ramp);
}

/// Opacity 0.5 from value column 20 of 64, at every gradient magnitude in [0, 0.1].
OpacityTable2D BandTable2D()
{
  std::vector<float> band(64 * 64, 0.0f);
  for (int j = 0; j < 64; ++j)
    for (int i = 20; i < 64; ++i)
      band[j * 64 + i] = 0.5f;
  return OpacityTable2D(band, 64, 64, {}, TableMapping::FromRange(0.0, 0.1));
}

/// Classification of both grids, the distance field and the tight proxy of the 1D occupancy.
ClassifyTimings TimeClassification(
  const BlockMinMaxGrid& values, const BlockMinMaxGrid& withGradient)
{
  ClassifyTimings t;
  const OpacityTable1D table1D = StepTable1D();
  const OpacityTable2D table2D = BandTable2D();
  t.Classify1D = TimeRepeated(t.Occupancy1D, [&] { return ClassifyBlocks(values, table1D); });
  t.Classify2D = TimeRepeated(t.Occupancy2D, [&] { return ClassifyBlocks(withGradient, table2D); });
  t.ClassifyPreIntegrated = TimeRepeated(t.OccupancyPreIntegrated,
    [&] { return ClassifyBlocksPreIntegrated(values, table1D, 128); });
  std::vector<uint8_t> distance;
  t.Distance = TimeRepeated(distance, [&] { return ComputeEmptyBlockDistance(t.Occupancy1D); });
  t.Farthest = *std::max_element(distance.begin(), distance.end());
  const auto start = Clock::now();
  const ConvexProxy hull = ComputeTightProxy(t.Occupancy1D);
  t.Hull = MillisecondsSince(start);
  t.HullVolume = SignedVolume(hull.Triangulate());
  return t;
}

void PrintTimings(const glm::ivec3& blocks, const GridTimings& grid, const ClassifyTimings& c)
{
  std::printf("256^3 (%dx%dx%d blocks of 8), %u hardware threads:\n", blocks.x, blocks.y, blocks.z,
    std::thread::hardware_concurrency());
  std::printf("  build values %.1f ms (1 thread %.1f ms), with gradient magnitude %.1f ms\n",
    grid.Build, grid.BuildSerial, grid.BuildGradient);
  std::printf("  from a slab source (copies): values %.1f ms, with gradient magnitude %.1f ms\n",
    grid.Slab, grid.SlabGradient);
  std::printf("  classify 1D %.3f ms (%.1f%% empty), 2D %.3f ms (%.1f%% empty), "
              "pre-integrated %.3f ms (%.1f%% empty)\n",
    c.Classify1D, 100 * c.Occupancy1D.GetEmptyFraction(), c.Classify2D,
    100 * c.Occupancy2D.GetEmptyFraction(), c.ClassifyPreIntegrated,
    100 * c.OccupancyPreIntegrated.GetEmptyFraction());
  std::printf("  distance field %.3f ms (largest %d blocks), tight proxy %.3f ms (volume %.3f)\n",
    c.Distance, c.Farthest, c.Hull, c.HullVolume);
}
} // namespace

int main(int argc, char*[])
{
  if (argc > 1)
  {
    std::fprintf(stderr, "usage: raystage-block-timings (no arguments)\n");
    return 2;
  }
  const std::vector<float> volume = BlobVolume256();
  BlockMinMaxGrid values, withGradient;
  const GridTimings grid = TimeGridBuilds(volume, values, withGradient);
  const ClassifyTimings classify = TimeClassification(values, withGradient);
  PrintTimings(values.GetLayout().BlockDims, grid, classify);
  return 0;
}
