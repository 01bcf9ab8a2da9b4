#include "BenchReports.h"

#include "RaystageCapture.h"

#include "vtkAxis.h"
#include "vtkChartMatrix.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkVector.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace raystage_bench
{
namespace
{
std::string Format(const char* format, double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

// A JSON number (finite), or null.
std::string JsonNumber(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  return Format("%.9g", value);
}

std::string RowLabel(const Row& r)
{
  if (r.Renderer == "vtk-gpu")
  {
    return "vtk-gpu";
  }
  return "raystage " + r.Classification + (r.ErrorTarget > 0 ? " target" : r.Ess ? " +ess" : "");
}

// The series of a dataset in the order they first appear (only Raystage's if raystageOnly).
std::vector<std::string> SeriesLabels(
  const std::vector<Row>& rows, const std::string& dataset, bool raystageOnly)
{
  std::vector<std::string> labels;
  for (const Row& r : rows)
  {
    if (r.Dataset == dataset && (!raystageOnly || (r.Renderer == "raystage" && !(r.ErrorTarget > 0))) &&
      std::find(labels.begin(), labels.end(), RowLabel(r)) == labels.end())
    {
      labels.push_back(RowLabel(r));
    }
  }
  return labels;
}

const char* const MarkdownIntro =
  " s. Errors are against the CPU reference on premultiplied linear RGBA in [0,1] over "
  "transparent black, read unquantised from a float framebuffer; RMSE and max abs are "
  "given in units of 1/255. Both renderers end a ray at opacity 1 - 1/255 (the stock "
  "mapper's fixed threshold); the stock mapper is not jittered (VTK's default), Raystage as "
  "said below; the stock mapper samples every min spacing / "
  "rate world units (AutoAdjustSampleDistances off). ms/frame: median of the timed "
  "frames (count in the table) after a warm-up, glFinish before reading the clock. "
  "Samples/pixel: volume-texture reads per pixel, averaged over all pixels. For Raystage they "
  "are **counted** by the mapper's statistics pass (vtkRaystageMapper::"
  "GetLastFrameStatistics().TextureSamples, so early termination and skipped space show); "
  "the stock mapper has no counter, so its figure is an **estimate**: the samples a full "
  "ray segment through the box takes, ceil(world length / sample distance), without early "
  "termination. The column *full-ray est.* gives that estimate for both (ceil(voxels * "
  "rate) for Raystage). *taken / in non-empty blocks*: Raystage's ray samples over those "
  "of them that fall in 8^3 blocks that can be visible (1: nothing sampled in empty "
  "space).\n\n";

const char* const SizesIntro =
  "## sizes\n\n"
  "Big generated volumes, Raystage and the stock vtkOpenGLGPUVolumeRayCastMapper at 1 sample "
  "per voxel (no jittering, rays ended at opacity 1 - 1/255), each (dataset, mapper) in a "
  "fresh child process. *Host growth*: VmRSS after the first image minus VmRSS before the "
  "mapper was created (the dataset and the OpenGL context already exist). *Peak*: the "
  "child's VmHWM at its end, the generated dataset included. *Texture*: the volume's 3D "
  "texture bytes: Raystage's as it reports them (ResidentTextureBytes: the bricks held, "
  "without those left out as empty); *est.* = the input type's bytes per voxel x voxels "
  "(the stock mapper). *First image*: from creating the "
  "mapper to the end of the first Render() with glFinish (upload, block grid, shader "
  "compile); for the reference row, its CPU render time. *ms/frame*: median of the timed "
  "frames after the first (count in *frames*). *RMSE* (1/255) of the float image against "
  "*RMSE vs*: the CPU reference (4 samples per voxel, no automatic convergence) where the "
  "volume has at most 512^3 voxels; above that a reference takes minutes and 8 bytes per "
  "voxel, so Raystage is compared with the stock mapper (*vtk-gpu*). *error*: the mapper "
  "reported an error and drew nothing (the message is given).\n\n";

std::string SizeCell(double value, const char* format)
{
  return value >= 0 ? Format(format, value) : std::string("-");
}

void WriteSizesTable(std::ostream& out, const std::vector<SizeRow>& sizes)
{
  out << SizesIntro;
  out << "| dataset | voxels | type | mapper | host growth MiB | peak MiB | texture MiB | first "
         "image s | ms/frame | frames | RMSE (1/255) | RMSE vs | status |\n";
  out << "|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
  for (const SizeRow& r : sizes)
  {
    const std::string texture = SizeCell(r.TextureBytes / 1048576.0, "%.2f") +
      (r.TextureNote.empty() || r.TextureBytes < 0 ? "" : " (" + r.TextureNote + ")");
    out << "| " << r.Dataset << " | " << r.Voxels << " | " << r.Type << " | " << r.Mapper << " | "
        << SizeCell(r.GrowthMiB, "%.1f") << " | " << SizeCell(r.PeakMiB, "%.1f") << " | "
        << texture << " | " << SizeCell(r.FirstImageSeconds, "%.2f") << " | "
        << SizeCell(r.MsPerFrame, "%.1f") << " | "
        << (r.Frames > 0 ? std::to_string(r.Frames) : std::string("-")) << " | "
        << SizeCell(255.0 * r.RMSE, "%.3f") << " | "
        << (r.RMSEAgainst.empty() ? "-" : r.RMSEAgainst) << " | " << r.Status
        << (r.Message.empty() ? "" : ": " + r.Message) << " |\n";
  }
  out << "\nTransfer functions:\n\n";
  std::string last;
  for (const SizeRow& r : sizes)
  {
    if (r.Dataset != last && !r.TransferFunction.empty())
    {
      out << "- " << r.Dataset << ": " << r.TransferFunction << "\n";
      last = r.Dataset;
    }
  }
  out << "\n";
}

// A dataset's heading, its description and its table of rows.
void WriteDatasetTable(std::ostream& out, const DatasetSummary& s, const std::vector<Row>& rows)
{
  const std::string& name = s.Data.Name;
  out << "## " << name << "\n\n" << s.Data.Description << ". Transfer function: "
      << s.Data.TransferFunction << ". Empty 8^3 blocks under it: "
      << Format("%.1f", 100.0 * s.EmptyBlocks) << "%. Reference: "
      << Format("%g", s.ReferenceSamplesPerVoxel) << " samples per voxel, step halving changes "
      << "it by RMSE " << Format("%.2g", s.ReferenceConvergenceRMSE)
      << (s.ReferenceConverged ? " (converged, < 1e-4)" : " (**not converged**)") << ", "
      << Format("%.1f", s.ReferenceSeconds) << " s (`reference-" << name << ".exr`).\n\n";
  out << "| renderer | classification | ess | rate | ms/frame | frames | RMSE (1/255) | max abs "
         "(1/255) | PSNR (dB) | samples/pixel | full-ray est. | taken / in non-empty blocks |\n";
  out << "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows)
  {
    if (r.Dataset != name || r.ErrorTarget > 0)
    {
      continue;
    }
    out << "| " << r.Renderer << " | " << r.Classification << " | " << (r.Ess ? "on" : "off")
        << " | " << Format("%g", r.SamplingRate) << " | " << Format("%.1f", r.MsPerFrame) << " | "
        << r.Frames << " | " << Format("%.3f", 255.0 * r.RMSE) << " | "
        << Format("%.2f", 255.0 * r.MaxAbs) << " | " << Format("%.2f", r.PSNR) << " | "
        << Format("%.1f", r.SamplesPerPixel) << (r.SamplesMeasured ? "" : " (est.)") << " | "
        << Format("%.1f", r.FullRaySamplesPerPixel) << " | "
        << (r.TakenPerNonEmpty > 0 ? Format("%.3f", r.TakenPerNonEmpty) : std::string("-"))
        << " |\n";
  }
}

// The cell of a Raystage series at the rate of a stock row: the ms ratio, or "-".
std::string RatioCell(const std::vector<Row>& rows, const Row& stockRow, const std::string& label)
{
  std::string cell = " - |";
  for (const Row& r : rows)
  {
    if (r.Dataset == stockRow.Dataset && r.Renderer == "raystage" && RowLabel(r) == label &&
      r.SamplingRate == stockRow.SamplingRate)
    {
      cell = " " + Format("%.2f", r.MsPerFrame / stockRow.MsPerFrame) + " |";
    }
  }
  return cell;
}

// Raystage ms / stock ms at equal rate, per Raystage configuration.
void WriteRatioTable(std::ostream& out, const std::string& name, const std::vector<Row>& rows)
{
  const std::vector<std::string> labels = SeriesLabels(rows, name, true);
  out << "\nRaystage ms / stock ms at equal rate (below 1: Raystage is faster):\n\n| rate |";
  for (const std::string& l : labels)
  {
    out << " " << l << " |";
  }
  out << "\n|---:|";
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    out << "---:|";
  }
  out << "\n";
  for (const Row& stockRow : rows)
  {
    if (stockRow.Dataset != name || stockRow.Renderer != "vtk-gpu")
    {
      continue;
    }
    out << "| " << Format("%g", stockRow.SamplingRate) << " |";
    for (const std::string& l : labels)
    {
      out << RatioCell(rows, stockRow, l);
    }
    out << "\n";
  }
  out << "\n";
}

// The cheapest row of a dataset passing `keep` with RMSE <= rmse, or nullptr.
template <typename Keep>
const Row* CheapestAsAccurate(const std::vector<Row>& rows, const std::string& name, double rmse,
  Keep keep, bool bySamples)
{
  const Row* best = nullptr;
  for (const Row& r : rows)
  {
    if (r.Dataset == name && keep(r) && r.RMSE <= rmse &&
      (!best || (bySamples ? r.SamplesPerPixel < best->SamplesPerPixel : r.MsPerFrame < best->MsPerFrame)))
    {
      best = &r;
    }
  }
  return best;
}

bool IsFixedRaystage(const Row& r)
{
  return r.Renderer == "raystage" && !(r.ErrorTarget > 0);
}

// The error-target rows: honest or not, and the fixed rate of the same classification
// (skipping on) that is as accurate, by samples per pixel.
void WriteErrorTargetTable(std::ostream& out, const std::string& name, const std::vector<Row>& rows)
{
  out << "Error targets (ErrorTarget, skipping on; *fixed as accurate*: the Raystage fixed rate "
         "of that classification with skipping on and RMSE <= the targeted row's, fewest samples):"
         "\n\n| classification | target (1/255) | ms/frame | RMSE (1/255) | RMSE <= target | "
         "samples/pixel | fixed as accurate: rate, samples/pixel | samples saved |\n"
         "|---|---:|---:|---:|---|---:|---|---:|\n";
  for (const Row& r : rows)
  {
    if (r.Dataset != name || !(r.ErrorTarget > 0))
    {
      continue;
    }
    const Row* same = CheapestAsAccurate(rows, name, r.RMSE,
      [&r](const Row& f) { return IsFixedRaystage(f) && f.Ess && f.Classification == r.Classification; },
      true);
    out << "| " << r.Classification << " | " << Format("%g", r.ErrorTarget) << " | "
        << Format("%.1f", r.MsPerFrame) << " | " << Format("%.3f", 255.0 * r.RMSE) << " | "
        << (255.0 * r.RMSE <= r.ErrorTarget ? "yes" : "**no**") << " | "
        << Format("%.1f", r.SamplesPerPixel) << " | "
        << (same ? Format("%g", same->SamplingRate) + ", " + Format("%.1f", same->SamplesPerPixel)
                 : std::string("none"))
        << " | "
        << (same ? Format("%.2fx", same->SamplesPerPixel / r.SamplesPerPixel) : std::string("-"))
        << " |\n";
  }
  out << "\n";
}

// Per stock row: Raystage's cheapest time at stock's RMSE, error-targeted and at a fixed rate.
void WriteStockRMSETable(std::ostream& out, const std::string& name, const std::vector<Row>& rows)
{
  out << "Raystage's ms at stock's RMSE (the fastest Raystage row at least as accurate as each "
         "stock row; ratio below 1: Raystage is faster):\n\n| stock rate | stock RMSE (1/255) "
         "| stock ms | error-targeted: row, ms | ratio | fixed rate: row, ms | ratio |\n"
         "|---:|---:|---:|---|---:|---|---:|\n";
  for (const Row& s : rows)
  {
    if (s.Dataset != name || s.Renderer != "vtk-gpu")
    {
      continue;
    }
    const Row* targeted = CheapestAsAccurate(rows, name, s.RMSE,
      [](const Row& r) { return r.Renderer == "raystage" && r.ErrorTarget > 0; }, false);
    const Row* fixed = CheapestAsAccurate(rows, name, s.RMSE, IsFixedRaystage, false);
    out << "| " << Format("%g", s.SamplingRate) << " | " << Format("%.3f", 255.0 * s.RMSE) << " | "
        << Format("%.1f", s.MsPerFrame) << " | "
        << (targeted ? targeted->Classification + " target " + Format("%g", targeted->ErrorTarget) +
                + ", " + Format("%.1f", targeted->MsPerFrame) + " | " +
                Format("%.2f", targeted->MsPerFrame / s.MsPerFrame)
                     : std::string("none | -"))
        << " | "
        << (fixed ? RowLabel(*fixed) + " rate " + Format("%g", fixed->SamplingRate) + ", " +
                Format("%.1f", fixed->MsPerFrame) + " | " + Format("%.2f", fixed->MsPerFrame / s.MsPerFrame)
                  : std::string("none | -"))
        << " |\n";
  }
  out << "\n";
}

// One dataset's chart: a line per series with a mark per rate; the tables are kept in `tables`.
void AddDatasetPlots(vtkChartXY* chart, const std::string& name, const std::vector<Row>& rows,
  std::vector<vtkSmartPointer<vtkTable>>& tables)
{
  const unsigned char colors[][3] = { { 31, 119, 180 }, { 255, 127, 14 }, { 44, 160, 44 },
    { 214, 39, 40 }, { 148, 103, 189 }, { 140, 86, 75 }, { 227, 119, 194 }, { 127, 127, 127 } };
  const std::vector<std::string> labels = SeriesLabels(rows, name, false);
  for (std::size_t l = 0; l < labels.size(); ++l)
  {
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkFloatArray> ms, rmse;
    ms->SetName("ms per frame");
    rmse->SetName(labels[l].c_str());
    for (const Row& r : rows)
    {
      if (r.Dataset == name && RowLabel(r) == labels[l] && r.RMSE > 0 && r.MsPerFrame > 0)
      {
        ms->InsertNextValue(static_cast<float>(r.MsPerFrame));
        rmse->InsertNextValue(static_cast<float>(r.RMSE));
      }
    }
    table->AddColumn(ms);
    table->AddColumn(rmse);
    tables.push_back(table);
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    const unsigned char* c = colors[l % 8]; // the error-target series are the 7th and 8th
    line->SetColor(c[0], c[1], c[2], 255);
    line->SetWidth(2.0f);
    if (auto* points = vtkPlotPoints::SafeDownCast(line))
    {
      points->SetMarkerStyle(vtkPlotPoints::CIRCLE); // one mark per sampling rate
      points->SetMarkerSize(6.0f);
    }
  }
}

// A log-log chart of RMSE against ms per frame, titled by the dataset.
// A CSV file: the header line, then a line per row (writeRow writes it with its newline).
template <typename RowType, typename WriteRow>
bool WriteCsvFile(const std::string& path, const char* header, const std::vector<RowType>& rows,
  WriteRow writeRow)
{
  std::ofstream out(path);
  out << header;
  for (const RowType& r : rows)
  {
    writeRow(out, r);
  }
  return static_cast<bool>(out);
}

void SetUpChart(vtkChartXY* chart, const std::string& name)
{
  chart->SetTitle(name);
  chart->SetShowLegend(true);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("ms per frame");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("RMSE vs reference");
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
}
} // namespace

bool WriteJson(const std::string& path, const std::vector<Row>& rows)
{
  std::ofstream out(path);
  out << "[\n";
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    const Row& r = rows[i];
    out << "  {\"renderer\": \"" << r.Renderer << "\", \"dataset\": \"" << r.Dataset
        << "\", \"width\": " << r.Width << ", \"height\": " << r.Height
        << ", \"sampling_rate\": " << JsonNumber(r.SamplingRate)
        << ", \"error_target\": " << JsonNumber(r.ErrorTarget) << ", \"classification\": \""
        << r.Classification << "\", \"ess\": " << (r.Ess ? "true" : "false")
        << ", \"ms_per_frame\": " << JsonNumber(r.MsPerFrame) << ", \"rmse\": "
        << JsonNumber(r.RMSE) << ", \"max_abs\": " << JsonNumber(r.MaxAbs)
        << ", \"psnr\": " << JsonNumber(r.PSNR) << ", \"samples_per_pixel\": "
        << JsonNumber(r.SamplesPerPixel) << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
  }
  out << "]\n";
  return static_cast<bool>(out);
}

