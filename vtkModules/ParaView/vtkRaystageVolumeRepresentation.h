/**
 * @class   vtkRaystageVolumeRepresentation
 * @brief   ParaView's "Raystage" representation of image data: the volume
 *          representation with vtkRaystageMapper as its mapper.
 *
 * Everything ParaView's volume representation has (lookup table, scalar
 * opacity function and unit distance, array selection, Ambient / Diffuse /
 * Specular / SpecularPower, IsosurfaceValues, TransferFunction2D, ...) is
 * reused as is: it fills the vtkVolumeProperty that vtkRaystageMapper reads.
 * The mapper's own settings (sampling, the ray-traversal modules, the per-slot
 * GLSL overrides) are forwarded. The volume representation's BlendMode does
 * not apply: CompositingMode is Raystage's switch (ParaView's panel hides
 * BlendMode and Shade for Raystage). Shade, set on the Volume representation or
 * from a script, lights DVR and ISO with VTK's stock model (the mapper's Stock
 * shading, chosen while ShadingMode is None), with the display's Ambient,
 * Diffuse, Specular, SpecularPower and the view's lights. Input port 1 takes
 * an optional proxy geometry (a RaystageProxyGeometry output from the pipeline
 * browser).
 *
 * Settings of the volume representation that Raystage does not read are
 * reported once each, with a warning naming what to use instead, when a
 * render finds them set (BlendMode, VolumeAnisotropy, a second array
 * for the 2D transfer function, global illumination); the warning comes again
 * only after the setting was cleared and set anew. A display without a colour
 * array (Solid Color) draws nothing and says so once. Cropping (UseCropping,
 * CroppingOrigin, CroppingScale), the unit distance, the lighting
 * coefficients and IsosurfaceValues are read.
 *
 * The separate opacity array (UseSeparateOpacityArray, OpacityArrayName,
 * OpacityComponent) works as in Volume: the superclass appends the colour
 * array's component (or magnitude) and the opacity array's as the
 * 2-component "<colour>_and_opacity" array, selects it and turns the
 * property's IndependentComponents off, and the mapper draws it as
 * luminance-alpha (colour map of component 0, opacity function of component
 * 1, in the opacity array's data units). On several ranks the piece kept with
 * its ghost layers gets the same array.
 *
 * The proxy geometry goes to the mapper through the view's data delivery, as
 * the image does: each process hands the view its proxy as an extra piece
 * (ProxyGeometryPiece, beside the superclass's image and outline pieces) and
 * the mapper reads the delivered piece. The proxy is moved exactly as the
 * image: every rendering rank gets the proxy made from the same piece of the
 * image it renders, so its TextureCoordinates (texture space of that piece)
 * match the image the rank's mapper ray casts. (Delivering it to all
 * processes instead would give each rank every piece's proxy in the wrong
 * texture space.) ParaView 5.11 does not deliver image data to a separate
 * render server, so, as for its own Volume, that configuration is not covered.
 *
 * @sa vtkSMRaystageVolumeRepresentationProxy
 */
#ifndef vtkRaystageVolumeRepresentation_h
#define vtkRaystageVolumeRepresentation_h

#include "RaystageParaViewModule.h" // for export macro
#include "vtkImageVolumeRepresentation.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkWeakPointer.h"  // for vtkWeakPointer

#include <set>    // for std::set
#include <string> // for std::string

class vtkImageData;
class vtkMultiProcessController;
class vtkPolyData;
class vtkRaystageMapper;
class vtkRenderer;
class vtkView;

