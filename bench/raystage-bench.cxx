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
//   raystage-bench [--data FILE...] [--datasets NAME,...] [--out DIR] [--size W H] [--quick]
//
// BenchOptions: the command line; BenchDatasets: the volumes; BenchRun: one
// dataset's reference and sweep; BenchReports: the output files.
#include "BenchDatasets.h"
#include "BenchOptions.h"
#include "BenchReports.h"
#include "BenchRun.h"

#include "vtkTimerLog.h"
#include "vtksys/SystemTools.hxx"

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
  int Failures = 0;
};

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
  for (const std::string& name : GeneratedDatasetNames(options))
  {
    Dataset d;
    std::printf("[%s] generating ...\n", name.c_str());
    std::fflush(stdout);
    if (!MakeGeneratedDataset(name, d))
    {
      std::fprintf(stderr, "raystage-bench: unknown dataset %s\n%s", name.c_str(), Usage);
      return false;
    }
    Run(d, options, rates, results);
  }
  for (const std::string& file : options.DataFiles)
  {
    Dataset d;
    std::string error;
    if (!ReadDataset(file, d, error))
    {
      std::fprintf(stderr, "raystage-bench: %s: %s\n", file.c_str(), error.c_str());
      ++results.Failures;
      continue;
    }
    Run(d, options, rates, results);
  }
  return true;
}

// results.{json,csv,md} and error_vs_time.png; false if one could not be written.
bool WriteReports(const Options& options, const Results& results, double seconds)
{
  const std::string& out = options.Out;
  bool written = WriteJson(out + "/results.json", results.Rows);
  written = WriteCsv(out + "/results.csv", results.Rows) && written;
  written =
    WriteMarkdown(out + "/results.md", results.Rows, results.Summaries, options, seconds) &&
    written;
  if (!WritePlot(out + "/error_vs_time.png", results.Rows, results.Summaries))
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
  std::printf("raystage-bench: %zu rows, %.0f s; wrote %s/results.{json,csv,md}, "
              "error_vs_time.png, reference-*.{exr,png}\n",
    results.Rows.size(), seconds, options.Out.c_str());
  return results.Failures == 0 && written ? 0 : 1;
}
