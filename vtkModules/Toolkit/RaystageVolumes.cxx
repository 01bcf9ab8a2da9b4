#include "RaystageVolumes.h"

#include "AnalyticVolumes.h" // RaystageCore

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataSetReader.h"
#include "vtkImageData.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSMPTools.h"
#include "vtkXMLImageDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>

namespace raystage_toolkit
{
namespace
{
using SystemTools = vtksys::SystemTools;

// One Gaussian blob of the sparse volume, in units of the grid (0-1) and of n / 256.
struct Blob
{
  double X, Y, Z, Sigma, Peak;
};
const Blob SparseBlobs[] = { { 0.30, 0.30, 0.30, 9, 1.0 }, { 0.70, 0.35, 0.60, 7, 0.9 },
  { 0.50, 0.50, 0.50, 11, 1.0 }, { 0.25, 0.72, 0.55, 6, 0.8 }, { 0.62, 0.68, 0.28, 8, 1.0 },
  { 0.82, 0.80, 0.80, 6, 0.9 }, { 0.15, 0.20, 0.85, 7, 1.0 } };

// The sparse volume's value at point (i, j, k) of an n^3 grid.
double SparseValue(int n, int i, int j, int k)
{
  const double s = n / 256.0; // the shapes scale with the grid
  double v = 0.0;
  for (const Blob& b : SparseBlobs)
  {
    const double dx = i - b.X * (n - 1), dy = j - b.Y * (n - 1), dz = k - b.Z * (n - 1);
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double sigma = b.Sigma * s;
    if (r2 < 25.0 * sigma * sigma)
    {
      v = std::max(v, b.Peak * std::exp(-0.5 * r2 / (sigma * sigma)));
    }
  }
  const double c = 0.5 * (n - 1), shellRadius = 0.36 * n, shellSigma = 1.5 * s;
  const double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c));
  const double shell = (r - shellRadius) / shellSigma;
  if (std::abs(shell) < 5.0)
  {
    v = std::max(v, 0.45 * std::exp(-0.5 * shell * shell));
  }
  return v;
}

// The sparse volume's value at point (i, j, k) of a box of `dims` points (MakeSparseBox).
double SparseBoxValue(const int dims[3], int i, int j, int k)
{
  const int shortest = std::min(dims[0], std::min(dims[1], dims[2]));
  const double s = shortest / 256.0;
  const double p[3] = { static_cast<double>(i), static_cast<double>(j), static_cast<double>(k) };
  double v = 0.0;
  for (const Blob& b : SparseBlobs)
  {
    const double dx = p[0] - b.X * (dims[0] - 1), dy = p[1] - b.Y * (dims[1] - 1),
                 dz = p[2] - b.Z * (dims[2] - 1);
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double sigma = b.Sigma * s;
    if (r2 < 25.0 * sigma * sigma)
    {
      v = std::max(v, b.Peak * std::exp(-0.5 * r2 / (sigma * sigma)));
    }
  }
  double r2 = 0.0; // squared radius in units of the ellipsoid's semi-axes
  for (int a = 0; a < 3; ++a)
  {
    const double d = (p[a] - 0.5 * (dims[a] - 1)) / (0.36 * dims[a]);
    r2 += d * d;
  }
  const double shell = (std::sqrt(r2) - 1.0) * 0.36 * shortest / (1.5 * s);
  if (std::abs(shell) < 5.0)
  {
    v = std::max(v, 0.45 * std::exp(-0.5 * shell * shell));
  }
  return v;
}

// The reader for a volume file's (lower-case) extension, or nullptr.
vtkSmartPointer<vtkAlgorithm> MakeVolumeReader(const std::string& path, const std::string& ext)
{
  if (ext == ".vti")
  {
    auto xml = vtkSmartPointer<vtkXMLImageDataReader>::New();
    xml->SetFileName(path.c_str());
    return xml;
  }
  if (ext == ".mhd" || ext == ".mha")
  {
    auto meta = vtkSmartPointer<vtkMetaImageReader>::New();
    meta->SetFileName(path.c_str());
    return meta;
  }
  if (ext == ".vtk")
  {
    auto legacy = vtkSmartPointer<vtkDataSetReader>::New();
    legacy->SetFileName(path.c_str());
    return legacy;
  }
  return nullptr;
}

// Why `image` is not a volume to render ("" when it is one); makes the first
// point array the scalars when none is active.
std::string CheckVolume(vtkImageData* image)
{
  int dims[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dims);
  }
  if (!image || dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    return "not a 3D image";
  }
  vtkPointData* pd = image->GetPointData();
  if (!pd->GetScalars() && pd->GetNumberOfArrays() > 0)
  {
    pd->SetScalars(pd->GetArray(0));
  }
  if (!pd->GetScalars() || pd->GetScalars()->GetNumberOfComponents() != 1)
  {
    return "needs a one-component point scalar array";
  }
  return std::string();
}
} // namespace