class RAYSTAGEPARAVIEW_EXPORT vtkRaystageVolumeRepresentation : public vtkImageVolumeRepresentation
{
public:
  static vtkRaystageVolumeRepresentation* New();
  vtkTypeMacro(vtkRaystageVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Forwarded to vtkRaystageMapper.
  void SetSamplingRate(double rate);
  void SetEarlyRayTermination(double threshold);
  void SetWriteDepth(bool write);
  void SetDepthThreshold(double threshold);
  void SetJittering(bool jitter);
  void SetDebugOutput(int output);
  ///@}

  ///@{
  /// The ray-traversal modules, forwarded to vtkRaystageMapper (see its enums).
  void SetGradientMode(int mode);
  void SetClassificationMode(int mode);
  void SetShadingMode(int mode);
  void SetCompositingMode(int mode);
  void SetGradientArrayName(const char* name);
  ///@}

  ///@{
  /**
   * Per-slot GLSL overrides, forwarded to vtkRaystageMapper (empty: the
   * built-in module).
   */
  void SetGradientShader(const char* text);
  void SetClassificationShader(const char* text);
  void SetShadingShader(const char* text);
  void SetCompositingShader(const char* text);
  ///@}

  ///@{
  /**
   * The volume representation's global-illumination settings, which only its
   * smart mapper reads: kept to be reported when set (see the class comment).
   */
  void SetGlobalIlluminationReach(float reach);
  void SetVolumetricScatteringBlending(float blending);
  ///@}

  /**
   * The volume representation's BlendMode, kept here to be reported when set:
   * not forwarded, since the mapper's BlendMode would choose its compositing
   * module, which is the display's CompositingMode (RaystageCompositingMode).
   */
  void SetBlendMode(int mode);

  ///@{
  /// Speed features, forwarded to vtkRaystageMapper.
  void SetEmptySpaceSkipping(bool skip);
  void SetInteractiveSamplingRate(double rate);
  void SetCollectStatistics(bool collect);
  ///@}

  /**
   * The mapper's last frame statistics as "key=value" lines (see
   * vtkRaystageFrameStatistics). Valid until the next call.
   */
  const char* GetFrameStatistics();

  /**
   * The ray-traversal fragment shader of the mapper's last render, as compiled
   * (empty before the first render). Valid until the next render.
   */
  const char* GetFragmentShaderSource();

  /**
   * Requests the GPU ray trace of pixel (x, y) of the view's render window
   * (origin bottom left) at the next render (vtkRaystageMapper::TracePixel);
   * negative coordinates request nothing.
   */
  void TracePixel(int x, int y);

  /**
   * The last ray trace (vtkRaystageMapper::GetLastRayTrace) as CSV: a header
   * row of column names, one row per sample, then one "# name=value" line per
   * field (EndReason, StepsSkipped, FinalRGBA, ...). Empty before a trace.
   * Valid until the next call.
   */
  const char* GetLastRayTrace();

  /// The mapper that renders this representation.
  vtkRaystageMapper* GetRaystageMapper();

  /**
   * Asks the next render to capture every stage of the frame as float images
   * (vtkRaystageMapper::CaptureStages); ParaView renders on the server, so the
   * images are the server's mapper's. On several ranks each rank captures its own piece.
   */
  void CaptureStages();

  ///@{
  /**
   * After each capture, the stages are written as <dir>/<name>.exr (float
   * RGBA) and <dir>/<name>.png (raystage_toolkit::WriteStages; on several
   * ranks, rank r > 0 writes into <dir>/rank<r>); "" (the default): nothing
   * is written. A folder that cannot be written is reported with an error.
   */
  void SetStageExportDirectory(const char* dir);
  const char* GetStageExportDirectory() const { return this->StageExportDirectory.c_str(); }
  ///@}

  /// Completed captures of the mapper (vtkRaystageMapper::GetStageCaptureCount).
  int GetStageCaptureCount();

  ///@{
  /// Observes the view's renderer, to write a capture's files when its render ends.
  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;
  ///@}

  /**
   * Besides the superclass's passes: REQUEST_UPDATE gives the view this
   * process's proxy geometry as piece ProxyGeometryPiece; REQUEST_RENDER
   * connects the delivered piece to the mapper's proxy-geometry port.
   */
  int ProcessViewRequest(vtkInformationRequestKey* request_type, vtkInformation* inInfo,
    vtkInformation* outInfo) override;

  /**
   * The view's piece index of the proxy geometry; the superclass uses 0 for
   * the image and 1 for its outline.
   */
  static constexpr int ProxyGeometryPiece = 2;

protected:
  vtkRaystageVolumeRepresentation();
  ~vtkRaystageVolumeRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// On several ranks, one ghost level more than asked for (gradients at shared faces).
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  /// Delivers the piece with its ghost layers, noting its own extent for the mapper.
  void KeepGhostLayers(vtkImageData* input);

  /// The ranks whose pieces are not empty (collective, at each data update).
  void FindRanksWithData();

  int OwnedExtent[6] = { 0, -1, 0, -1, 0, -1 }; // the piece without ghost layers
  /// The ranks with data when there are two or more of them (the mapper's controller), else nullptr.
  vtkSmartPointer<vtkMultiProcessController> RanksWithData;
  void UpdateMapperParameters() override;

  /**
   * This process's proxy geometry for the view: a shallow copy of input port
   * 1, or an empty polydata where there is none (no proxy connected, or a
   * process without data). Never null, so every process takes part in the
   * delivery.
   */
  vtkSmartPointer<vtkPolyData> ProxyPiece;

  std::string FrameStatisticsText; // what GetFrameStatistics returns
  std::string LastRayTraceText;    // what GetLastRayTrace returns

  /// The renderer's EndEvent: writes a new capture's files (StageExportDirectory).
  void WriteCapturedStages();
  std::string StageExportDirectory;
  int WrittenCaptureCount = 0;                  // the capture the files are of
  vtkWeakPointer<vtkRenderer> ObservedRenderer; // whose EndEvent calls WriteCapturedStages
  unsigned long RendererObserver = 0;

  /**
   * Warns once about each shared setting that is set but not read, and about
   * a missing colour array; called at every render.
   */
  void ReportIgnoredSettings();
  /// Reported once: MapScalars off for an array of neither 2 nor 4 components.
  void ReportUnmappedComponents();
  /**
   * Reported once: an integral multi-component array coloured by its magnitude
   * past the type's maximum, which ParaView's Volume wraps and Raystage does not.
   */
  void ReportWrappedMagnitude();
  /**
   * Warns with `message` the first time `set` is true for `key`; forgets the
   * key when `set` is false, so that setting it again warns again.
   */
  void ReportOnce(const std::string& key, bool set, const char* message);

  std::set<std::string> Reported;       // keys of the settings warned about
  float GlobalIlluminationReach = 0;    // not read by Raystage
  float VolumetricScatteringBlending = 0; // not read by Raystage
  int BlendMode = 0;                      // not read by Raystage (vtkVolumeMapper's COMPOSITE)

private:
  vtkRaystageVolumeRepresentation(const vtkRaystageVolumeRepresentation&) = delete;
  void operator=(const vtkRaystageVolumeRepresentation&) = delete;
};

#endif
