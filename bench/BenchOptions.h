/**
 * @file BenchOptions.h
 * @brief raystage-bench's command line: what to render, where, at what size.
 */
#ifndef BenchOptions_h
#define BenchOptions_h

#include <string>
#include <vector>

namespace raystage_bench
{
struct Options
{
  std::vector<std::string> DataFiles;
  std::vector<std::string> Datasets; // generated ones by name; empty: the default set
  std::string Out = "bench-output";
  int Width = 512;
  int Height = 512;
  bool SizeGiven = false;
  bool Quick = false;
  bool Sizes = false;               // --sizes: the size rows of the "sizes" group
  std::string TransferFunctionFile; // --tf: a ParaView preset JSON for every dataset
  std::vector<double> Rates;        // --rates: instead of the default ones
  std::vector<double> ErrorTargets; // --error-targets: Raystage rows per ErrorTarget (1/255)
  int Jittering = -1;               // --jittering on|off for Raystage's rows; -1: its default
  // The hidden --size-row DATASET MAPPER IMAGE: this process is the child that measures one
  // size row (BenchSizes.h) and writes its float image to IMAGE.
  std::string ChildDataset;
  std::string ChildMapper;
  std::string ChildImage;
};

/// The usage text (printed on bad arguments).
extern const char* const Usage;

/// Fills options from the command line; false when an argument is not understood.
bool ParseOptions(int argc, char* argv[], Options& options);

/// The sampling rates swept (samples per voxel): 0.25 to 8, or 0.5 to 4 with --quick.
std::vector<double> SamplingRates(const Options& options);

/**
 * The generated datasets named: --datasets (the group name "sizes" included
 * as it is), else the default set (none with --data or --sizes alone).
 */
std::vector<std::string> GeneratedDatasetNames(const Options& options);
} // namespace raystage_bench

#endif
