/**
 * @class   vtkRaystageMapper
 * @brief   Ray traversal stage: a GPU volume mapper assembled from GLSL modules.
 *
 * Renders the point scalars of a vtkImageData (input port 0) by ray casting
 * between entry and exit points from an entry/exit provider (stage 2): by
 * default vtkRaystageBoxEntryExit, which computes them per ray for the box cut
 * to the cropping sub-volume and the tight hull of the visible blocks, or
 * vtkRaystageEntryExitPoints, which rasterises a proxy geometry connected to
 * input port 1 (a vtkRaystageProxyGeometry output). SetEntryExitProvider puts
 * another one in place.
 *
 * The fragment program is the skeleton shaders/raycast.glsl with one module
 * per slot, a record of vtkRaystageModules each, chosen by the modes of
 * vtkRaystageModes (this class's enums) or a registered module's Mode. Only
 * what the configuration needs is compiled in; the volume's shader-property
 * replacements apply on top, and a slot can take user GLSL (*Shader). A
 * program that does not compile is reported with its slot and line, and the
 * last good one keeps rendering.
 *
 * Colour and opacity come from the volume property (1D and 2D functions, unit
 * distance, isosurface values, material and the renderer's lights). Scalars:
 * a numeric point array of one component, a component or the magnitude of a
 * vector (VectorMode), or 2-4 components drawn together as VTK's stock GPU
 * ray caster draws them. Unsupported input is reported through vtkErrorMacro
 * and nothing is drawn. Planning, resources, drawing and the passes derived
 * from the frame live in vtkRaystageMapperInternals.
 *
 * It is a vtkGPUVolumeRayCastMapper: VTK's API drives the same properties
 * (vtkRaystageMapperSettings translates it). BlendMode and CompositingMode are
 * one setting (SetBlendMode chooses the compositing module, SetCompositingMode
 * sets the blend mode it corresponds to); UseJittering and Jittering are one;
 * the sampling follows whichever was set last: SamplingRate /
 * InteractiveSamplingRate, or VTK's SampleDistance, AutoAdjustSampleDistances
 * and LockSampleDistanceToInputSpacing (then the rate is the smallest spacing
 * over VTK's sample distance, computed as vtkOpenGLGPUVolumeRayCastMapper
 * computes it). A VTK setting Raystage cannot honour is warned about once.
 * The proxy geometry is input port PROXY_GEOMETRY_PORT (ports 1-9 are
 * vtkMultiVolume's).
 */
#ifndef vtkRaystageMapper_h
#define vtkRaystageMapper_h

#include "RaystageRenderingModule.h"    // for export macro
#include "vtkRaystageFrameStatistics.h" // for GetLastFrameStatistics
#include "vtkRaystageModes.h"           // for the modes
#include "vtkGPUVolumeRayCastMapper.h"

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkAlgorithmOutput;
class vtkDataArray;
class vtkImageData;
class vtkMultiProcessController;
class vtkPolyData;
class vtkRaystageEntryExitProvider;
class vtkTable;
class vtkVolumeProperty;
class vtkRaystageMapperInternals;
struct vtkRaystageFrameSettings;
class vtkRaystageMapperSettings;
class vtkRaystageSettingsTranslator;

