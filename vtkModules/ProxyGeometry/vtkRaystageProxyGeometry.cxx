#include "vtkRaystageProxyGeometry.h"

#include "vtkRaystageFunctionTables.h"
#include "vtkRaystageScalars.h"
#include "vtkRaystageVisibleBlocks.h"

#include "ConvexProxy.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkRaystageProxyGeometry);
vtkCxxSetObjectMacro(vtkRaystageProxyGeometry, ClipPlanes, vtkPlaneCollection);
vtkCxxSetObjectMacro(vtkRaystageProxyGeometry, ClipPlane, vtkPlane);
vtkCxxSetObjectMacro(vtkRaystageProxyGeometry, TexturePlanes, vtkDoubleArray);
vtkCxxSetObjectMacro(vtkRaystageProxyGeometry, OpacityFunction, vtkPiecewiseFunction);

namespace
{
// The affine map from texture space [0,1]^3 to world space for an image.
struct TextureToWorld
{
  vtkNew<vtkMatrix4x4> Matrix;

  explicit TextureToWorld(vtkImageData* image)
  {
    vtkRaystageProxyGeometry::ComputeTextureToData(image, this->Matrix);
  }

  glm::dvec3 Apply(const glm::dvec3& t) const
  {
    const double in[4] = { t.x, t.y, t.z, 1.0 };
    double out[4];
    this->Matrix->MultiplyPoint(in, out);
    return { out[0], out[1], out[2] };
  }

  // World plane n.x + d = 0 in texture space: n_t = A^T n, d_t = n.o + d.
  raystage::Plane ToTexture(vtkPlane* plane) const
  {
    double n[3], o[3];
    plane->GetNormal(n);
    plane->GetOrigin(o);
    glm::dvec3 normalT(0.0);
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        normalT[i] += this->Matrix->GetElement(j, i) * n[j];
      }
    }
    double offset = 0.0;
    for (int j = 0; j < 3; ++j)
    {
      offset += n[j] * (this->Matrix->GetElement(j, 3) - o[j]);
    }
    // Scale so the normal has unit length in texture space (well-conditioned epsilons).
    const double length = glm::length(normalT);
    if (length > 0.0)
    {
      normalT /= length;
      offset /= length;
    }
    return { normalT, offset };
  }
};

// The crop box (xmin, xmax, ymin, ymax, zmin, zmax in texture space; either order).
void CropToBox(raystage::ConvexProxy& proxy, const double box[6])
{
  proxy.Crop({ std::min(box[0], box[1]), std::min(box[2], box[3]), std::min(box[4], box[5]) },
    { std::max(box[0], box[1]), std::max(box[2], box[3]), std::max(box[4], box[5]) });
}

void ClipByWorldPlanes(
  raystage::ConvexProxy& proxy, vtkPlaneCollection* planes, const TextureToWorld& textureToWorld)
{
  if (!planes)
  {
    return;
  }
  vtkCollectionSimpleIterator it;
  planes->InitTraversal(it);
  while (vtkPlane* plane = planes->GetNextPlane(it))
  {
    proxy.Clip(textureToWorld.ToTexture(plane));
  }
}

// Texture space planes, one (nx, ny, nz, d) tuple each; other layouts are ignored.
void ClipByTexturePlanes(raystage::ConvexProxy& proxy, vtkDoubleArray* planes)
{
  if (!planes || planes->GetNumberOfComponents() != 4)
  {
    return;
  }
  for (vtkIdType i = 0; i < planes->GetNumberOfTuples(); ++i)
  {
    double p[4];
    planes->GetTuple(i, p);
    proxy.Clip(raystage::Plane{ glm::dvec3(p[0], p[1], p[2]), p[3] });
  }
}

// Texture space planes as a flat list nx, ny, nz, d, nx, ...
void ClipByPlaneList(raystage::ConvexProxy& proxy, const std::vector<double>& planes)
{
  for (size_t i = 0; i + 3 < planes.size(); i += 4)
  {
    proxy.Clip(raystage::Plane{ glm::dvec3(planes[i], planes[i + 1], planes[i + 2]), planes[i + 3] });
  }
}

