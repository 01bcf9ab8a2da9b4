// raystage-bench: run time against error, Raystage beside VTK's stock GPU ray
// caster (vtkOpenGLGPUVolumeRayCastMapper), in one process, window and camera.
//
// For each dataset it renders the converged CPU reference (vtkRaystageReferenceRenderer),
// then sweeps the sampling rate (samples per voxel along the ray) for Raystage
// (each classification, with and without empty-space skipping) and for the
// stock mapper at the same sample distance (min spacing / rate, no auto
// adjustment). Per row: median ms/frame (glFinish before reading the clock),
// RMSE, max abs error and PSNR of the unquantised float RGBA image
// (premultiplied, over transparent black) against the reference, and the mean
// number of volume-texture samples per pixel (counted by Raystage's statistics
// pass; for the stock mapper an estimate from each pixel's ray segment).
//
// Writes into --out: results.json, results.csv, results.md, error_vs_time.png
// (log-log RMSE against ms/frame, one chart per dataset) and per dataset
// reference-<name>.exr / .png.
//
// --sizes (or size datasets in --datasets, the group "sizes") adds the size
// rows: big generated volumes, per mapper host memory, texture bytes, time to
// first image, ms/frame and RMSE, each measured in a child process of this
// executable (BenchSizes.h); sizes.csv and a "sizes" table in results.md.
// --tf FILE: a ParaView preset JSON as every dataset's transfer function.
//
//   raystage-bench [--data FILE...] [--datasets NAME,...] [--out DIR] [--size W H] [--quick]
//                  [--sizes] [--tf FILE]
//
// BenchOptions: the command line; BenchDatasets: the volumes; BenchRun: one
// dataset's reference and sweep; BenchSizes: the size rows; BenchReports: the output files.
#include "BenchDatasets.h"
#include "BenchOptions.h"
#include "BenchReports.h"
#include "BenchRun.h"
#include "BenchSizes.h"

#include "RaystagePreset.h"

#include "vtkTimerLog.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
using namespace raystage_bench;

// What the run has gathered so far.
struct Results
{
  std::vector<Row> Rows;
  std::vector<DatasetSummary> Summaries;
  std::vector<SizeRow> Sizes;
  int Failures = 0;
};

// The size datasets named (the group "sizes" expanded, --sizes adding it), in order, once each.
std::vector<std::string> SizeDatasetNames(const Options& options)
{
  std::vector<std::string> named = GeneratedDatasetNames(options);
  if (options.Sizes)
  {
    named.push_back("sizes");
  }
  std::vector<std::string> names;
  SizeDatasetInfo info;
  for (const std::string& name : named)
  {
    const std::vector<std::string> group =
      name == "sizes" ? SizeGroupNames() : std::vector<std::string>{ name };
    for (const std::string& n : group)
    {
      if (FindSizeDataset(n, info) && std::find(names.begin(), names.end(), n) == names.end())
      {
        names.push_back(n);
      }
    }
  }
  return names;
}

// A file's dataset with --tf applied; false (and a message) if unusable.
bool ReadBenchDataset(const std::string& file, const Options& options, Dataset& d)
{
  std::string error;
  if (!ReadDataset(file, d, error) ||
    (!options.TransferFunctionFile.empty() &&
      !ApplyPresetFile(options.TransferFunctionFile, d, error)))
  {
    std::fprintf(stderr, "raystage-bench: %s: %s\n", file.c_str(), error.c_str());
    return false;
  }
  return true;
}

void Run(const Dataset& d, const Options& options, const std::vector<double>& rates,
  Results& results)
{
  DatasetSummary summary;
  const double t0 = vtkTimerLog::GetUniversalTime();
  if (!BenchDataset(d, options, rates, results.Rows, summary))
  {
    ++results.Failures;
  }
  results.Summaries.push_back(summary);
  std::printf("[%s] done in %.0f s\n", d.Name.c_str(), vtkTimerLog::GetUniversalTime() - t0);
  std::fflush(stdout);
}