bool WriteCsv(const std::string& path, const std::vector<Row>& rows)
{
  const char* header = "renderer,dataset,width,height,sampling_rate,error_target,classification,ess,"
                       "ms_per_frame,rmse,max_abs,psnr,samples_per_pixel\n";
  return WriteCsvFile(path, header, rows, [](std::ostream& out, const Row& r) {
    out << r.Renderer << "," << r.Dataset << "," << r.Width << "," << r.Height << ","
        << JsonNumber(r.SamplingRate) << "," << JsonNumber(r.ErrorTarget) << ","
        << r.Classification << ","
        << (r.Ess ? "true" : "false") << "," << JsonNumber(r.MsPerFrame) << ","
        << JsonNumber(r.RMSE) << "," << JsonNumber(r.MaxAbs) << "," << JsonNumber(r.PSNR) << ","
        << JsonNumber(r.SamplesPerPixel) << "\n";
  });
}

bool WriteMarkdown(const std::string& path, const std::vector<Row>& rows,
  const std::vector<DatasetSummary>& summaries, const std::vector<SizeRow>& sizes,
  const Options& options, double seconds)
{
  std::ofstream out(path);
  out << "# raystage-bench results\n\n";
  out << options.Width << "x" << options.Height << " pixels"
      << (options.Quick ? ", --quick" : "") << "; total " << Format("%.0f", seconds)
      << (summaries.empty() ? " s.\n\n" : MarkdownIntro);
  if (!summaries.empty())
  {
    out << "Raystage's rows: jittering " << (RaystageJittering(options) ? "on" : "off")
        << (options.Jittering < 0 ? " (the mapper's default)" : " (--jittering)") << ".\n\n";
  }
  if (!options.TransferFunctionFile.empty())
  {
    out << "Transfer function of every dataset: `--tf " << options.TransferFunctionFile
        << "` (a ParaView preset; each dataset says how it was mapped to its data).\n\n";
  }
  for (const DatasetSummary& s : summaries)
  {
    WriteDatasetTable(out, s, rows);
    WriteRatioTable(out, s.Data.Name, rows);
    if (!options.ErrorTargets.empty())
    {
      WriteErrorTargetTable(out, s.Data.Name, rows);
      WriteStockRMSETable(out, s.Data.Name, rows);
    }
  }
  if (!sizes.empty())
  {
    WriteSizesTable(out, sizes);
  }
  return static_cast<bool>(out);
}