// The triangles in world space, with their texture coordinates as TCoords.
void WriteMesh(
  const raystage::TriangleMesh& mesh, const TextureToWorld& textureToWorld, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> textureCoordinates;
  textureCoordinates->SetName(vtkRaystageProxyGeometry::TextureCoordinatesName());
  textureCoordinates->SetNumberOfComponents(3);
  for (const glm::dvec3& t : mesh.Points)
  {
    const glm::dvec3 p = textureToWorld.Apply(t);
    points->InsertNextPoint(p.x, p.y, p.z);
    textureCoordinates->InsertNextTuple3(t.x, t.y, t.z);
  }
  vtkNew<vtkCellArray> triangles;
  for (const auto& tri : mesh.Triangles)
  {
    const vtkIdType ids[3] = { tri[0], tri[1], tri[2] };
    triangles->InsertNextCell(3, ids);
  }
  output->SetPoints(points);
  output->SetPolys(triangles);
  output->GetPointData()->SetTCoords(textureCoordinates);
}
// Says on the output whether it is cut to the hull of the blocks visible under
// an opacity function (what vtkRaystageMapper must not use for modes that read
// invisible samples).
void MarkTightHull(vtkPolyData* output, bool tight)
{
  vtkNew<vtkIntArray> mark;
  mark->SetName(vtkRaystageProxyGeometry::TightHullMarkName());
  mark->InsertNextValue(tight ? 1 : 0);
  output->GetFieldData()->AddArray(mark);
}
} // namespace

bool vtkRaystageProxyGeometry::IsTightHull(vtkPolyData* proxy)
{
  vtkDataArray* mark = proxy ? proxy->GetFieldData()->GetArray(TightHullMarkName()) : nullptr;
  return mark && mark->GetNumberOfTuples() > 0 && mark->GetComponent(0, 0) != 0.0;
}

void vtkRaystageProxyGeometry::ComputeTextureToData(vtkImageData* image, vtkMatrix4x4* result)
{
  int extent[6];
  image->GetExtent(extent);
  vtkNew<vtkMatrix4x4> textureToIndex;
  for (int axis = 0; axis < 3; ++axis)
  {
    textureToIndex->SetElement(axis, axis, extent[2 * axis + 1] - extent[2 * axis]);
    textureToIndex->SetElement(axis, 3, extent[2 * axis]);
  }
  vtkMatrix4x4::Multiply4x4(image->GetIndexToPhysicalMatrix(), textureToIndex, result);
}

vtkRaystageProxyGeometry::vtkRaystageProxyGeometry()
{
  // Tight reads the point scalars unless SetInputArrayToProcess chooses another array.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  vtkNew<vtkPlane> plane;
  this->SetClipPlane(plane);
}

vtkRaystageProxyGeometry::~vtkRaystageProxyGeometry()
{
  this->SetClipPlanes(nullptr);
  this->SetClipPlane(nullptr);
  this->SetTexturePlanes(nullptr);
  this->SetOpacityFunction(nullptr);
}

vtkMTimeType vtkRaystageProxyGeometry::GetMTime()
{
  vtkMTimeType mtime = this->Superclass::GetMTime();
  if (this->ClipPlane)
  {
    mtime = std::max(mtime, this->ClipPlane->GetMTime());
  }
  if (this->ClipPlanes)
  {
    mtime = std::max(mtime, this->ClipPlanes->GetMTime());
    vtkCollectionSimpleIterator it;
    this->ClipPlanes->InitTraversal(it);
    while (vtkPlane* plane = this->ClipPlanes->GetNextPlane(it))
    {
      mtime = std::max(mtime, plane->GetMTime());
    }
  }
  if (this->TexturePlanes)
  {
    mtime = std::max(mtime, this->TexturePlanes->GetMTime());
  }
  if (this->Tight && this->OpacityFunction)
  {
    mtime = std::max(mtime, this->OpacityFunction->GetMTime());
  }
  return mtime;
}

int vtkRaystageProxyGeometry::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkRaystageProxyGeometry::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Raystage proxy geometry needs a non-empty vtkImageData input.");
    return 0;
  }
  int dims[3];
  input->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    vtkErrorMacro("Raystage proxy geometry needs a 3D image; the input has dimensions "
      << dims[0] << " x " << dims[1] << " x " << dims[2] << ".");
    return 0;
  }

  const TextureToWorld textureToWorld(input);
  raystage::ConvexProxy proxy;
  CropToBox(proxy, this->CropBox);
  ClipByWorldPlanes(proxy, this->ClipPlanes, textureToWorld);
  if (this->UseClipPlane && this->ClipPlane)
  {
    proxy.Clip(textureToWorld.ToTexture(this->ClipPlane));
  }
  // Only the user's own cuts can be wrong when nothing is left: a tight hull
  // (texture planes, Tight) of a volume that is all invisible is empty by right.
  if (proxy.IsEmpty())
  {
    vtkWarningMacro("The crop box and clip planes remove the whole volume.");
  }
  ClipByTexturePlanes(proxy, this->TexturePlanes);
  const bool tight = this->Tight && this->OpacityFunction;
  if (tight)
  {
    ClipByPlaneList(proxy, this->ComputeTightPlanes(input, inputVector));
  }
  WriteMesh(proxy.Triangulate(), textureToWorld, output);
  MarkTightHull(output, tight);
  return 1;
}

