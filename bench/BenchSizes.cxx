#include "BenchSizes.h"

#include "BenchDatasets.h"

#include "ExrImageIO.h"
#include "ImageMetrics.h"

#include "vtkDataArray.h"
#include "vtkType.h"
#include "vtksys/Process.h"
#include "vtksys/SystemTools.hxx"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace raystage_bench
{
namespace
{
const char* const LineMark = "@@size-row ";
const double ChildTimeoutSeconds = 1800.0;

std::string Number(double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.9g", value);
  return buffer;
}

// The running executable, for the children.
std::string SelfExecutable()
{
  const std::string self = vtksys::SystemTools::GetRealPath("/proc/self/exe");
  return self.empty() ? std::string("raystage-bench") : self;
}

// The child's command line: the hidden option, the image size, --tf.
std::vector<std::string> ChildCommand(
  const SizeDatasetInfo& info, const std::string& mapper, const std::string& image,
  const Options& options)
{
  std::vector<std::string> command = { SelfExecutable(), "--size-row", info.Name, mapper, image,
    "--size", std::to_string(options.Width), std::to_string(options.Height) };
  if (!options.TransferFunctionFile.empty())
  {
    command.push_back("--tf");
    command.push_back(options.TransferFunctionFile);
  }
  return command;
}

// What a child has printed so far.
struct ChildOutput
{
  std::string Out, Err; // incomplete last lines
  bool Parsed = false;  // a result line was read
  std::string LastError; // the last error or assertion line of its stderr
};

// Prints the complete lines of `pending` (stdout to stdout, stderr to stderr) but result lines,
// which go into `row`; keeps the last error line.
void ForwardLines(std::string& pending, bool isErr, SizeRow& row, ChildOutput& output)
{
  std::size_t end;
  while ((end = pending.find('\n')) != std::string::npos)
  {
    const std::string line = pending.substr(0, end);
    pending.erase(0, end + 1);
    if (!isErr && ParseSizeRowLine(line, row))
    {
      output.Parsed = true;
      continue;
    }
    std::fprintf(isErr ? stderr : stdout, "  %s\n", line.c_str());
    std::fflush(isErr ? stderr : stdout);
    if (isErr &&
      (line.find("ERR|") != std::string::npos || line.find("ERROR") != std::string::npos ||
        line.find("Assertion") != std::string::npos))
    {
      output.LastError = line.substr(0, 300);
    }
  }
}

// Reads the child's pipes until it ends.
void ReadChild(vtksysProcess* process, SizeRow& row, ChildOutput& output)
{
  char* data = nullptr;
  int length = 0;
  int pipe;
  while ((pipe = vtksysProcess_WaitForData(process, &data, &length, nullptr)) != 0)
  {
    const bool isErr = pipe == vtksysProcess_Pipe_STDERR;
    std::string& pending = isErr ? output.Err : output.Out;
    pending.append(data, length);
    ForwardLines(pending, isErr, row, output);
  }
}

// Why a child that printed no result line ended.
std::string NoResultReason(vtksysProcess* process)
{
  switch (vtksysProcess_GetState(process))
  {
    case vtksysProcess_State_Exception:
      return vtksysProcess_GetExceptionString(process);
    case vtksysProcess_State_Expired:
      return "timeout after " + Number(ChildTimeoutSeconds) + " s";
    case vtksysProcess_State_Error:
      return std::string("could not run: ") + vtksysProcess_GetErrorString(process);
    default:
      return "exited " + std::to_string(vtksysProcess_GetExitValue(process)) +
        " without a result";
  }
}

// One (dataset, mapper) row measured by a fresh child process.
SizeRow RunChild(const SizeDatasetInfo& info, const std::string& mapper, const Options& options)
{
  SizeRow row;
  row.Dataset = info.Name;
  row.Mapper = mapper;
  row.Image = options.Out + "/size-" + info.Name + "-" + mapper + ".exr";
  vtksys::SystemTools::RemoveFile(row.Image);
  const std::vector<std::string> command = ChildCommand(info, mapper, row.Image, options);
  std::vector<const char*> argv;
  for (const std::string& arg : command)
  {
    argv.push_back(arg.c_str());
  }
  argv.push_back(nullptr);
  vtksysProcess* process = vtksysProcess_New();
  vtksysProcess_SetCommand(process, argv.data());
  vtksysProcess_SetTimeout(process, ChildTimeoutSeconds);
  vtksysProcess_Execute(process);
  ChildOutput output;
  ReadChild(process, row, output);
  vtksysProcess_WaitForExit(process, nullptr);
  if (!output.Parsed)
  {
    row.Status = "crashed";
    row.Message = NoResultReason(process) +
      (output.LastError.empty() ? "" : " (last error: " + output.LastError + ")");
  }
  vtksysProcess_Delete(process);
  row.Voxels = static_cast<long long>(info.Dimensions[0]) * info.Dimensions[1] * info.Dimensions[2];
  row.Type = vtkImageScalarTypeNameMacro(info.ScalarType);
  return row;
}

// The RMSE of `row`'s image against `base`'s, when both rendered.
void Compare(SizeRow& row, const SizeRow& base)
{
  raystage::FloatImage image, expected;
  std::string error;
  if (row.Status != "ok" || !raystage::ReadExr(row.Image, image, &error) ||
    !raystage::ReadExr(base.Image, expected, &error))
  {
    return;
  }
  const raystage::ImageComparison cmp = raystage::CompareImages(image, expected);
  if (cmp.Valid)
  {
    row.RMSE = cmp.RMSE;
    row.RMSEAgainst = base.Mapper;
  }
}

// Against the reference where it rendered, else Raystage against the stock mapper.
void CompareDataset(std::vector<SizeRow>& rows)
{
  const SizeRow* reference = nullptr;
  const SizeRow* stock = nullptr;
  for (const SizeRow& r : rows)
  {
    reference = r.Mapper == "reference" && r.Status == "ok" ? &r : reference;
    stock = r.Mapper == "vtk-gpu" && r.Status == "ok" ? &r : stock;
  }
  for (SizeRow& r : rows)
  {
    if (reference && &r != reference)
    {
      Compare(r, *reference);
    }
    else if (!reference && stock && r.Mapper == "raystage")
    {
      Compare(r, *stock);
    }
  }
}

void PrintRow(const SizeRow& r)
{
  std::printf("[%s] %-9s %-9s growth %8.1f MiB  peak %8.1f MiB  texture %8.1f MiB (%s)  first "
              "image %6.2f s  %9.1f ms/frame (%d)  RMSE %s/255%s%s\n",
    r.Dataset.c_str(), r.Mapper.c_str(), r.Status.c_str(), r.GrowthMiB, r.PeakMiB,
    r.TextureBytes / 1048576.0, r.TextureNote.c_str(), r.FirstImageSeconds, r.MsPerFrame,
    r.Frames, r.RMSE >= 0 ? Number(255.0 * r.RMSE).c_str() : "-",
    r.RMSEAgainst.empty() ? "" : (" vs " + r.RMSEAgainst).c_str(),
    r.Message.empty() ? "" : ("  " + r.Message).c_str());
  std::fflush(stdout);
}
} // namespace

namespace
{
// One key=value field of a result line into the row (unknown keys are ignored).
void SetField(SizeRow& row, const std::string& key, const std::string& value)
{
  const double number = std::atof(value.c_str());
  if (key == "status")
  {
    row.Status = value;
  }
  else if (key == "frames")
  {
    row.Frames = static_cast<int>(number);
  }
  else
  {
    double* target = key == "growth" ? &row.GrowthMiB
      : key == "peak"                ? &row.PeakMiB
      : key == "texture"             ? &row.TextureBytes
      : key == "first"               ? &row.FirstImageSeconds
      : key == "ms"                  ? &row.MsPerFrame
                                     : nullptr;
    if (target)
    {
      *target = number;
    }
  }
}
} // namespace

std::string SizeRowLine(const SizeRow& row)
{
  std::ostringstream s;
  s << LineMark << "status=" << row.Status << " growth=" << Number(row.GrowthMiB)
    << " peak=" << Number(row.PeakMiB) << " texture=" << Number(row.TextureBytes)
    << " first=" << Number(row.FirstImageSeconds) << " ms=" << Number(row.MsPerFrame)
    << " frames=" << row.Frames << " | " << row.TextureNote << " | " << row.TransferFunction
    << " | " << row.Message;
  return s.str();
}

bool ParseSizeRowLine(const std::string& line, SizeRow& row)
{
  if (line.compare(0, std::string(LineMark).size(), LineMark) != 0)
  {
    return false;
  }
  const std::size_t bar1 = line.find(" | ");
  const std::size_t bar2 = bar1 == std::string::npos ? bar1 : line.find(" | ", bar1 + 3);
  const std::size_t bar3 = bar2 == std::string::npos ? bar2 : line.find(" | ", bar2 + 3);
  if (bar3 == std::string::npos)
  {
    return false;
  }
  std::istringstream fields(line.substr(0, bar1));
  std::string field;
  while (fields >> field)
  {
    const std::size_t eq = field.find('=');
    const std::string key = field.substr(0, eq), value = field.substr(eq + 1);
    SetField(row, key, value);
  }
  row.TextureNote = line.substr(bar1 + 3, bar2 - bar1 - 3);
  row.TransferFunction = line.substr(bar2 + 3, bar3 - bar2 - 3);
  row.Message = line.substr(bar3 + 3);
  return true;
}

bool BenchSizes(
  const std::vector<std::string>& names, const Options& options, std::vector<SizeRow>& rows)
{
  bool ok = true;
  for (const std::string& name : names)
  {
    SizeDatasetInfo info;
    if (!FindSizeDataset(name, info))
    {
      std::printf("[%s] not a size dataset\n", name.c_str());
      ok = false;
      continue;
    }
    const long long voxels =
      static_cast<long long>(info.Dimensions[0]) * info.Dimensions[1] * info.Dimensions[2];
    std::vector<SizeRow> dataset;
    for (const char* mapper : { "reference", "raystage", "vtk-gpu" })
    {
      if (std::string(mapper) == "reference" && voxels > ReferenceVoxelLimit)
      {
        std::printf("[%s] no CPU reference above %lld voxels: RMSE of Raystage against the "
                    "stock mapper\n", name.c_str(), ReferenceVoxelLimit);
        continue;
      }
      std::printf("[%s] %s in a child process ...\n", name.c_str(), mapper);
      std::fflush(stdout);
      dataset.push_back(RunChild(info, mapper, options));
      // The stock mapper crashing (it asserts on an axis past the texture limit) is its result.
      ok = (dataset.back().Status != "crashed" || dataset.back().Mapper == "vtk-gpu") && ok;
    }
    CompareDataset(dataset);
    for (const SizeRow& r : dataset)
    {
      PrintRow(r);
    }
    rows.insert(rows.end(), dataset.begin(), dataset.end());
  }
  return ok;
}
} // namespace raystage_bench