class RAYSTAGERENDERING_EXPORT vtkRaystageMapper
  : public vtkGPUVolumeRayCastMapper
  , public vtkRaystageModes
{
public:
  static vtkRaystageMapper* New();
  vtkTypeMacro(vtkRaystageMapper, vtkGPUVolumeRayCastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The input port of the proxy geometry (after vtkGPUVolumeRayCastMapper's 10 volume ports).
  static constexpr int PROXY_GEOMETRY_PORT = 10;

  ///@{
  /**
   * VTK's vtkGPUVolumeRayCastMapper API acting on Raystage's properties (see
   * the class comment). BlendMode: COMPOSITE DVR, MAXIMUM_INTENSITY MIP,
   * MINIMUM_INTENSITY MINIP, AVERAGE_INTENSITY AVERAGE_STOCK, ADDITIVE
   * ADDITIVE_STOCK (VTK's definitions: grey levels of opacity x value),
   * ISOSURFACE ISO (the property's isosurface values); SLICE is warned about.
   */
  void SetBlendMode(int mode) override;
  void SetSampleDistance(float distance) override;
  void SetAutoAdjustSampleDistances(vtkTypeBool adjust) override;
  void SetLockSampleDistanceToInputSpacing(vtkTypeBool lock) override;
  /// Whether VTK's sample-distance settings choose the sampling rate (set last).
  bool GetSamplingFromSampleDistance() const;
  /// The samples per voxel of the last frame (from either API).
  double GetLastSamplingRate() const;
  /**
   * vtkGPUVolumeRayCastMapper's defaults, as a drop-in replacement of the stock
   * mapper has them (vtkRaystageObjectFactory's mappers): UseJittering off,
   * the sampling from VTK's SampleDistance settings, rays ended at opacity
   * 1 - 1/255, a 2D transfer function's alpha per the stock sample distance.
   */
  void UseStockDefaults();
  ///@}

  /// Raystage renders with OpenGL 3.2 core and 3D textures: 1 for an OpenGL window.
  int IsRenderSupported(vtkRenderWindow* window, vtkVolumeProperty* property) override;
  /// 1, 1, 1: volumes past the texture limits are bricked, never reduced.
  void GetReductionRatio(double ratio[3]) override;

  ///@{
  /// Samples per voxel along each ray (default 2; clamped to [0.01, 64]; NaN is refused).
  void SetSamplingRate(double rate);
  vtkGetMacro(SamplingRate, double);
  ///@}

  ///@{
  /**
   * Error-targeted sampling: the largest error, in 1/255 of the pixel's colour and
   * opacity, that the step lengths may add (the bench's RMSE unit against the
   * converged image; clamped to [0, 255]). 0 (the default) is off: the fixed
   * SamplingRate. Set, each block takes the longest steps whose quadrature error
   * bound (libraries/Core/ErrorTargetSteps.h) stays within its share of the target,
   * at most 16 samples per voxel where the bound asks for more, rays end at opacity
   * min(EarlyRayTermination, 1 - target / 4 / 255), and while the view is
   * interacted with the target is 4 x this (in place of InteractiveSamplingRate).
   * Kept for DVR with TransferFunction1D or PreIntegrated; other modes draw at
   * SamplingRate (said once).
   */
  vtkSetClampMacro(ErrorTarget, double, 0.0, 255.0);
  vtkGetMacro(ErrorTarget, double);
  ///@}

  ///@{
  /// A ray stops once its opacity reaches this (1: never; clamped to [0, 1]; NaN refused).
  void SetEarlyRayTermination(double threshold);
  vtkGetMacro(EarlyRayTermination, double);
  ///@}

  ///@{
  /// Write the window depth where the accumulated opacity first reaches DepthThreshold
  /// (DVR; default 0.5, clamped to [0, 1]) or of the hit (ISO, first hit); off by default.
  vtkSetMacro(WriteDepth, bool);
  vtkGetMacro(WriteDepth, bool);
  vtkBooleanMacro(WriteDepth, bool);
  void SetDepthThreshold(double threshold);
  vtkGetMacro(DepthThreshold, double);
  ///@}

  ///@{
  /**
   * Random per-pixel offset of the sample lattice (default on): where a sharp
   * opacity feature or a camera inside the volume would draw wood-grain bands
   * and rings, neighbouring rays sample at different places and the error is
   * fine noise instead. The first and last samples of the ray's line through
   * the box stand for the part of the box before and after them, so a
   * smooth volume is drawn as accurately as on the midpoint lattice (Jittering
   * off: every sample at the middle of its step, the default before issue 24).
   */
  /// The same setting as vtkGPUVolumeRayCastMapper's UseJittering.
  void SetJittering(bool jitter) { this->SetUseJittering(jitter); }
  bool GetJittering() { return this->UseJittering != 0; }
  vtkBooleanMacro(Jittering, bool);
  ///@}

  ///@{
  /// Which image to show: the composited volume or an intermediate stage.
  vtkSetClampMacro(DebugOutput, int, FINAL, SAMPLE_COUNT);
  vtkGetMacro(DebugOutput, int);
  ///@}

  ///@{
  /// Skip 8^3 blocks invisible under the transfer function (exact: the image is the same),
  /// where the compositing ignores invisible samples and the classification has a block rule.
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);
  ///@}

  ///@{
  /// Samples per voxel while the render window's desired update rate is at least
  /// InteractiveUpdateRate (rates clamped to [0.01, 64], the update rate to [0, 1000]).
  void SetInteractiveSamplingRate(double rate);
  vtkGetMacro(InteractiveSamplingRate, double);
  void SetInteractiveUpdateRate(double rate);
  vtkGetMacro(InteractiveUpdateRate, double);
  ///@}

  ///@{
  /// Run the statistics pass after each frame (ray and sample counts; costs a second pass).
  vtkSetMacro(CollectStatistics, bool);
  vtkGetMacro(CollectStatistics, bool);
  vtkBooleanMacro(CollectStatistics, bool);
  ///@}

  ///@{
  /// MiB the volume may take as one 3D texture (0: half the video memory the driver tells,
  /// else 512); past it or GL_MAX_3D_TEXTURE_SIZE, bricks in an atlas, the visible ones
  /// resident. MaximumBrickSize: cells per brick and axis at most, bricking forced (0: none).
  vtkSetClampMacro(MaximumTextureMemory, int, 0, 1 << 22);
  vtkGetMacro(MaximumTextureMemory, int);
  vtkSetClampMacro(MaximumBrickSize, int, 0, 4096);
  vtkGetMacro(MaximumBrickSize, int);
  ///@}

  /// The last frame's statistics.
  const vtkRaystageFrameStatistics& GetLastFrameStatistics() const;

  ///@{
  /// The ray-traversal modules: the enums, or the Mode of a module added with
  /// vtkRaystageModules::Register. A mode no module of the slot has is refused.
  /// With ShadingMode SHADING_NONE the property's Shade (ShadeOn) lights DVR and
  /// ISO with STOCK: VTK's stock lighting, as vtkOpenGLGPUVolumeRayCastMapper's.
  void SetGradientMode(int mode);
  vtkGetMacro(GradientMode, int);
  void SetClassificationMode(int mode);
  vtkGetMacro(ClassificationMode, int);
  void SetShadingMode(int mode);
  vtkGetMacro(ShadingMode, int);
  void SetCompositingMode(int mode);
  vtkGetMacro(CompositingMode, int);
  ///@}

  ///@{
  /**
   * The length a 2D transfer function's opacities (TransferFunction2D) are
   * per. OPACITY_PER_UNIT_DISTANCE (the default): the property's scalar
   * opacity unit distance, as the 1D function's. OPACITY_PER_STOCK_SAMPLE:
   * the sample distance of ParaView's stock Volume at a still render,
   * vtkVolumeMapper::SpacingAdjustedSampleDistance of the input's spacing and
   * whole extent (half the mean spacing, less below 100 voxels an axis).
   * VTK's stock GPU ray caster does not correct a 2D function's opacities for
   * its sample distance (each sample takes the texel's alpha), so this is
   * what a box's alpha means in ParaView's Volume; the Raystage
   * representation uses it (issue 24). Either way the image converges with
   * the sampling rate.
   */
  enum TransferFunction2DOpacityType
  {
    OPACITY_PER_UNIT_DISTANCE = 0,
    OPACITY_PER_STOCK_SAMPLE = 1
  };
  vtkSetClampMacro(TransferFunction2DOpacity, int, OPACITY_PER_UNIT_DISTANCE,
    OPACITY_PER_STOCK_SAMPLE);
  vtkGetMacro(TransferFunction2DOpacity, int);
  /// The length the 2D function's opacities are per for the current input (world units).
  double GetTransferFunction2DUnitDistance(vtkVolumeProperty* property);
  ///@}

  ///@{
  /// The 3-component point array the PRECOMPUTED gradient reads (default "Gradient").
  vtkSetStringMacro(GradientArrayName);
  vtkGetStringMacro(GradientArrayName);
  ///@}

  ///@{
  /// User GLSL in place of a slot's module (nullptr or empty: the built-in
  /// module); it must define what the slot's contract in shaders/raycast.glsl says.
  vtkSetStringMacro(GradientShader);
  vtkGetStringMacro(GradientShader);
  vtkSetStringMacro(ClassificationShader);
  vtkGetStringMacro(ClassificationShader);
  vtkSetStringMacro(ShadingShader);
  vtkGetStringMacro(ShadingShader);
  vtkSetStringMacro(CompositingShader);
  vtkGetStringMacro(CompositingShader);
  ///@}

  ///@{
  /// How a multi-component array becomes one scalar (not read for 2 or 4 dependent ones).
  vtkSetClampMacro(VectorMode, int, NO_VECTOR_MODE, COMPONENT);
  vtkGetMacro(VectorMode, int);
  vtkSetClampMacro(VectorComponent, int, 0, 3);
  vtkGetMacro(VectorComponent, int);
  ///@}

  ///@{
  /// Pieces on several ranks (composited by ParaView's IceT): with more than one process
  /// every rank renders every frame, the range is shared, non-"over" modes combine here.
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController();
  ///@}

  ///@{
  /// The whole dataset's extent (the sample lattice is laid over it) and this
  /// piece's own part of the input (the rest are ghost layers), in the input's
  /// index space. Unset (empty extents): the input's own extent.
  vtkSetVector6Macro(WholeExtent, int);
  vtkGetVector6Macro(WholeExtent, int);
  vtkSetVector6Macro(OwnedExtent, int);
  vtkGetVector6Macro(OwnedExtent, int);
  ///@}

  ///@{
  /// The proxy geometry (input port 1): a vtkRaystageProxyGeometry output.
  void SetProxyGeometryConnection(vtkAlgorithmOutput* output);
  void SetProxyGeometryData(vtkPolyData* proxy);
  ///@}

  ///@{
  /// Stage 2: where rays enter and leave (nullptr, the default: automatic).
  void SetEntryExitProvider(vtkRaystageEntryExitProvider* provider);
  vtkRaystageEntryExitProvider* GetEntryExitProvider();
  /// The provider the last frame used.
  vtkRaystageEntryExitProvider* GetLastEntryExitProvider();
  ///@}

  /// The ray-traversal fragment shader of the last render, as compiled.
  const std::string& GetFragmentShaderSource() const;
  /// Ray-traversal programs built (compiled) so far, failed ones included.
  int GetNumberOfProgramBuilds() const;
  /// Ray-traversal programs in the cache.
  int GetNumberOfCachedPrograms() const;
  ///@{
  /// Programs the cache keeps at most (least recently used first out; default 16).
  void SetProgramCacheCapacity(int capacity);
  int GetProgramCacheCapacity() const;
  ///@}

  /// Traces one render window pixel (origin bottom left) at the next render: every sample
  /// of its ray (columns: vtkRaystageRayTrace.h). One request, one trace.
  void TracePixel(int x, int y);
  /// The trace of the last request (nullptr before one).
  vtkTable* GetLastRayTrace();

  /// Asks the next render to also draw every stage (StageType) off screen into float
  /// targets (each rank its own piece); the frame is unchanged. One request, one capture.
  void CaptureStages();
  /// Whether a capture is requested for the next render.
  bool IsStageCapturePending() const;
  /// The last captured stage: viewport-sized, point array "RGBA" (float, row 0 = bottom).
  vtkImageData* GetStageImage(int stage);
  /// Stable short name ("proxy_geometry", "entry_points", ...); nullptr out of range.
  static const char* GetStageName(int stage);
  /// Increases with each completed capture (the inspector refreshes when it changes).
  int GetStageCaptureCount() const;

  /// vtkGPUVolumeRayCastMapper's Render: events, the render time, then GPURender.
  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  /// Raystage's frame.
  void GPURender(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  /// The input's bounds; non-finite ones (NaN/Inf spacing or origin) are reported.
  double* GetBounds() VTK_SIZEHINT(6) override;
  using Superclass::GetBounds;

protected:
  friend class vtkRaystageMapperSettings;

  vtkRaystageMapper();
  ~vtkRaystageMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  /// vtkGPUVolumeRayCastMapper's AMR interface: not supported (an error).
  void PreRender(vtkRenderer*, vtkVolume*, double bounds[6], double range[2], int components,
    unsigned int levels) override;
  void RenderBlock(vtkRenderer*, vtkVolume*, unsigned int level) override;
  void PostRender(vtkRenderer*, int components) override;

  /// The input image (its pipeline updated), or nullptr after saying why.
  vtkImageData* GetInputImage();
  /// The scalars to render, or nullptr after saying why; sets the components drawn together.
  vtkDataArray* SelectScalars(vtkImageData* image, vtkVolumeProperty* property);
  /// Whether a slot has a module of that mode (else an error is reported).
  bool HasModule(int slot, int mode);
  /// `value` clamped to [lo, hi] into `member` (Modified if it changed); NaN is refused.
  void SetFiniteClamped(const char* name, double value, double lo, double hi, double& member);

  double SamplingRate = 2.0;
  double EarlyRayTermination = 0.99;
  double ErrorTarget = 0.0;
  bool WriteDepth = false;
  double DepthThreshold = 0.5;
  int DebugOutput = FINAL;
  bool EmptySpaceSkipping = true;
  bool CollectStatistics = false;
  double InteractiveSamplingRate = 1.0;
  double InteractiveUpdateRate = 1.0;
  int MaximumTextureMemory = 0;
  int MaximumBrickSize = 0;
  int GradientMode = CENTRAL_DIFFERENCE;
  int ClassificationMode = TRANSFER_FUNCTION_1D;
  int TransferFunction2DOpacity = OPACITY_PER_UNIT_DISTANCE;
  int ShadingMode = SHADING_NONE;
  int CompositingMode = DVR;
  char* GradientArrayName = nullptr;
  char* GradientShader = nullptr;
  char* ClassificationShader = nullptr;
  char* ShadingShader = nullptr;
  char* CompositingShader = nullptr;
  int VectorMode = NO_VECTOR_MODE;
  int VectorComponent = 0;
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  int OwnedExtent[6] = { 0, -1, 0, -1, 0, -1 };
  std::unique_ptr<vtkRaystageMapperInternals> Internals;
  std::unique_ptr<vtkRaystageSettingsTranslator> Settings; ///< a vtkRaystageMapperSettings

private:
  vtkRaystageMapper(const vtkRaystageMapper&) = delete;
  void operator=(const vtkRaystageMapper&) = delete;
};

#endif
