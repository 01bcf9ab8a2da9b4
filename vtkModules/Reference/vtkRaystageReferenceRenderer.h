/**
 * @class   vtkRaystageReferenceRenderer
 * @brief   CPU reference rendering of a volume: the ground truth for vtkRaystageMapper.
 *
 * Image data in (point scalars of any numeric type, one component or a chosen
 * component or the magnitude); a Width x Height image out with a 4-component
 * float point array "RGBA": premultiplied linear colour and opacity over
 * transparent black, row 0 at the bottom like the framebuffer.
 *
 * It renders the model vtkRaystageMapper implements (same texture-space
 * conventions, camera projection, transfer-function range and opacity unit
 * distance), integrated in double precision finely enough to be the continuous
 * emission-absorption integral: see raystage::RenderReference in RaystageCore.
 * With AutomaticConvergence on it doubles SamplesPerVoxel until halving the step
 * changes the image by less than ConvergenceTolerance (RMSE).
 *
 * The volume property, camera and volume matrix are read when the filter
 * executes; their modification times are part of the filter's.
 */
#ifndef vtkRaystageReferenceRenderer_h
#define vtkRaystageReferenceRenderer_h

#include "RaystageReferenceModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class vtkCamera;
class vtkDataArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkPolyData;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;

class RAYSTAGEREFERENCE_EXPORT vtkRaystageReferenceRenderer : public vtkImageAlgorithm
{
public:
  static vtkRaystageReferenceRenderer* New();
  vtkTypeMacro(vtkRaystageReferenceRenderer, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How multi-component scalars become one value (same values as vtkRaystageMapper).
  enum VectorModeType
  {
    NO_VECTOR_MODE = -1, ///< the scalars must have one component
    MAGNITUDE = 0,
    COMPONENT = 1
  };

  ///@{
  /// Colour, scalar opacity and opacity unit distance (component 0). Required.
  virtual void SetVolumeProperty(vtkVolumeProperty*);
  vtkGetObjectMacro(VolumeProperty, vtkVolumeProperty);
  ///@}

  ///@{
  /// The view. Required.
  virtual void SetCamera(vtkCamera*);
  vtkGetObjectMacro(Camera, vtkCamera);
  ///@}

  ///@{
  /// Placement of the image in the world (vtkVolume::GetMatrix()); null: identity.
  virtual void SetVolumeMatrix(vtkMatrix4x4*);
  vtkGetObjectMacro(VolumeMatrix, vtkMatrix4x4);
  ///@}

  ///@{
  /**
   * A proxy geometry (a vtkRaystageProxyGeometry output, its points moved or
   * not) the rays enter and leave as vtkRaystageMapper's rasterising stage
   * draws it: at the nearest and farthest of its triangles along the ray, with
   * their interpolated TextureCoordinates, marched straight in texture space
   * between them (raystage::ProxyRaySegment). Null (default): the box.
   */
  virtual void SetProxyGeometry(vtkPolyData*);
  vtkGetObjectMacro(ProxyGeometry, vtkPolyData);
  ///@}

  /// Takes the property and a copy of the current matrix of a volume prop.
  void SetVolume(vtkVolume* volume);

  /// Takes the active camera and the (tiled) size of a renderer.
  void SetFromRenderer(vtkRenderer* renderer);

  ///@{
  /// Output size in pixels (the aspect ratio of the projection is Width / Height).
  vtkSetClampMacro(Width, int, 1, 16384);
  vtkGetMacro(Width, int);
  vtkSetClampMacro(Height, int, 1, 16384);
  vtkGetMacro(Height, int);
  ///@}

  ///@{
  /**
   * Samples per voxel along each ray (voxels in index space, as the mapper's
   * SamplingRate); the starting value of the automatic mode. Default 8.
   */
  vtkSetClampMacro(SamplesPerVoxel, double, 0.125, 4096.0);
  vtkGetMacro(SamplesPerVoxel, double);
  ///@}

  ///@{
  /// Double the samples per voxel until converged (off by default).
  vtkSetMacro(AutomaticConvergence, bool);
  vtkGetMacro(AutomaticConvergence, bool);
  vtkBooleanMacro(AutomaticConvergence, bool);
  ///@}

  ///@{
  /// RMSE between the image and the one at half the samples per voxel that counts as converged.
  vtkSetClampMacro(ConvergenceTolerance, double, 1e-9, 1.0);
  vtkGetMacro(ConvergenceTolerance, double);
  ///@}

  ///@{
  /// Upper bound of the automatic mode.
  vtkSetClampMacro(MaximumSamplesPerVoxel, double, 0.125, 4096.0);
  vtkGetMacro(MaximumSamplesPerVoxel, double);
  ///@}

  ///@{
  /// Multi-component scalars: NO_VECTOR_MODE (refuse them), MAGNITUDE or COMPONENT.
  vtkSetClampMacro(VectorMode, int, NO_VECTOR_MODE, COMPONENT);
  vtkGetMacro(VectorMode, int);
  vtkSetClampMacro(VectorComponent, int, 0, VTK_INT_MAX);
  vtkGetMacro(VectorComponent, int);
  ///@}

  ///@{
  /**
   * With the property's transfer function mode TF_2D the property's 2D
   * function is drawn (raystage::ReferenceTransferFunction2DClassifier, one
   * component) and each texel's alpha is the opacity over this length (world
   * units); 0 (default): the scalar opacity unit distance. The length
   * vtkRaystageMapper::GetTransferFunction2DUnitDistance gives draws what the
   * mapper draws.
   */
  vtkSetClampMacro(TransferFunction2DUnitDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TransferFunction2DUnitDistance, double);
  ///@}

  ///@{
  /**
   * A mask on the image's points, as vtkGPUVolumeRayCastMapper::SetMaskInput
   * (raystage::ReferenceMask; one component): MaskType 0 binary, 1 label map
   * (vtkGPUVolumeRayCastMapper's values), its blend factor, and the length
   * (world units) a label's opacity is taken over: the ray caster's sample
   * distance (stock reads it per sample). Null: no mask (default).
   */
  virtual void SetMaskInput(vtkImageData*);
  vtkGetObjectMacro(MaskInput, vtkImageData);
  vtkSetClampMacro(MaskType, int, 0, 1);
  vtkGetMacro(MaskType, int);
  vtkSetClampMacro(MaskBlendFactor, double, 0.0, 1.0);
  vtkGetMacro(MaskBlendFactor, double);
  vtkSetClampMacro(LabelOpacityDistance, double, 1e-30, VTK_DOUBLE_MAX);
  vtkGetMacro(LabelOpacityDistance, double);
  ///@}

  ///@{
  /// Worker threads; 0 (default) uses std::thread::hardware_concurrency().
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// Figures of the last execution.
  /// RMSE between the output and the image at half its samples per voxel.
  vtkGetMacro(LastConvergenceRMSE, double);
  /// Samples per voxel of the output.
  vtkGetMacro(LastSamplesPerVoxel, double);
  /// LastConvergenceRMSE < ConvergenceTolerance.
  vtkGetMacro(LastConverged, bool);
  /// Wall time in seconds.
  vtkGetMacro(LastRenderSeconds, double);
  ///@}

  /// Includes the property's, camera's and matrix's modification times.
  vtkMTimeType GetMTime() override;

protected:
  vtkRaystageReferenceRenderer();
  ~vtkRaystageReferenceRenderer() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkVolumeProperty* VolumeProperty = nullptr;
  vtkCamera* Camera = nullptr;
  vtkMatrix4x4* VolumeMatrix = nullptr;
  vtkPolyData* ProxyGeometry = nullptr;
  int Width = 256;
  int Height = 256;
  double SamplesPerVoxel = 8.0;
  bool AutomaticConvergence = false;
  double ConvergenceTolerance = 1e-4;
  double MaximumSamplesPerVoxel = 256.0;
  int VectorMode = NO_VECTOR_MODE;
  int VectorComponent = 0;
  int NumberOfThreads = 0;
  double TransferFunction2DUnitDistance = 0.0;
  vtkImageData* MaskInput = nullptr;
  int MaskType = 1;
  double MaskBlendFactor = 1.0;
  double LabelOpacityDistance = 1.0;
  double LastConvergenceRMSE = 0.0;
  double LastSamplesPerVoxel = 0.0;
  bool LastConverged = false;
  double LastRenderSeconds = 0.0;

private:
  vtkRaystageReferenceRenderer(const vtkRaystageReferenceRenderer&) = delete;
  void operator=(const vtkRaystageReferenceRenderer&) = delete;

  // The scalars to render, or null after reporting why not.
  vtkDataArray* SelectScalars(vtkImageData* image, vtkInformationVector** inputVector);

};

#endif