std::vector<double> vtkRaystageProxyGeometry::ComputeTightPlanes(
  vtkImageData* input, vtkInformationVector** inputVector)
{
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* scalars = this->GetInputArrayToProcess(0, inputVector, association);
  const std::string error = vtkRaystageScalars::CheckArray(input, scalars,
    association != vtkDataObject::FIELD_ASSOCIATION_POINTS, this->VectorMode, this->VectorComponent);
  if (!error.empty())
  {
    vtkWarningMacro(<< "Tight is ignored: " << error);
    return {};
  }
  // The blocks are read straight from the array, a slab at a time (no copy).
  double range[2];
  vtkRaystageScalars::FindFiniteRange(scalars, this->VectorMode, this->VectorComponent, range);
  // The table spans the finite range of the scalars: normalised value = table coordinate.
  const double hi = range[1] > range[0] ? range[1] : range[0] + 1.0;
  std::vector<float> opacities(TightTableSize);
  vtkRaystageFunctionTables::Sample(
    this->OpacityFunction, range[0], hi, TightTableSize, opacities.data());
  const double identity[2] = { 1.0, 0.0 };
  int dims[3];
  input->GetDimensions(dims);
  return vtkRaystageVisibleBlocks::ComputeTightPlanes(scalars, this->VectorMode,
    this->VectorComponent, range, dims, vtkRaystageBlockRule::Table1D, opacities,
    identity);
}

bool vtkRaystageProxyGeometry::HasTexturePlanes(vtkDoubleArray* planes) const
{
  if (!planes || !this->TexturePlanes)
  {
    return planes == this->TexturePlanes;
  }
  if (planes->GetNumberOfValues() != this->TexturePlanes->GetNumberOfValues())
  {
    return false;
  }
  for (vtkIdType i = 0; i < planes->GetNumberOfValues(); ++i)
  {
    if (planes->GetValue(i) != this->TexturePlanes->GetValue(i))
    {
      return false;
    }
  }
  return true;
}

void vtkRaystageProxyGeometry::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CropBox: (" << this->CropBox[0] << ", " << this->CropBox[1] << ", "
     << this->CropBox[2] << ", " << this->CropBox[3] << ", " << this->CropBox[4] << ", "
     << this->CropBox[5] << ")\n";
  os << indent << "TexturePlanes: "
     << (this->TexturePlanes ? this->TexturePlanes->GetNumberOfTuples() : 0) << "\n";
  os << indent << "Tight: " << this->Tight << "\n";
  os << indent << "OpacityFunction: " << this->OpacityFunction << "\n";
  os << indent << "VectorMode: " << this->VectorMode << "\n";
  os << indent << "VectorComponent: " << this->VectorComponent << "\n";
  os << indent << "ClipPlanes: " << this->ClipPlanes << "\n";
  os << indent << "ClipPlane: " << this->ClipPlane << "\n";
  os << indent << "UseClipPlane: " << this->UseClipPlane << "\n";
}

void vtkRaystageProxyGeometry::GetTriangleCorners(vtkPolyData* proxy, vtkImageData* image,
  std::vector<double>& positions, std::vector<double>& textureCoordinates)
{
  positions.clear();
  textureCoordinates.clear();
  vtkDataArray* tcoords = proxy ? proxy->GetPointData()->GetArray(TextureCoordinatesName()) : nullptr;
  if (!tcoords || tcoords->GetNumberOfComponents() != 3 || !image || !proxy->GetPoints())
  {
    return;
  }
  vtkNew<vtkMatrix4x4> dataToTexture;
  ComputeTextureToData(image, dataToTexture);
  dataToTexture->Invert();
  vtkCellArray* polys = proxy->GetPolys();
  vtkIdType count;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    for (vtkIdType i = 1; i + 1 < count; ++i)
    {
      double corners[18];
      bool finite = true;
      double* c = corners;
      for (vtkIdType id : { ids[0], ids[i], ids[i + 1] })
      {
        double x[4] = { 0, 0, 0, 1 }, p[4];
        proxy->GetPoint(id, x);
        dataToTexture->MultiplyPoint(x, p);
        tcoords->GetTuple(id, c + 9);
        std::copy(p, p + 3, c);
        for (int k = 0; k < 3; ++k)
        {
          finite = finite && std::isfinite(c[k]) && std::isfinite(c[9 + k]);
        }
        c += 3;
      }
      if (finite)
      {
        positions.insert(positions.end(), corners, corners + 9);
        textureCoordinates.insert(textureCoordinates.end(), corners + 9, corners + 18);
      }
    }
  }
}