// The generated datasets, then the files; false on an unknown dataset name.
bool RunAll(const Options& options, const std::vector<double>& rates, Results& results)
{
  SizeDatasetInfo info;
  for (const std::string& name : GeneratedDatasetNames(options))
  {
    if (name == "sizes" || FindSizeDataset(name, info))
    {
      continue; // the size rows, after the sweeps
    }
    Dataset d;
    std::printf("[%s] generating ...\n", name.c_str());
    std::fflush(stdout);
    std::string error;
    if (!MakeBenchDataset(name, options.TransferFunctionFile, d, error))
    {
      std::fprintf(stderr, "raystage-bench: %s\n%s", error.c_str(), Usage);
      return false;
    }
    Run(d, options, rates, results);
  }
  for (const std::string& file : options.DataFiles)
  {
    Dataset d;
    if (!ReadBenchDataset(file, options, d))
    {
      ++results.Failures;
      continue;
    }
    Run(d, options, rates, results);
  }
  const std::vector<std::string> sizes = SizeDatasetNames(options);
  if (!sizes.empty() && !BenchSizes(sizes, options, results.Sizes))
  {
    ++results.Failures;
  }
  return true;
}

// results.{json,csv,md} and error_vs_time.png; false if one could not be written.
bool WriteReports(const Options& options, const Results& results, double seconds)
{
  const std::string& out = options.Out;
  bool written = WriteJson(out + "/results.json", results.Rows);
  written = WriteCsv(out + "/results.csv", results.Rows) && written;
  written = WriteMarkdown(out + "/results.md", results.Rows, results.Summaries, results.Sizes,
              options, seconds) &&
    written;
  if (!results.Sizes.empty())
  {
    written = WriteSizesCsv(out + "/sizes.csv", results.Sizes) && written;
  }
  if (!results.Summaries.empty() &&
    !WritePlot(out + "/error_vs_time.png", results.Rows, results.Summaries))
  {
    std::printf("could not write the plot\n");
    written = false;
  }
  return written;
}
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  if (!ParseOptions(argc, argv, options))
  {
    std::fprintf(stderr, "%s", Usage);
    return 2;
  }
  if (!options.ChildDataset.empty())
  {
    return RunSizeRowChild(options);
  }
  std::string error;
  raystage_toolkit::ParaViewPreset preset;
  if (!options.TransferFunctionFile.empty() &&
    !raystage_toolkit::ReadParaViewPreset(options.TransferFunctionFile, preset, error))
  {
    std::fprintf(stderr, "raystage-bench: --tf: %s\n", error.c_str());
    return 2;
  }
  const double start = vtkTimerLog::GetUniversalTime();
  if (!vtksys::SystemTools::MakeDirectory(options.Out))
  {
    std::fprintf(stderr, "raystage-bench: cannot create %s\n", options.Out.c_str());
    return 1;
  }
  const std::vector<double> rates = SamplingRates(options);
  std::printf("raystage-bench: %dx%d, rates", options.Width, options.Height);
  for (double r : rates)
  {
    std::printf(" %g", r);
  }
  std::printf("; output %s\n", options.Out.c_str());
  std::fflush(stdout);

  Results results;
  if (!RunAll(options, rates, results))
  {
    return 2;
  }
  const double seconds = vtkTimerLog::GetUniversalTime() - start;
  const bool written = WriteReports(options, results, seconds);
  std::printf("raystage-bench: %zu rows, %zu size rows, %.0f s; wrote %s/results.{json,csv,md}%s%s\n",
    results.Rows.size(), results.Sizes.size(), seconds, options.Out.c_str(),
    results.Summaries.empty() ? "" : ", error_vs_time.png, reference-*.{exr,png}",
    results.Sizes.empty() ? "" : ", sizes.csv, size-*.exr");
  return results.Failures == 0 && written ? 0 : 1;
}
