#include "BenchDatasets.h"

#include "RaystageProperties.h"
#include "RaystageVolumes.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtksys/SystemTools.hxx"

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
  Dataset d;
  d.Name = name;
  d.Description = description;
  d.Image = image;
  d.Property = property;
  d.TransferFunction = transferFunction;
  return d;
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
} // namespace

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
  if (it == makers.end())
  {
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
