/**
 * @file    vtkRaystageProxySource.h
 * @brief   The proxy geometry a frame's rasterising stage 2 draws, as triangles.
 *
 * The connected proxy (input port 1 of vtkRaystageMapper, with its
 * TextureCoordinates), or the mapper's default one: the box of the volume, cut
 * to the tight hull of the visible blocks when empty-space skipping allows.
 */
#ifndef vtkRaystageProxySource_h
#define vtkRaystageProxySource_h

#include "vtkNew.h"
#include "vtkType.h"

#include "ProxyTriangles.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkMatrix4x4;
class vtkPolyData;
class vtkDataArray;
class vtkRaystageProxyGeometry;

class vtkRaystageProxySource
{
public:
  vtkRaystageProxySource();
  ~vtkRaystageProxySource();
  vtkRaystageProxySource(const vtkRaystageProxySource&) = delete;
  void operator=(const vtkRaystageProxySource&) = delete;

  /**
   * `proxy` if it has 3-component, finite texture coordinates, else nullptr
   * (and, if it has points, why). The coordinates are checked again only when
   * they changed.
   */
  vtkPolyData* Usable(vtkPolyData* proxy, std::string& warning);

  /**
   * The triangles to draw (their corners' positions in the texture space of
   * `image`: a proxy whose points were moved draws the volume moved; see
   * raystage::ProxyTriangles): of `connected` (a usable proxy) or else of the
   * default proxy of `image`, cut by `tightPlanes` (nx, ny, nz, d per plane;
   * none: the box). The planes are taken anew only when `classification` (a
   * counter of block classifications) changed, and cropped to `cropBox`
   * (texture space; the whole box [0,1]^3 for none).
   */
  const raystage::ProxyTriangles& Triangles(vtkImageData* image, vtkPolyData* connected,
    const std::vector<double>* tightPlanes, int classification, const double cropBox[6]);

  /// The last Triangles' PositionToTexture as a VTK matrix.
  vtkMatrix4x4* GetPositionToTexture() { return this->PositionToTexture; }

  /// When the drawn geometry last changed (the lazy entry/exit key).
  vtkMTimeType GetGeometryTime(vtkImageData* image, vtkPolyData* connected) const;

private:
  void UpdateDefaultPlanes(const std::vector<double>* tightPlanes, int classification);

  vtkNew<vtkRaystageProxyGeometry> DefaultProxy;
  int PlanesClassification = -1; // the classification the default proxy's planes are from
  raystage::ProxyTriangles CachedTriangles;
  vtkNew<vtkMatrix4x4> PositionToTexture;
  vtkPolyData* TrianglesSource = nullptr; // identity only: what CachedTriangles were made of
  vtkMTimeType TrianglesTime = 0;
  std::vector<double> TrianglesSpace; // the image's texture -> data they were read in
  // The last texture coordinates checked (identity and time) and the verdict.
  vtkDataArray* CheckedCoordinates = nullptr;
  vtkMTimeType CheckedTime = 0;
  bool CheckedFinite = false;
  std::string CheckedWarning;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageProxySource.h
