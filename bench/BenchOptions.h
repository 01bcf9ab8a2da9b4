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
};

/// The usage text (printed on bad arguments).
extern const char* const Usage;

/// Fills options from the command line; false when an argument is not understood.
bool ParseOptions(int argc, char* argv[], Options& options);

/// The sampling rates swept (samples per voxel): 0.25 to 8, or 0.5 to 4 with --quick.
std::vector<double> SamplingRates(const Options& options);

/// The generated datasets to run: --datasets, else the default set (none with only --data).
std::vector<std::string> GeneratedDatasetNames(const Options& options);
} // namespace raystage_bench

#endif