bool WriteSizesCsv(const std::string& path, const std::vector<SizeRow>& sizes)
{
  const char* header = "dataset,voxels,type,mapper,status,host_growth_mib,peak_mib,texture_mib,"
                       "texture_note,first_image_s,ms_per_frame,frames,rmse,rmse_against,message\n";
  return WriteCsvFile(path, header, sizes, [](std::ostream& out, const SizeRow& r) {
    std::string message = r.Message;
    std::replace(message.begin(), message.end(), '"', '\'');
    out << r.Dataset << "," << r.Voxels << "," << r.Type << "," << r.Mapper << "," << r.Status
        << "," << JsonNumber(r.GrowthMiB) << "," << JsonNumber(r.PeakMiB) << ","
        << JsonNumber(r.TextureBytes >= 0 ? r.TextureBytes / 1048576.0 : -1.0) << ","
        << r.TextureNote << "," << JsonNumber(r.FirstImageSeconds) << ","
        << JsonNumber(r.MsPerFrame) << "," << r.Frames << "," << JsonNumber(r.RMSE) << ","
        << r.RMSEAgainst << ",\"" << message << "\"\n";
  });
}

bool WritePlot(const std::string& path, const std::vector<Row>& rows,
  const std::vector<DatasetSummary>& summaries)
{
  if (summaries.empty())
  {
    return false;
  }
  const int count = static_cast<int>(summaries.size());
  const int columns = count > 1 ? 2 : 1;
  const int rowsOfCharts = (count + columns - 1) / columns;
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(560 * columns, 420 * rowsOfCharts);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkChartMatrix> matrix;
  matrix->SetSize(vtkVector2i(columns, rowsOfCharts));
  matrix->SetGutter(vtkVector2f(70.0f, 70.0f));
  matrix->SetBorders(70, 60, 20, 40);
  view->GetScene()->AddItem(matrix);
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (int d = 0; d < count; ++d)
  {
    // Top-left first: the matrix counts rows from the bottom.
    auto* chart = vtkChartXY::SafeDownCast(
      matrix->GetChart(vtkVector2i(d % columns, rowsOfCharts - 1 - d / columns)));
    if (chart)
    {
      SetUpChart(chart, summaries[d].Data.Name);
      AddDatasetPlots(chart, summaries[d].Data.Name, rows, tables);
    }
  }
  raystage_toolkit::WritePNG(raystage_toolkit::Capture(view->GetRenderWindow()), path);
  return vtksys::SystemTools::FileExists(path);
}
} // namespace raystage_bench
