#include "BenchOptions.h"

#include <cstdlib>
#include <cstring>
#include <sstream>

namespace raystage_bench
{
const char* const Usage =
  "usage: raystage-bench [--data FILE...] [--datasets NAME,...] [--out DIR] [--size W H] "
  "[--quick] [--rates R,...] [--sizes] [--tf FILE] [--jittering on|off]\n"
  "       [--error-targets T,...]\n"
  "  --data FILE...     volumes readable by VTK (.vti, .vtk structured points, .mhd/.mha)\n"
  "  --datasets LIST    generated volumes, comma separated: ml41 ml64 ml128 ml256 sparse128\n"
  "                     sparse256 wavelet128 wavelet256 (default: ml41,ml256,sparse256,\n"
  "                     wavelet256; with --quick: ml41,ml128,sparse128,wavelet128)\n"
  "  --out DIR          output folder (default bench-output)\n"
  "  --size W H         image size (default 512 512)\n"
  "  --quick            rates 0.5 1 2 4, smaller volumes, 5 timed frames: a few minutes\n"
  "  --rates LIST       sampling rates (samples per voxel), comma separated, instead of\n"
  "                     0.25 0.5 1 2 4 8 (or --quick's)\n"
  "  --error-targets LIST  also Raystage with ErrorTarget (1/255) at each, comma separated\n"
  "                     (e.g. 4,2,1,0.5,0.25): TF1D and PreIntegrated, skipping on\n"
  "  --sizes            also the size rows (dataset group \"sizes\": sparse512u8,\n"
  "                     sparse1024u8, ml1024u16, long2100u8; sparse64u8 is a small one):\n"
  "                     memory, texture bytes, time to first image, ms/frame and RMSE of\n"
  "                     Raystage and the stock mapper, each in a fresh child process\n"
  "  --tf FILE          a ParaView preset JSON (colour map and opacity) for every dataset\n"
  "                     instead of the bench's transfer functions\n"
  "  --jittering on|off Raystage's jittering in the sweeps (default: the mapper's default,\n"
  "                     on); the stock mapper is never jittered (VTK's default)\n";

namespace
{
// The names of a comma-separated list, empty ones left out.
void AppendList(const char* text, std::vector<std::string>& names)
{
  std::stringstream list(text);
  std::string name;
  while (std::getline(list, name, ','))
  {
    if (!name.empty())
    {
      names.push_back(name);
    }
  }
}

// Positive finite rates of a comma-separated list; false when one is not.
bool AppendRates(const char* text, std::vector<double>& rates)
{
  std::vector<std::string> names;
  AppendList(text, names);
  for (const std::string& name : names)
  {
    char* end = nullptr;
    const double rate = std::strtod(name.c_str(), &end);
    if (*end != '\0' || !(rate > 0.0) || !(rate <= 1024.0))
    {
      return false;
    }
    rates.push_back(rate);
  }
  return !rates.empty();
}
} // namespace

namespace
{
// An option that takes values (argv[i] is `arg`; i moves past its values). False when `arg`
// is not one or its values are missing.
bool ParseValueOption(const std::string& arg, int argc, char* argv[], int& i, Options& options)
{
  if (arg == "--data")
  {
    while (i + 1 < argc && std::strncmp(argv[i + 1], "--", 2) != 0)
    {
      options.DataFiles.emplace_back(argv[++i]);
    }
    return !options.DataFiles.empty();
  }
  const int values = arg == "--size" ? 2 : arg == "--size-row" ? 3 : 1;
  if (i + values >= argc)
  {
    return false;
  }
  if (arg == "--datasets")
  {
    AppendList(argv[++i], options.Datasets);
  }
  else if (arg == "--rates")
  {
    return AppendRates(argv[++i], options.Rates);
  }
  else if (arg == "--error-targets")
  {
    return AppendRates(argv[++i], options.ErrorTargets);
  }
  else if (arg == "--out")
  {
    options.Out = argv[++i];
  }
  else if (arg == "--tf")
  {
    options.TransferFunctionFile = argv[++i];
  }
  else if (arg == "--jittering")
  {
    const std::string value = argv[++i];
    options.Jittering = value == "on" ? 1 : value == "off" ? 0 : -2;
    return options.Jittering >= 0;
  }
  else if (arg == "--size")
  {
    options.Width = std::atoi(argv[++i]);
    options.Height = std::atoi(argv[++i]);
    options.SizeGiven = true;
  }
  else if (arg == "--size-row")
  {
    options.ChildDataset = argv[++i];
    options.ChildMapper = argv[++i];
    options.ChildImage = argv[++i];
  }
  else
  {
    return false;
  }
  return true;
}
} // namespace

bool ParseOptions(int argc, char* argv[], Options& options)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--quick")
    {
      options.Quick = true;
    }
    else if (arg == "--sizes")
    {
      options.Sizes = true;
    }
    else if (!ParseValueOption(arg, argc, argv, i, options))
    {
      return false;
    }
  }
  return options.Width >= 16 && options.Height >= 16 && options.Width <= 8192 &&
    options.Height <= 8192;
}

std::vector<double> SamplingRates(const Options& options)
{
  if (!options.Rates.empty())
  {
    return options.Rates;
  }
  return options.Quick ? std::vector<double>{ 0.5, 1.0, 2.0, 4.0 }
                       : std::vector<double>{ 0.25, 0.5, 1.0, 2.0, 4.0, 8.0 };
}

std::vector<std::string> GeneratedDatasetNames(const Options& options)
{
  if (!options.Datasets.empty() || !options.DataFiles.empty() || options.Sizes)
  {
    return options.Datasets;
  }
  return options.Quick ? std::vector<std::string>{ "ml41", "ml128", "sparse128", "wavelet128" }
                       : std::vector<std::string>{ "ml41", "ml256", "sparse256", "wavelet256" };
}
} // namespace raystage_bench
