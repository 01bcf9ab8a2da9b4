/**
 * @file BenchReports.h
 * @brief raystage-bench's output files: results.json, results.csv, results.md
 * (a table per dataset and the Raystage/stock ms ratio at equal rate) and
 * error_vs_time.png (log-log RMSE against ms/frame, a chart per dataset).
 */
#ifndef BenchReports_h
#define BenchReports_h

#include "BenchOptions.h"
#include "BenchRun.h"
#include "BenchSizes.h"

#include <string>
#include <vector>

namespace raystage_bench
{
bool WriteJson(const std::string& path, const std::vector<Row>& rows);

bool WriteCsv(const std::string& path, const std::vector<Row>& rows);

/// `seconds`: the bench's whole run time. The sizes table follows the sweeps' when there are size rows.
bool WriteMarkdown(const std::string& path, const std::vector<Row>& rows,
  const std::vector<DatasetSummary>& summaries, const std::vector<SizeRow>& sizes,
  const Options& options, double seconds);

/// The size rows (BenchSizes.h) as CSV, one line per (dataset, mapper).
bool WriteSizesCsv(const std::string& path, const std::vector<SizeRow>& sizes);

/// One chart per dataset, one line per series (renderer and configuration), a mark per rate.
bool WritePlot(const std::string& path, const std::vector<Row>& rows,
  const std::vector<DatasetSummary>& summaries);
} // namespace raystage_bench

#endif
