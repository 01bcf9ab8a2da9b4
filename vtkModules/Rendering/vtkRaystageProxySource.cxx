// VTK-HeaderTest-Exclude: vtkRaystageProxySource.cxx
#include "vtkRaystageProxySource.h"

#include "vtkRaystageProxyGeometry.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
vtkDataArray* TextureCoordinates(vtkPolyData* proxy)
{
  return proxy->GetPointData()->GetArray(vtkRaystageProxyGeometry::TextureCoordinatesName());
}

// Appends a polygon's texture coordinates as a triangle fan (triangles with a
// non-finite corner are left out: they would poison the entry/exit textures).
void AppendFan(vtkDataArray* tcoords, vtkIdType count, const vtkIdType* ids, std::vector<float>& out)
{
  for (vtkIdType i = 1; i + 1 < count; ++i)
  {
    float corners[9];
    bool finite = true;
    int c = 0;
    for (vtkIdType id : { ids[0], ids[i], ids[i + 1] })
    {
      double t[3];
      tcoords->GetTuple(id, t);
      for (double v : t)
      {
        finite = finite && std::isfinite(v);
        // The volume's box is where the rays are: a corner past it is moved onto it.
        corners[c++] = static_cast<float>(std::min(std::max(v, 0.0), 1.0));
      }
    }
    if (finite)
    {
      out.insert(out.end(), corners, corners + 9);
    }
  }
}

// Six times the signed volume the triangles enclose (positive when they face outwards).
double SignedVolume(const std::vector<float>& t)
{
  double sum = 0.0;
  for (size_t i = 0; i + 8 < t.size(); i += 9)
  {
    const double a[3] = { t[i], t[i + 1], t[i + 2] }, b[3] = { t[i + 3], t[i + 4], t[i + 5] },
                 c[3] = { t[i + 6], t[i + 7], t[i + 8] };
    sum += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
      a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return sum;
}

std::vector<float> PolygonsAsTriangles(vtkPolyData* proxy)
{
  vtkDataArray* tcoords = TextureCoordinates(proxy);
  std::vector<float> triangles;
  vtkCellArray* polys = proxy->GetPolys();
  vtkIdType count;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    AppendFan(tcoords, count, ids, triangles);
  }
  // Inward-facing polygons (reversed winding) would make every entry a back face
  // and draw nothing: turn them outwards.
  if (SignedVolume(triangles) < 0.0)
  {
    for (size_t i = 0; i + 8 < triangles.size(); i += 9)
    {
      std::swap_ranges(triangles.begin() + i + 3, triangles.begin() + i + 6,
        triangles.begin() + i + 6);
    }
  }
  return triangles;
}
// False, with a warning, when a texture coordinate is not a number; a warning
// also when some lie past the volume's box [0,1]^3 (they are moved onto it).
bool CheckTextureCoordinates(vtkDataArray* tcoords, std::string& warning)
{
  bool outside = false;
  for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double v = tcoords->GetComponent(i, c);
      if (!std::isfinite(v))
      {
        warning = "Raystage: the proxy geometry's TextureCoordinates are not all finite (point " +
          std::to_string(i) + "); using the box of the volume.";
        return false;
      }
      outside = outside || v < -1e-6 || v > 1.0 + 1e-6;
    }
  }
  if (outside)
  {
    warning = "Raystage: the proxy geometry's TextureCoordinates reach past the volume's box "
              "[0,1]^3; those points are moved onto the box.";
  }
  return true;
}
} // namespace

vtkRaystageProxySource::vtkRaystageProxySource() = default;

vtkRaystageProxySource::~vtkRaystageProxySource() = default;

vtkPolyData* vtkRaystageProxySource::Usable(vtkPolyData* proxy, std::string& warning)
{
  vtkDataArray* tcoords = proxy ? TextureCoordinates(proxy) : nullptr;
  if (proxy && !tcoords && proxy->GetNumberOfPoints() > 0)
  {
    warning = "Raystage: the proxy geometry has no 3-component 'TextureCoordinates' point "
              "array; using the box of the volume.";
  }
  else if (tcoords && proxy->GetNumberOfPolys() == 0)
  {
    warning = "Raystage: the proxy geometry has no polygons (" +
      std::to_string(proxy->GetNumberOfPoints()) + " points, " +
      std::to_string(proxy->GetNumberOfCells()) + " other cells); nothing is drawn.";
  }
  if (!tcoords || tcoords->GetNumberOfComponents() != 3)
  {
    return nullptr;
  }
  if (tcoords != this->CheckedCoordinates || tcoords->GetMTime() != this->CheckedTime)
  {
    this->CheckedWarning.clear();
    this->CheckedFinite = CheckTextureCoordinates(tcoords, this->CheckedWarning);
    this->CheckedCoordinates = tcoords;
    this->CheckedTime = tcoords->GetMTime();
  }
  if (!this->CheckedWarning.empty())
  {
    warning = this->CheckedWarning;
  }
  return this->CheckedFinite ? proxy : nullptr;
}

const std::vector<float>& vtkRaystageProxySource::Triangles(vtkImageData* image,
  vtkPolyData* connected, const std::vector<double>* tightPlanes, int classification,
  const double cropBox[6])
{
  vtkPolyData* proxy = connected;
  if (!proxy)
  {
    this->DefaultProxy->SetInputData(image);
    this->DefaultProxy->SetCropBox(
      cropBox[0], cropBox[1], cropBox[2], cropBox[3], cropBox[4], cropBox[5]);
    this->UpdateDefaultPlanes(tightPlanes, classification);
    this->DefaultProxy->Update();
    proxy = this->DefaultProxy->GetOutput();
  }
  // Made anew only when the drawn polydata is another one or has changed.
  if (proxy != this->TrianglesSource || proxy->GetMTime() != this->TrianglesTime)
  {
    this->CachedTriangles = PolygonsAsTriangles(proxy);
    this->TrianglesSource = proxy;
    this->TrianglesTime = proxy->GetMTime();
  }
  return this->CachedTriangles;
}

void vtkRaystageProxySource::UpdateDefaultPlanes(
  const std::vector<double>* tightPlanes, int classification)
{
  if (!tightPlanes)
  {
    if (this->DefaultProxy->GetTexturePlanes())
    {
      this->DefaultProxy->SetTexturePlanes(nullptr);
    }
    this->PlanesClassification = -1;
    return;
  }
  // The planes change only with a classification; an equal hull leaves the
  // proxy (and so the entry/exit textures) untouched.
  if (classification == this->PlanesClassification)
  {
    return;
  }
  vtkNew<vtkDoubleArray> planes;
  planes->SetNumberOfComponents(4);
  for (size_t i = 0; i + 3 < tightPlanes->size(); i += 4)
  {
    planes->InsertNextTuple(&(*tightPlanes)[i]);
  }
  if (!this->DefaultProxy->HasTexturePlanes(planes))
  {
    this->DefaultProxy->SetTexturePlanes(planes);
  }
  this->PlanesClassification = classification;
}

vtkMTimeType vtkRaystageProxySource::GetGeometryTime(
  vtkImageData* image, vtkPolyData* connected) const
{
  return std::max(image->GetMTime(),
    connected ? connected->GetMTime() : this->DefaultProxy->GetOutput()->GetMTime());
}
