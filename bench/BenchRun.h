/**
 * @file BenchRun.h
 * @brief One dataset of raystage-bench: the CPU reference, then the sweep of
 * sampling rates for Raystage (each classification, skipping off and on) and
 * for the stock GPU ray caster, a Row per rendering.
 */
#ifndef BenchRun_h
#define BenchRun_h

#include "BenchDatasets.h"
#include "BenchOptions.h"

#include <string>
#include <vector>

namespace raystage_bench
{
struct Row
{
  std::string Renderer; // "raystage" or "vtk-gpu"
  std::string Dataset;
  int Width = 0;
  int Height = 0;
  double SamplingRate = 0.0;
  double ErrorTarget = 0.0; // Raystage's ErrorTarget (1/255); 0: the fixed SamplingRate
  std::string Classification; // "tf1d", "preintegrated"
  bool Ess = false;
  double MsPerFrame = 0.0;
  int Frames = 0;
  double RMSE = 0.0;
  double MaxAbs = 0.0;
  double PSNR = 0.0;
  double SamplesPerPixel = 0.0; // measured (Raystage statistics) or estimated (stock)
  double FullRaySamplesPerPixel = 0.0; // the full-ray estimate for both
  bool SamplesMeasured = false;
  // Raystage: ray samples taken / ray samples in blocks that can be visible (0: not known).
  double TakenPerNonEmpty = 0.0;
};

struct DatasetSummary
{
  Dataset Data;
  double ReferenceSamplesPerVoxel = 0.0;
  double ReferenceConvergenceRMSE = 0.0;
  bool ReferenceConverged = false;
  double ReferenceSeconds = 0.0;
  double EmptyBlocks = 0.0; // the share of 8^3 blocks Raystage classified empty
};

/// Whether Raystage's sweep rows are jittered: --jittering, else the mapper's default.
bool RaystageJittering(const Options& options);

/**
 * Renders the reference of `data` (written to <out>/reference-<name>.exr and
 * .png), then every renderer and rate, appending a Row each to `rows`. False
 * when a rendering could not be measured.
 */
bool BenchDataset(const Dataset& data, const Options& options, const std::vector<double>& rates,
  std::vector<Row>& rows, DatasetSummary& summary);
} // namespace raystage_bench

#endif
