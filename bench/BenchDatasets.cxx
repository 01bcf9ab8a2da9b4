#include "BenchDatasets.h"

#include "RaystagePreset.h"
#include "RaystageProperties.h"
#include "RaystageVolumes.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <functional>
#include <map>
#include <sstream>

namespace raystage_bench
{
namespace
{
namespace toolkit = raystage_toolkit;

// A generated dataset: name, sentences for the Markdown, volume and property.
Dataset MakeDataset(const std::string& name, const std::string& description,
  vtkSmartPointer<vtkImageData> image, vtkSmartPointer<vtkVolumeProperty> property,
  const std::string& transferFunction)
{
  return Dataset{ name, description, image, property, transferFunction };
}

Dataset MakeMarschnerLobbDataset(int n)
{
  const std::string size = std::to_string(n);
  return MakeDataset("ml" + size,
    "Marschner-Lobb (fM = 6, alpha = 0.25) on [-1,1]^3, " + size + "^3 float",
    toolkit::MakeMarschnerLobb(n), toolkit::MakeProperty(0.0, 1.0, 0.1),
    "the tests' MakeProperty(0, 1): blue-green-yellow-red, opacity 0 below 0.3 rising to 0.9 at "
    "1, unit distance 0.1");
}

// Blobs and a thin shell in an otherwise empty box: most 8^3 blocks are empty.
Dataset MakeSparseDataset(int n)
{
  const std::string size = std::to_string(n);
  Dataset d = MakeDataset("sparse" + size,
    "generated sparse volume, " + size +
      "^3 float: 7 Gaussian blobs and a thin spherical shell, empty elsewhere",
    toolkit::MakeSparseVolume(n), toolkit::MakeSparseProperty(n),
    "opacity 0 below 0.1, 0.12 at the shell's peak (0.45), 0.7 at 1; blue shell, orange blobs; "
    "unit distance 2 voxels");
  d.Azimuth = 25.0;
  d.Elevation = 15.0;
  return d;
}

Dataset MakeWaveletDataset(int n)
{
  const std::string size = std::to_string(n);
  auto image = toolkit::MakeWaveletVolume(n);
  std::string transferFunction;
  auto property = toolkit::MakeParaViewLikeProperty(image, &transferFunction);
  return MakeDataset("wavelet" + size,
    "ParaView's Wavelet (vtkRTAnalyticSource, default parameters) at " + size + "^3 float: dense",
    image, property, transferFunction);
}
const SizeDatasetInfo SizeDatasets[] = { { "sparse512u8", { 512, 512, 512 }, VTK_UNSIGNED_CHAR },
  { "sparse1024u8", { 1024, 1024, 1024 }, VTK_UNSIGNED_CHAR },
  { "ml1024u16", { 1024, 1024, 1024 }, VTK_UNSIGNED_SHORT },
  { "long2100u8", { 2100, 96, 96 }, VTK_UNSIGNED_CHAR },
  { "sparse64u8", { 64, 64, 64 }, VTK_UNSIGNED_CHAR } };

std::string DimensionsText(const int dims[3])
{
  return std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]);
}

// A size dataset: the sparse volume scaled to unsigned char, or Marschner-Lobb as unsigned short.
Dataset MakeSizeDataset(const SizeDatasetInfo& info)
{
  const int* dims = info.Dimensions;
  if (info.ScalarType == VTK_UNSIGNED_SHORT)
  {
    return MakeDataset(info.Name,
      "Marschner-Lobb (fM = 6, alpha = 0.25) on [-1,1]^3, " + DimensionsText(dims) +
        " unsigned short (value x 65535): dense",
      toolkit::MakeMarschnerLobb(dims[0], VTK_UNSIGNED_SHORT, 65535.0),
      toolkit::MakeProperty(0.0, 65535.0, 0.1),
      "the tests' MakeProperty over [0, 65535], unit distance 0.1");
  }
  const int shortest = std::min(dims[0], std::min(dims[1], dims[2]));
  Dataset d = MakeDataset(info.Name,
    "generated sparse volume, " + DimensionsText(dims) +
      " unsigned char (value x 255): 7 Gaussian blobs and a thin shell, empty elsewhere",
    toolkit::MakeSparseBox(dims, VTK_UNSIGNED_CHAR, 255.0),
    toolkit::MakeSparseProperty(shortest, 255.0),
    "the sparse volume's, over [0, 255]; unit distance 2 voxels of a " +
      std::to_string(shortest) + "^3 volume");
  d.Azimuth = 25.0;
  d.Elevation = 15.0;
  return d;
}
} // namespace

bool FindSizeDataset(const std::string& name, SizeDatasetInfo& info)
{
  for (const SizeDatasetInfo& candidate : SizeDatasets)
  {
    if (candidate.Name == name)
    {
      info = candidate;
      return true;
    }
  }
  return false;
}

std::vector<std::string> SizeGroupNames()
{
  return { "sparse512u8", "sparse1024u8", "ml1024u16", "long2100u8" };
}

bool ApplyPresetFile(const std::string& path, Dataset& d, std::string& error)
{
  toolkit::ParaViewPreset preset;
  if (!toolkit::ReadParaViewPreset(path, preset, error))
  {
    return false;
  }
  d.Property = toolkit::MakePresetProperty(
    preset, d.Image, d.Property->GetScalarOpacityUnitDistance(), &d.TransferFunction);
  return true;
}

bool MakeBenchDataset(
  const std::string& name, const std::string& presetFile, Dataset& d, std::string& error)
{
  if (!MakeGeneratedDataset(name, d))
  {
    error = "unknown dataset " + name;
    return false;
  }
  return presetFile.empty() || ApplyPresetFile(presetFile, d, error);
}

bool MakeGeneratedDataset(const std::string& name, Dataset& d)
{
  const std::map<std::string, std::function<Dataset()>> makers = {
    { "ml41", [] { return MakeMarschnerLobbDataset(41); } },
    { "ml64", [] { return MakeMarschnerLobbDataset(64); } },
    { "ml128", [] { return MakeMarschnerLobbDataset(128); } },
    { "ml256", [] { return MakeMarschnerLobbDataset(256); } },
    { "sparse128", [] { return MakeSparseDataset(128); } },
    { "sparse256", [] { return MakeSparseDataset(256); } },
    { "wavelet128", [] { return MakeWaveletDataset(128); } },
    { "wavelet256", [] { return MakeWaveletDataset(256); } },
  };
  auto it = makers.find(name);
  SizeDatasetInfo info;
  if (it == makers.end())
  {
    if (FindSizeDataset(name, info))
    {
      d = MakeSizeDataset(info);
      return true;
    }
    return false;
  }
  d = it->second();
  return true;
}

bool ReadDataset(const std::string& path, Dataset& d, std::string& error)
{
  d.Image = toolkit::ReadVolume(path, &error);
  if (!d.Image)
  {
    return false;
  }
  d.Name = vtksys::SystemTools::GetFilenameWithoutLastExtension(path);
  int dims[3];
  d.Image->GetDimensions(dims);
  const double* spacing = d.Image->GetSpacing();
  std::ostringstream s;
  s << vtksys::SystemTools::GetFilenameName(path) << ": " << dims[0] << "x" << dims[1] << "x"
    << dims[2] << " " << d.Image->GetPointData()->GetScalars()->GetDataTypeAsString()
    << ", spacing " << spacing[0] << " " << spacing[1] << " " << spacing[2];
  d.Description = s.str();
  d.Property = toolkit::MakeParaViewLikeProperty(d.Image, &d.TransferFunction);
  return true;
}
} // namespace raystage_bench