vtkSmartPointer<vtkImageData> MakeGrid(int n, double spacing, double origin, const char* name,
  const std::function<double(int, int, int)>& f, int scalarType)
{
  const int dims[3] = { n, n, n };
  return MakeGrid(dims, spacing, origin, name, f, scalarType);
}

vtkSmartPointer<vtkImageData> MakeGrid(const int dims[3], double spacing, double origin,
  const char* name, const std::function<double(int, int, int)>& f, int scalarType)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(origin, origin, origin);
  image->AllocateScalars(scalarType, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->SetName(name);
  const int nx = dims[0], ny = dims[1];
  // Each thread writes its own slabs of the allocated array.
  vtkSMPTools::For(0, dims[2], [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k)
    {
      for (int j = 0; j < ny; ++j)
      {
        for (int i = 0; i < nx; ++i)
        {
          scalars->SetComponent((static_cast<vtkIdType>(k) * ny + j) * nx + i, 0, f(i, j, k));
        }
      }
    }
  });
  return image;
}

vtkSmartPointer<vtkImageData> MakeMarschnerLobb(
  int n, int scalarType, double valueScale, double valueShift)
{
  const double h = 2.0 / (n - 1);
  const bool integral = scalarType != VTK_FLOAT && scalarType != VTK_DOUBLE;
  return MakeGrid(n, h, -1.0, "MarschnerLobb",
    [=](int i, int j, int k) {
      const double v = raystage::MarschnerLobb(-1 + i * h, -1 + j * h, -1 + k * h);
      const double value = v * valueScale + valueShift;
      return integral ? std::round(value) : value;
    },
    scalarType);
}

vtkSmartPointer<vtkImageData> MakeAnalyticVolume(
  int n, const std::function<double(const double x[3])>& f)
{
  const double h = 2.0 / (n - 1);
  return MakeGrid(n, h, -1.0, "values", [&](int i, int j, int k) {
    const double x[3] = { -1 + i * h, -1 + j * h, -1 + k * h };
    return f(x);
  });
}

vtkSmartPointer<vtkImageData> MakeSparseVolume(int n)
{
  return MakeGrid(
    n, 1.0, 0.0, "Sparse", [n](int i, int j, int k) { return SparseValue(n, i, j, k); });
}

vtkSmartPointer<vtkImageData> MakeSparseBox(const int dims[3], int scalarType, double valueScale)
{
  const int box[3] = { dims[0], dims[1], dims[2] };
  const bool integral = scalarType != VTK_FLOAT && scalarType != VTK_DOUBLE;
  return MakeGrid(
    dims, 1.0, 0.0, "Sparse",
    [box, integral, valueScale](int i, int j, int k) {
      const double v = valueScale * SparseBoxValue(box, i, j, k);
      return integral ? std::round(v) : v;
    },
    scalarType);
}

vtkSmartPointer<vtkImageData> MakeWaveletVolume(int n)
{
  vtkNew<vtkRTAnalyticSource> source;
  source->SetWholeExtent(-n / 2, n - 1 - n / 2, -n / 2, n - 1 - n / 2, -n / 2, n - 1 - n / 2);
  source->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(source->GetOutput());
  return image;
}

vtkSmartPointer<vtkImageData> ReadVolume(const std::string& path, std::string* error)
{
  const std::string ext = SystemTools::LowerCase(SystemTools::GetFilenameLastExtension(path));
  std::string why;
  vtkSmartPointer<vtkAlgorithm> reader = MakeVolumeReader(path, ext);
  vtkSmartPointer<vtkImageData> image;
  if (!SystemTools::FileExists(path))
  {
    why = "no such file";
  }
  else if (!reader)
  {
    why = "unknown extension " + ext + " (.vti, .vtk, .mhd, .mha)";
  }
  else
  {
    reader->Update();
    image = vtkSmartPointer<vtkImageData>::New();
    if (auto* read = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0)))
    {
      image->ShallowCopy(read);
    }
    why = CheckVolume(image);
  }
  if (error)
  {
    *error = why;
  }
  return why.empty() ? image : nullptr;
}

std::string SharedDataDirectory()
{
  const std::string dir = std::string(RAYSTAGE_SOURCE_DIR) + "/../shared/data";
  return SystemTools::FileIsDirectory(dir) ? dir : std::string();
}
} // namespace raystage_toolkit
