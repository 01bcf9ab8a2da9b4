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
#include "vtkStringArray.h"
#include "vtkXMLImageDataReader.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cmath>
#include <vector>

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

// Row (j, k) of the sparse box of `dims` points (MakeSparseBox) into row[0 .. dims[0]): blobs
// out of the row's reach are skipped, so that the 1024^3 volumes are made in seconds.
void SparseBoxRow(const int dims[3], int j, int k, std::vector<double>& row)
{
  row.assign(dims[0], 0.0);
  const int shortest = std::min(dims[0], std::min(dims[1], dims[2]));
  const double s = shortest / 256.0;
  for (const Blob& b : SparseBlobs)
  {
    const double dy = j - b.Y * (dims[1] - 1), dz = k - b.Z * (dims[2] - 1);
    const double sigma = b.Sigma * s, reach2 = 25.0 * sigma * sigma - dy * dy - dz * dz;
    if (reach2 <= 0.0)
    {
      continue;
    }
    const double cx = b.X * (dims[0] - 1), reach = std::sqrt(reach2);
    const int i0 = std::max(0, static_cast<int>(std::ceil(cx - reach)));
    const int i1 = std::min(dims[0] - 1, static_cast<int>(std::floor(cx + reach)));
    for (int i = i0; i <= i1; ++i)
    {
      const double r2 = (i - cx) * (i - cx) + dy * dy + dz * dz;
      row[i] = std::max(row[i], b.Peak * std::exp(-0.5 * r2 / (sigma * sigma)));
    }
  }
  // The shell: an ellipsoid at 0.36 of each axis, as thick as the shortest axis's n^3 shell.
  const double ey = (j - 0.5 * (dims[1] - 1)) / (0.36 * dims[1]);
  const double ez = (k - 0.5 * (dims[2] - 1)) / (0.36 * dims[2]);
  for (int i = 0; i < dims[0]; ++i)
  {
    const double ex = (i - 0.5 * (dims[0] - 1)) / (0.36 * dims[0]);
    const double r = std::sqrt(ex * ex + ey * ey + ez * ez);
    const double shell = (r - 1.0) * 0.36 * shortest / (1.5 * s);
    if (std::abs(shell) < 5.0)
    {
      row[i] = std::max(row[i], 0.45 * std::exp(-0.5 * shell * shell));
    }
  }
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
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->AllocateScalars(scalarType, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  scalars->SetName("Sparse");
  const bool integral = scalarType != VTK_FLOAT && scalarType != VTK_DOUBLE;
  const int box[3] = { dims[0], dims[1], dims[2] };
  vtkSMPTools::For(0, dims[2], [&](int k0, int k1) {
    std::vector<double> row;
    for (int k = k0; k < k1; ++k)
    {
      for (int j = 0; j < box[1]; ++j)
      {
        SparseBoxRow(box, j, k, row);
        const vtkIdType start = (static_cast<vtkIdType>(k) * box[1] + j) * box[0];
        for (int i = 0; i < box[0]; ++i)
        {
          const double v = valueScale * row[i];
          scalars->SetComponent(start + i, 0, integral ? std::round(v) : v);
        }
      }
    }
  });
  return image;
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
vtkSmartPointer<vtkImageData> MakeStringArrayOnlyImage(int n)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  vtkNew<vtkStringArray> names;
  names->SetName("names");
  names->SetNumberOfValues(image->GetNumberOfPoints());
  image->GetPointData()->AddArray(names);
  return image;
}

} // namespace raystage_toolkit
