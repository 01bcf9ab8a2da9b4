/**
 * @file BenchSizes.h
 * @brief raystage-bench's size rows: per (big) dataset and mapper, host memory,
 * texture bytes, time to first image, ms/frame and RMSE, each measured in a
 * fresh child process so that one mapper's memory does not count for another.
 *
 * The parent re-executes the bench (/proc/self/exe) with the hidden option
 * `--size-row DATASET MAPPER IMAGE` once per mapper ("reference": the CPU
 * reference renderer, "raystage", "vtk-gpu"); the child makes the dataset,
 * opens its window, reads /proc/self/status (VmRSS), creates the mapper,
 * renders the first image (glFinish), reads VmRSS again, times a few more
 * frames, writes its float image to IMAGE (EXR) and prints one result line
 * (SizeRowLine). The parent compares the images: against the reference where
 * one was rendered, else Raystage against the stock mapper.
 */
#ifndef BenchSizes_h
#define BenchSizes_h

#include "BenchOptions.h"

#include <string>
#include <vector>

namespace raystage_bench
{
struct SizeRow
{
  std::string Dataset;
  std::string Type; // the scalar type's name
  long long Voxels = 0;
  std::string Mapper;               // "reference", "raystage", "vtk-gpu"
  std::string Status = "no result"; // "ok", "error" (reported one, not drawn), "crashed"
  std::string Message;              // the first error, or why there is no result
  double GrowthMiB = -1;            // VmRSS after the first image - before the mapper existed
  double PeakMiB = -1;              // VmHWM of the child at its end (the dataset included)
  double TextureBytes = -1;         // resident 3D texture bytes of the volume
  std::string TextureNote;          // how TextureBytes is known ("est.", "TODO est.", "")
  double FirstImageSeconds = -1;    // mapper creation to the end of the first Render + glFinish
  double MsPerFrame = -1;           // median of Frames renders after the first
  int Frames = 0;
  double RMSE = -1;         // of the float image, against RMSEAgainst (-1: not compared)
  std::string RMSEAgainst;  // "reference" or "vtk-gpu"
  std::string Image;        // the child's EXR
  std::string TransferFunction; // the dataset's, as a sentence (the child made it)
};

/**
 * The size rows of the named size datasets (FindSizeDataset), three child
 * processes each (the reference only where it is affordable: at most
 * ReferenceVoxelLimit voxels), appended to `rows`. False when a child for
 * Raystage or the reference gave no result (crashed, timed out, could not
 * run); the stock mapper's crash is reported as its row's result.
 */
bool BenchSizes(
  const std::vector<std::string>& names, const Options& options, std::vector<SizeRow>& rows);

/// Volumes above this many voxels get no CPU reference in the size rows (RMSE against stock).
constexpr long long ReferenceVoxelLimit = 512LL * 512 * 512;

/// The CPU reference's fixed samples per voxel in the size rows (no automatic convergence).
constexpr double ReferenceSamplesPerVoxel = 4.0;

/// The child of --size-row: measures one row and prints its line; the exit code.
int RunSizeRowChild(const Options& options);

/// The child's result line ("@@size-row key=value ... | texture note | transfer function | message").
std::string SizeRowLine(const SizeRow& row);

/// Reads a result line into `row`; false if `line` is not one.
bool ParseSizeRowLine(const std::string& line, SizeRow& row);
} // namespace raystage_bench

#endif
