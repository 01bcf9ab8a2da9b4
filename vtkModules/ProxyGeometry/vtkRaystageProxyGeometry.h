/**
 * @class   vtkRaystageProxyGeometry
 * @brief   Proxy geometry stage: the closed mesh that bounds the rays through a volume.
 *
 * Image data in; a closed, outward-oriented triangle mesh out, in world
 * coordinates, whose points carry a 3-component array "TextureCoordinates": the
 * position of each vertex in the volume's texture space [0,1]^3 (0 at the first
 * point of the extent, 1 at the last). The mesh is the box of the volume, cut by
 * an optional axis-aligned crop box (texture space) and by clip planes (world
 * space) and texture-space planes; every cut is capped so the mesh stays closed
 * and convex. With Tight on, the box shrinks to a hull of the blocks of 8^3
 * voxels that can be visible under OpacityFunction: the rays then start and
 * end where the volume can be seen. The blocks are classified as
 * vtkRaystageMapper's empty-space skipping classifies them (vtkRaystageScalars
 * and vtkRaystageVisibleBlocks): the input array to process (default: the
 * point scalars) read with VectorMode and VectorComponent, NaN and Inf voxels
 * counting as the lowest value.
 *
 * vtkRaystageMapper takes this output on its input port 1: the rasterised front
 * and back faces become the entry and exit points of the rays. The array is the
 * output's TCoords, so filters that move points (Transform, Calculator, a warp)
 * keep it as it is: the moved proxy draws the volume moved (GetTriangleCorners).
 */
#ifndef vtkRaystageProxyGeometry_h
#define vtkRaystageProxyGeometry_h

#include "RaystageProxyGeometryModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <vector> // for the tight planes

class vtkDoubleArray;
class vtkImageData;
class vtkPiecewiseFunction;
class vtkMatrix4x4;
class vtkPlane;
class vtkPlaneCollection;

class RAYSTAGEPROXYGEOMETRY_EXPORT vtkRaystageProxyGeometry : public vtkPolyDataAlgorithm
{
public:
  static vtkRaystageProxyGeometry* New();
  vtkTypeMacro(vtkRaystageProxyGeometry, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Crop box in texture space: (xmin, xmax, ymin, ymax, zmin, zmax), each in [0,1].
   * The default (0,1,0,1,0,1) keeps the whole volume.
   */
  vtkSetVector6Macro(CropBox, double);
  vtkGetVector6Macro(CropBox, double);
  ///@}

  ///@{
  /**
   * Clip planes in world coordinates; the side the normal points to is kept.
   */
  virtual void SetClipPlanes(vtkPlaneCollection*);
  vtkGetObjectMacro(ClipPlanes, vtkPlaneCollection);
  ///@}

  ///@{
  /**
   * One more clip plane, used when UseClipPlane is on (what ParaView's plane
   * widget drives).
   */
  virtual void SetClipPlane(vtkPlane*);
  vtkGetObjectMacro(ClipPlane, vtkPlane);
  vtkSetMacro(UseClipPlane, bool);
  vtkGetMacro(UseClipPlane, bool);
  vtkBooleanMacro(UseClipPlane, bool);
  ///@}

  ///@{
  /**
   * Clip planes in texture space, one 4-tuple (nx, ny, nz, d) per plane; the
   * side where n . t + d >= 0 is kept. nullptr: none.
   */
  virtual void SetTexturePlanes(vtkDoubleArray*);
  vtkGetObjectMacro(TexturePlanes, vtkDoubleArray);
  /// True if the current texture planes hold the same values as `planes`.
  bool HasTexturePlanes(vtkDoubleArray* planes) const;
  ///@}

  /// How multi-component scalars become one value (vtkRaystageMapper's values).
  enum VectorModeType
  {
    NO_VECTOR_MODE = -1, ///< the scalars must have one component
    MAGNITUDE = 0,
    COMPONENT = 1
  };

  ///@{
  /**
   * Tight: clip to the hull (26 directions) of the blocks whose value range can
   * have opacity under OpacityFunction (over the scalars' finite range). Off by
   * default; without an opacity function Tight does nothing, and with scalars
   * the mapper could not render it warns and does nothing.
   */
  vtkSetMacro(Tight, bool);
  vtkGetMacro(Tight, bool);
  vtkBooleanMacro(Tight, bool);
  virtual void SetOpacityFunction(vtkPiecewiseFunction*);
  vtkGetObjectMacro(OpacityFunction, vtkPiecewiseFunction);
  ///@}

  ///@{
  /**
   * How Tight reads multi-component scalars, as vtkRaystageMapper's VectorMode
   * and VectorComponent: NO_VECTOR_MODE (refuse them), MAGNITUDE or COMPONENT.
   * Default COMPONENT 0 (the first component). One-component scalars are read
   * as they are.
   */
  vtkSetClampMacro(VectorMode, int, NO_VECTOR_MODE, COMPONENT);
  vtkGetMacro(VectorMode, int);
  vtkSetClampMacro(VectorComponent, int, 0, VTK_INT_MAX);
  vtkGetMacro(VectorComponent, int);
  ///@}

  /// Entries of Tight's opacity table (over the scalars' finite range).
  static constexpr int TightTableSize = 4096;

  /// Includes the clip planes' modification times.
  vtkMTimeType GetMTime() override;

  /**
   * The affine map from the texture space [0,1]^3 of an image (0 and 1 at the
   * first and last point of its extent) to its data coordinates (direction,
   * spacing and origin included).
   */
  static void ComputeTextureToData(vtkImageData* image, vtkMatrix4x4* result);

  /**
   * The polygons of a proxy (any polydata with a 3-component TextureCoordinates
   * point array) as a triangle soup, each polygon a fan: per corner its point in
   * the texture space of `image` (the point through the inverse of
   * ComputeTextureToData: where it is drawn) and its texture coordinate (what it
   * carries), 3 doubles each. Triangles with a non-finite corner are left out.
   */
  static void GetTriangleCorners(vtkPolyData* proxy, vtkImageData* image,
    std::vector<double>& positions, std::vector<double>& textureCoordinates);

  /// The name of the texture-coordinate point array of the output.
  static const char* TextureCoordinatesName() { return "TextureCoordinates"; }

  /// The field-data array that marks an output cut to the Tight hull (1) or not (0).
  static const char* TightHullMarkName() { return "RaystageTightHull"; }

  /// Whether a proxy is marked as cut to a Tight hull.
  static bool IsTightHull(vtkPolyData* proxy);

protected:
  vtkRaystageProxyGeometry();
  ~vtkRaystageProxyGeometry() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double CropBox[6] = { 0, 1, 0, 1, 0, 1 };
  vtkPlaneCollection* ClipPlanes = nullptr;
  vtkPlane* ClipPlane = nullptr;
  bool UseClipPlane = false;
  vtkDoubleArray* TexturePlanes = nullptr;
  bool Tight = false;
  vtkPiecewiseFunction* OpacityFunction = nullptr;
  int VectorMode = COMPONENT;
  int VectorComponent = 0;

private:
  vtkRaystageProxyGeometry(const vtkRaystageProxyGeometry&) = delete;
  void operator=(const vtkRaystageProxyGeometry&) = delete;

  // The tight hull's planes (4 doubles each) for the input, or none after a warning.
  std::vector<double> ComputeTightPlanes(vtkImageData* input, vtkInformationVector** inputVector);
};

#endif
