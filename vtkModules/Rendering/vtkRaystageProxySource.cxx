// VTK-HeaderTest-Exclude: vtkRaystageProxySource.cxx
#include "vtkRaystageProxySource.h"

#include "vtkRaystageProxyGeometry.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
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

// False, with a warning, when a point or a texture coordinate is not a number;
// a warning also when some coordinates lie past the volume's box [0,1]^3 (they
// are moved onto it).
bool CheckTextureCoordinates(vtkDataArray* tcoords, vtkPoints* points, std::string& warning)
{
  for (vtkIdType i = 0; points && i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      warning = "Raystage: the proxy geometry's points are not all finite (point " +
        std::to_string(i) + "); using the box of the volume.";
      return false;
    }
  }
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
  vtkPoints* points = proxy->GetPoints();
  const vtkMTimeType time = std::max(tcoords->GetMTime(), points ? points->GetMTime() : 0);
  if (tcoords != this->CheckedCoordinates || time != this->CheckedTime)
  {
    this->CheckedWarning.clear();
    this->CheckedFinite = CheckTextureCoordinates(tcoords, points, this->CheckedWarning);
    this->CheckedCoordinates = tcoords;
    this->CheckedTime = time;
  }
  if (!this->CheckedWarning.empty())
  {
    warning = this->CheckedWarning;
  }
  return this->CheckedFinite ? proxy : nullptr;
}

const raystage::ProxyTriangles& vtkRaystageProxySource::Triangles(vtkImageData* image,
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
  // Made anew only when the drawn polydata is another one or has changed, or
  // the image's texture space moved (the positions are read in it).
  vtkNew<vtkMatrix4x4> textureToData;
  vtkRaystageProxyGeometry::ComputeTextureToData(image, textureToData);
  const std::vector<double> space(textureToData->GetData(), textureToData->GetData() + 16);
  if (proxy != this->TrianglesSource || proxy->GetMTime() != this->TrianglesTime ||
    space != this->TrianglesSpace)
  {
    std::vector<double> positions, textureCoordinates;
    vtkRaystageProxyGeometry::GetTriangleCorners(proxy, image, positions, textureCoordinates);
    this->CachedTriangles = raystage::MakeProxyTriangles(positions, textureCoordinates);
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        // glm is column-major: [column][row].
        this->PositionToTexture->SetElement(i, j, this->CachedTriangles.PositionToTexture[j][i]);
      }
    }
    this->TrianglesSource = proxy;
    this->TrianglesTime = proxy->GetMTime();
    this->TrianglesSpace = space;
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
