/**
 * @class   vtkRaystageMapper
 * @brief   Ray traversal stage: a GPU volume mapper assembled from GLSL modules.
 *
 * Renders the point scalars of a vtkImageData (input port 0) by ray casting
 * between entry and exit points from an entry/exit provider (stage 2, a
 * vtkRaystageEntryExitProvider): by default vtkRaystageEntryExitPoints, which
 * rasterises a proxy geometry connected to input port 1 (the output of
 * vtkRaystageProxyGeometry), or else vtkRaystageBoxEntryExit, which computes
 * entry and exit per ray for the box cut to the cropping sub-volume and the
 * tight hull of the visible blocks, with no render passes or targets.
 * SetEntryExitProvider puts another one in place.
 *
 * The fragment program is the skeleton shaders/raycast.glsl with one module per
 * slot: ray start, gradient (GradientMode), classification (ClassificationMode),
 * shading (ShadingMode), compositing (CompositingMode), skipping, statistics,
 * output (DebugOutput) and entry/exit. Each module is a record of
 * vtkRaystageModules (its file, what it needs and allows); a mode is the
 * record's Mode, so modules registered at run time can be chosen too.
 * Only what the configuration needs is compiled in: a gradient only for
 * shading, 2D classification and the first-hit normal; shading only for the
 * compositing modes that shade (DVR, ISO, MIDA); early ray termination only in
 * the compositing modes that allow it. The volume's vtkOpenGLShaderProperty
 * fragment replacements are applied on top, and each slot's module can be
 * replaced by user GLSL (GradientShader, ClassificationShader, ShadingShader,
 * CompositingShader). Programs are cached by their text (at most
 * ProgramCacheCapacity, least recently used first out): returning to a used
 * configuration compiles nothing (GetNumberOfProgramBuilds counts builds). A
 * program that does not compile is reported with the slot and the line within
 * the module, and the last program that compiled keeps rendering.
 *
 * Colour and opacity come from the volume property: the 1D colour/opacity
 * transfer function with ParaView's scalar opacity unit distance, its 2D
 * transfer function (vtkVolumeProperty::SetTransferFunction2D), its
 * isosurface values (ISO), and Ambient, Diffuse, Specular, SpecularPower with
 * the renderer's lights (as directional lights) for shading.
 * Scalars: any numeric point array with one component, or one component or the
 * magnitude of a multi-component array (VectorMode). Several components are
 * drawn together as VTK's stock GPU ray caster draws them (their own
 * classification modules, chosen from the input and the property): with the
 * property's IndependentComponents off, 4 components as direct RGBA (colour
 * = components 0-2, opacity = the opacity function of component 3) and 2 as
 * luminance-alpha (colour function of component 0, opacity function of
 * component 1), whatever the vector mode; with IndependentComponents on and
 * no vector mode, 2 to 4 components each through its own colour and opacity
 * functions, unit distance and component weight, mixed as stock mixes them.
 * Shading takes the gradient of component 0 (stock's for dependent
 * components; stock lights each independent component by its own gradient).
 * These volumes are not bricked, not empty-space skipped and not composited
 * across ranks with a shared range. Unsupported input (cell data, bit arrays,
 * empty or 2D images, other vectors without a mode) is reported through
 * vtkErrorMacro and nothing is drawn.
 */
#ifndef vtkRaystageMapper_h
#define vtkRaystageMapper_h

#include "RaystageRenderingModule.h" // for export macro
#include "vtkRaystageModules.h"      // for vtkRaystagePieceCombine
#include "vtkNew.h"                  // for vtkNew
#include "vtkSmartPointer.h"         // for vtkSmartPointer
#include "vtkVolumeMapper.h"

#include <functional> // for std::function
#include <memory>     // for std::unique_ptr
#include <string> // for std::string

class vtkAlgorithmOutput;
class vtkDataArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkOpenGLRenderTimer;
class vtkOpenGLRenderWindow;
class vtkPolyData;
class vtkRaystageBoxEntryExit;
class vtkRaystageEmptySpace;
class vtkRaystageEntryExitPoints;
class vtkRaystageEntryExitProvider;
class vtkRaystageProgramCache;
class vtkRaystageResourceSet;
class vtkRaystageProxyGeometry;
class vtkRaystageProxySource;
class vtkRaystageStatisticsPass;
class vtkRaystageStageCapture;
class vtkRaystageRayTrace;
struct vtkRaystageSharedRanges;
class vtkTable;
class vtkVolumeProperty;
class vtkRaystagePieceCompositor;
class vtkMultiProcessController;
class vtkShaderProgram;
struct vtkRaystageFramePlan;
struct vtkRaystageModule;
struct vtkRaystageShaderConfiguration;

/**
 * @brief What the last frame cost, and what the lazy passes saved
 * (vtkRaystageMapper::GetLastFrameStatistics).
 *
 * Ray and sample counts come from a separate statistics pass, run only while
 * CollectStatistics is on; the GPU times from timer queries of the frame
 * before (they are read without waiting). Counters are totals since the
 * mapper was made.
 */
struct vtkRaystageFrameStatistics
{
  vtkIdType RaysCast = 0;                ///< pixels whose ray met the volume
  vtkIdType SamplesTaken = 0;            ///< ray samples composited
  vtkIdType SamplesInNonEmptyBlocks = 0; ///< of those, in blocks that can be visible
  vtkIdType TextureSamples = 0;          ///< volume texture reads, gradients included
  double EntryExitMilliseconds = -1;     ///< GPU time of the entry/exit passes (-1: not known)
  double RayTraversalMilliseconds = -1;  ///< GPU time of the ray-traversal pass
  double SamplingRate = 0;               ///< samples per voxel used (interactive or still)
  bool Interactive = false;              ///< the frame was rendered at InteractiveSamplingRate
  bool EntryExitRedrawn = false;         ///< this frame redrew the entry/exit textures
  bool EmptySpaceSkipped = false;        ///< this frame skipped empty blocks
  double EmptyBlockFraction = 0;         ///< blocks empty under the current classification
  vtkIdType ResidentTextureBytes = 0;    ///< volume texture bytes held (atlas + page table when bricked; this rank's piece)
  int Bricks = 0;                        ///< bricks the volume is cut into (1: one texture)
  int ResidentBricks = 0;                ///< of those, held as texture
  vtkIdType TextureBytesAllRanks = 0;    ///< ResidentTextureBytes summed over the ranks
  vtkIdType TextureBytesLargestRank = 0; ///< the largest rank's ResidentTextureBytes
  int EntryExitRenders = 0;              ///< totals since construction
  int VolumeUploads = 0;
  int TransferFunctionUploads = 0;
  int OccupancyUpdates = 0;
};

class RAYSTAGERENDERING_EXPORT vtkRaystageMapper : public vtkVolumeMapper
{
public:
  static vtkRaystageMapper* New();
  vtkTypeMacro(vtkRaystageMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum DebugOutputType
  {
    FINAL = 0,
    ENTRY_POINTS = 1,
    EXIT_POINTS = 2,
    RAY_LENGTH = 3,
    SAMPLE_COUNT = 4 ///< samples taken per ray, as a heat map
  };

  enum GradientModeType
  {
    GRADIENT_NONE = 0,       ///< no gradient: shading and 2D classification fall back to central
    FORWARD_DIFFERENCE = 1,  ///< one-sided, 3 extra samples
    BACKWARD_DIFFERENCE = 2, ///< one-sided, 3 extra samples
    CENTRAL_DIFFERENCE = 3,  ///< 6 extra samples (default)
    SOBEL = 4,               ///< 3D Sobel operator, 26 extra samples, smoother
    PRECOMPUTED = 5          ///< the GradientArrayName point array (RaystageGradient)
  };

  enum ClassificationModeType
  {
    INTENSITY = 0,            ///< no transfer function: grey level and opacity = value
    TRANSFER_FUNCTION_1D = 1, ///< colour and scalar opacity of the value (default)
    TRANSFER_FUNCTION_2D = 2, ///< value x gradient magnitude, the property's 2D function
    PRE_INTEGRATED = 3        ///< 1D, integrated between samples
  };

  enum ShadingModeType
  {
    SHADING_NONE = 0, ///< emission only (default)
    LAMBERT = 1,
    PHONG = 2,
    BLINN_PHONG = 3
  };

  enum CompositingModeType
  {
    DVR = 0, ///< emission-absorption, front to back (default)
    MIP = 1,
    MINIP = 2,
    AVERAGE = 3,
    ADDITIVE = 4,
    ISO = 5,              ///< the property's isosurface values, bisection-refined, shaded
    FIRST_HIT_POINT = 6,  ///< texture coordinate of the first non-transparent sample
    FIRST_HIT_NORMAL = 7, ///< normal there
    MIDA = 8              ///< maximum intensity difference accumulation
  };

  enum VectorModeType
  {
    NO_VECTOR_MODE = -1, ///< one component, or 2-4 independent ones drawn together
    MAGNITUDE = 0,       ///< same values as vtkScalarsToColors::MAGNITUDE
    COMPONENT = 1        ///< same values as vtkScalarsToColors::COMPONENT
  };

  ///@{
  /// Samples per voxel along each ray (default 2; clamped to [0.01, 64]; NaN is refused).
  void SetSamplingRate(double rate);
  vtkGetMacro(SamplingRate, double);
  ///@}

  ///@{
  /// A ray stops once its opacity reaches this threshold; 1 disables early termination
  /// (clamped to [0, 1]; NaN is refused).
  void SetEarlyRayTermination(double threshold);
  vtkGetMacro(EarlyRayTermination, double);
  ///@}

  ///@{
  /**
   * Write depth (off by default, like VTK's stock GPU ray caster): the volume's
   * pixels get the window depth where the accumulated opacity first reaches
   * DepthThreshold (DVR, within the step), or of the hit (FirstHitPoint,
   * FirstHitNormal; ISO: the first surface at which the opacity passes the
   * threshold). Pixels where it never does keep the depth they had. Geometry
   * drawn after the volume (a later renderer layer that preserves the depth
   * buffer, annotations) is then hidden behind it. Other compositing modes
   * (MIP, MinIP, Average, Additive, MIDA), debug outputs and pieces combined
   * across ranks by a rule other than "over" write no depth.
   */
  vtkSetMacro(WriteDepth, bool);
  vtkGetMacro(WriteDepth, bool);
  vtkBooleanMacro(WriteDepth, bool);
  ///@}

  ///@{
  /**
   * The accumulated opacity that counts as the volume's surface for WriteDepth
   * (default 0.5: geometry behind is hidden where at least half of it would be,
   * so the visibility error is at most one half either way; clamped to [0, 1];
   * NaN is refused). A threshold above EarlyRayTermination is never reached.
   */
  void SetDepthThreshold(double threshold);
  vtkGetMacro(DepthThreshold, double);
  ///@}

  ///@{
  /// Random per-pixel offset of the first sample (turns banding into noise).
  vtkSetMacro(Jittering, bool);
  vtkGetMacro(Jittering, bool);
  vtkBooleanMacro(Jittering, bool);
  ///@}

  ///@{
  /// Which image to show: the composited volume or an intermediate stage.
  vtkSetClampMacro(DebugOutput, int, FINAL, SAMPLE_COUNT);
  vtkGetMacro(DebugOutput, int);
  ///@}

  ///@{
  /**
   * Skip whole blocks of 8^3 voxels that cannot be visible under the current
   * transfer function, along each ray and by a tight proxy around the others
   * (when no proxy is connected). Exact: the image is the same with it off.
   * Used for DVR, Additive and the first-hit modes (1D, pre-integrated and
   * intensity classification, and 2D with central-difference gradients); MIP,
   * MinIP, Average, ISO and MIDA read invisible samples too, so they always
   * sample every step.
   */
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);
  ///@}

  ///@{
  /**
   * Samples per voxel while the view is interacted with (the render window's
   * desired update rate is at least InteractiveUpdateRate); SamplingRate otherwise.
   */
  void SetInteractiveSamplingRate(double rate); ///< clamped to [0.01, 64]; NaN is refused
  vtkGetMacro(InteractiveSamplingRate, double);
  void SetInteractiveUpdateRate(double rate); ///< clamped to [0, 1000]; NaN is refused
  vtkGetMacro(InteractiveUpdateRate, double);
  ///@}

  ///@{
  /// Run the statistics pass after each frame (ray and sample counts; costs a second pass).
  vtkSetMacro(CollectStatistics, bool);
  vtkGetMacro(CollectStatistics, bool);
  vtkBooleanMacro(CollectStatistics, bool);
  ///@}

  ///@{
  /**
   * The memory the volume may take as one 3D texture, in MiB (0, the default:
   * automatic). Past it, or past GL_MAX_3D_TEXTURE_SIZE on an axis, the volume
   * is cut into bricks (raystage::BrickLayout) in an atlas with a page table,
   * and only the bricks near blocks visible under the current classification
   * are resident where the frame skips empty space (every brick otherwise:
   * MIP, MinIP, Average, ISO, MIDA, pre-integration and overrides read
   * invisible samples). Automatic: half of the dedicated video memory where the
   * driver tells it (GL_NVX_gpu_memory_info, GL_ATI_meminfo), else 512 MiB
   * (Mesa, Intel and llvmpipe tell nothing; a volume under that stays one
   * texture, the fastest to sample).
   */
  vtkSetClampMacro(MaximumTextureMemory, int, 0, 1 << 22);
  vtkGetMacro(MaximumTextureMemory, int);
  ///@}

  ///@{
  /// Cells per brick and axis to use at most, and bricking forced (tests); 0 (the default): none.
  vtkSetClampMacro(MaximumBrickSize, int, 0, 4096);
  vtkGetMacro(MaximumBrickSize, int);
  ///@}

  /// The last frame's statistics.
  const vtkRaystageFrameStatistics& GetLastFrameStatistics() const { return this->Statistics; }

  ///@{
  /**
   * The ray-traversal modules: the enums, or the Mode of a module added with
   * vtkRaystageModules::Register. A mode no module of the slot has is refused
   * with an error (the setting stays).
   */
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
  /// The 3-component point array the PRECOMPUTED gradient reads (default "Gradient").
  vtkSetStringMacro(GradientArrayName);
  vtkGetStringMacro(GradientArrayName);
  ///@}

  ///@{
  /**
   * User GLSL in place of a slot's module (nullptr or empty: the built-in
   * module). It must define what the slot's contract in shaders/raycast.glsl
   * says. A change rebuilds the program at the next render; text that does not
   * compile is reported with its line and the last good program keeps rendering.
   */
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
  /**
   * Pieces on several ranks. The controller of the ranks that each ray cast one
   * piece of the dataset and whose images are composited front to back
   * (ParaView's IceT): with more than one process, the mapper shares one data
   * range and, for the compositing modes whose pieces do not composite "over"
   * (MIP, MinIP, Average, Additive), combines the ranks' ray accumulators itself
   * (vtkRaystagePieceCompositor). Then every rank must render every frame, with
   * or without data. nullptr (the default): this image is the whole dataset.
   */
  void SetController(vtkMultiProcessController* controller);
  vtkMultiProcessController* GetController();
  ///@}

  ///@{
  /**
   * The extent of the whole dataset the input image is a piece of, in the
   * input's index space: the sample lattice is laid over it, so pieces on
   * several ranks take exactly the samples the whole would, and faces inside it
   * are known to continue in another piece. Unset (the default, an empty
   * extent): the input's own extent.
   */
  vtkSetVector6Macro(WholeExtent, int);
  vtkGetVector6Macro(WholeExtent, int);
  ///@}

  ///@{
  /**
   * The part of the input image that is this piece's own, in its index space;
   * the rest are ghost layers of neighbouring pieces, read by gradients and
   * interpolation but not ray cast. Unset (the default, an empty extent): the
   * whole input.
   */
  vtkSetVector6Macro(OwnedExtent, int);
  vtkGetVector6Macro(OwnedExtent, int);
  ///@}

  ///@{
  /// The proxy geometry (input port 1): a vtkRaystageProxyGeometry output.
  void SetProxyGeometryConnection(vtkAlgorithmOutput* output);
  void SetProxyGeometryData(vtkPolyData* proxy);
  ///@}

  ///@{
  /**
   * Stage 2: where rays enter and leave. nullptr (the default): automatic, the
   * box provider where no proxy is connected and no tight hull applies, the
   * rasterising one otherwise. A provider that UsesProxyGeometry gets the
   * connected proxy (or the box) as triangles.
   */
  void SetEntryExitProvider(vtkRaystageEntryExitProvider* provider);
  vtkRaystageEntryExitProvider* GetEntryExitProvider();
  ///@}

  /// The provider the last frame used.
  vtkRaystageEntryExitProvider* GetLastEntryExitProvider() { return this->LastEntryExitProvider; }

  /// The rasterising entry/exit provider, for reading its textures after a render.
  vtkRaystageEntryExitPoints* GetEntryExitPoints() { return this->EntryExitPoints; }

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

  /**
   * Requests the ray trace of one pixel (render window pixel coordinates, origin
   * at the bottom left) at the next render: after the frame, the trace variant of
   * its program (the same modules plus shaders/output/trace.glsl) is drawn over
   * that pixel alone and records every sample of its ray. The normal program
   * has no trace code; nothing is traced unless requested. One request, one trace.
   */
  void TracePixel(int x, int y);

  /// Whether a trace is requested for the next render.
  bool IsTracePending() const { return this->TracePending; }

  /**
   * The trace of the last request (nullptr before one): one row per sample in
   * ray order (Index, T, WorldDistance, TextureX/Y/Z, Scalar, ScalarData,
   * GradientX/Y/Z, StepsSkippedBefore, ClassifiedR/G/B/A, AccumulatedR/G/B/A)
   * and field data EndReason (ExitReached, EarlyTermination, Hit,
   * CompositingEnded, StepLimit, NoRay), StepsSkipped, FinalRGBA (what the
   * pixel got), Pixel and the ray's lattice (see vtkRaystageRayTrace.h).
   */
  vtkTable* GetLastRayTrace();

  /// The intermediate images the inspector shows (CaptureStages).
  enum StageType
  {
    STAGE_PROXY_GEOMETRY = 0,   ///< proxy front faces coloured by texture coordinate (RGB), A = 1 where covered
    STAGE_ENTRY_POINTS = 1,     ///< texture-space entry point (RGB), A = 1 where a ray starts
    STAGE_EXIT_POINTS = 2,      ///< texture-space exit point (RGB), A = 1 where a ray starts
    STAGE_RAY_LENGTH = 3,       ///< R = ray length in texture space (G = B = R), A = 1 where a ray starts
    STAGE_SAMPLE_COUNT = 4,     ///< R = samples taken on the ray, G = samples in visible blocks, B = texture reads, A = 1 ray cast
    STAGE_SKIPPED_FRACTION = 5, ///< R = fraction of the ray's lattice steps skipped as empty (G = B = R), A = 1 where a ray starts
    STAGE_ACCUMULATED_OPACITY = 6, ///< R = G = B = A = the ray's accumulated opacity
    STAGE_DEPTH = 7,            ///< R = window depth [0,1] written (threshold crossing / hit), G = B = R, A = 1 where written, else 0
    STAGE_FINAL_COLOUR = 8,     ///< the pixel's float RGBA as the frame composites it (premultiplied)
    NUMBER_OF_STAGES = 9
  };

  /**
   * Asks the next render to also draw every stage into float targets (off
   * screen, separate programs; the normal frame is unchanged). After the
   * frame's own pass, each stage is drawn with the frame's configuration and
   * that stage's Output module (output/entry_points, exit_points, statistics,
   * skipped_fraction, depth, final) into a viewport-sized RGBA32F target and
   * read back; the proxy geometry stage rasterises the frame's proxy as
   * triangles (the connected proxy, else the box cut to the cropping box and
   * the tight hull, which the box provider computes per ray), nearest front
   * face per pixel, before any near-plane cap or scene-depth clipping. Ray
   * length and accumulated opacity are derived on the CPU from the entry/exit
   * and final colour readbacks; the skipped fraction is 0 without drawing when
   * the frame skips no empty space, and the depth stage is empty (A = 0) for
   * compositing modes that have no depth (MIP, MinIP, Average, Additive,
   * MIDA). The final colour is drawn by the frame's own Final program, so it
   * equals the float value the frame blended (DebugOutput other than Final:
   * the composited volume, not the debug view). On several ranks each rank
   * captures its own piece (for MIP, MinIP, Average, Additive and MIDA: the
   * piece's own final colour, not the combined one). Jittering is hashed on
   * the window pixel: with a renderer viewport not at the window's origin its
   * noise differs from the frame's. One request, one capture; nothing runs
   * when none is requested.
   */
  void CaptureStages();

  /// Whether a capture is requested for the next render.
  bool IsStageCapturePending() const { return this->StageCapturePending; }

  /// The last captured stage: viewport-sized vtkImageData, point array "RGBA" (float, 4 components, row 0 = bottom); nullptr before any capture.
  vtkImageData* GetStageImage(int stage);

  /// Stable short name ("proxy_geometry", "entry_points", "exit_points", "ray_length", "sample_count", "skipped_fraction", "accumulated_opacity", "depth", "final_colour"); nullptr out of range.
  static const char* GetStageName(int stage);

  /// Increases with each completed capture (the inspector refreshes when it changes).
  int GetStageCaptureCount() const;

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  /// The input's bounds; non-finite ones (NaN/Inf spacing or origin) are reported, since the
  /// renderer then culls the volume before Render could say why nothing is drawn.
  double* GetBounds() VTK_SIZEHINT(6) override;
  using Superclass::GetBounds;

protected:
  vtkRaystageMapper();
  ~vtkRaystageMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  // Input.
  vtkImageData* GetInputImage();
  /**
   * The scalars to render, or nullptr after reporting why there are none.
   * Sets DrawnComponents: the components drawn together
   * (vtkRaystageModuleChoice::ReadsAllComponents), else 1.
   */
  vtkDataArray* SelectScalars(vtkImageData* image, vtkVolumeProperty* property);
  /// The vector mode and component the volume texture and block grid read.
  int UploadVectorMode() const;
  int UploadVectorComponent() const { return this->DrawnComponents > 1 ? 0 : this->VectorComponent; }
  /// The connected proxy's polydata with texture coordinates, or nullptr.
  vtkPolyData* GetUsableProxy();

  // The frame plan: one function decides the rate, modules, skipping and stage 2.
  /// Uploads, plans and draws this rank's image (or its partial); false if nothing was drawn.
  bool DrawPiece(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkImageData* image,
                 vtkDataArray* scalars, vtkVolume* vol, const vtkRaystageSharedRanges* shared,
                 vtkRaystageFramePlan& plan);
  void DrawPartial(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
                   const vtkRaystageFramePlan& plan);
  bool PlanFrame(vtkRenderer* ren, vtkOpenGLRenderWindow* window, vtkImageData* image,
                 vtkVolume* vol, vtkRaystageFramePlan& plan);
  void ComputeFrameGeometry(vtkRenderer* ren, vtkImageData* image, vtkVolume* vol,
                            vtkRaystageFramePlan& plan);
  vtkRaystageShaderConfiguration ChooseModules(vtkImageData* image, vtkVolume* vol,
                                               std::string& note);
  /// Whether leaving out invisible blocks is exact for the configuration (and, with
  /// whenSwitchedOn, EmptySpaceSkipping is on).
  bool SkipsEmptySpace(const vtkRaystageShaderConfiguration& config,
                       bool whenSwitchedOn = true) const;
  /// The usable connected proxy, unless it is a Tight hull the configuration must not use.
  vtkPolyData* ChooseProxy(const vtkRaystageShaderConfiguration& config, std::string& note);
  /// The vtkVolumeMapper cropping sub-volume in texture space (plan.CropBox), if it applies.
  bool ChooseCropBox(vtkImageData* image, vtkRaystageFramePlan& plan, std::string& note);
  vtkRaystageEntryExitProvider* ChooseEntryExit(const vtkRaystageFramePlan& plan);

  /// The whole dataset's box and shared faces in this image's texture space.
  void ComputeLattice(vtkImageData* image, vtkRaystageFramePlan& plan) const;

  // Pieces on several ranks.
  /**
   * Collective: the ranges all ranks normalise with, the value's and each
   * component's (nullptr when not distributed, or no rank has a finite value).
   */
  const vtkRaystageSharedRanges* ShareDataRanges(
    vtkDataArray* scalars, vtkRaystageSharedRanges& shared);
  /// This piece's ranges for ShareDataRanges, from the cache unless the array changed.
  const double* FindLocalRanges(vtkDataArray* scalars);
  /// How the compositing mode's pieces combine (Over where "over" is exact).
  vtkRaystagePieceCombine GetPieceCombine() const;
  /// Collective: combines the ranks' partial images; each pixel is drawn by one rank.
  void CompositePieces(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
                       const vtkRaystageFramePlan& plan, bool hasPartial);
  bool CombinesPieces() const;
  /// WriteDepth applies to this frame's final image (its compositing has a depth).
  bool WritesDepthIn(const vtkRaystageShaderConfiguration& config) const;
  /// Depth test (GL_ALWAYS) and writes on, the incoming depth and the uniforms of parts/depth/write.
  void BindDepthOutput(vtkOpenGLRenderWindow* window, vtkShaderProgram* program,
    const vtkRaystageFramePlan& plan);
  /// One round of an ordered combination (MIDA), or nullptr when it cannot be built.
  std::function<void()> RoundDrawer(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
                                    vtkVolume* vol, const vtkRaystageFramePlan& plan);

  // Resources.
  bool UpdateModuleResources(vtkOpenGLRenderWindow* window, vtkImageData* image, vtkVolume* vol,
                             const vtkRaystageFramePlan& plan);
  void ClassifyBlocks(vtkOpenGLRenderWindow* window, const vtkRaystageFramePlan& plan);
  /// The bricks the frame reads made resident (bricked volumes); false if they cannot be.
  bool UpdateResidency(vtkOpenGLRenderWindow* window, const vtkRaystageFramePlan& plan);
  /// MaximumTextureMemory in bytes, or the automatic budget.
  double TextureBudgetBytes(vtkOpenGLRenderWindow* window) const;
  void UpdateProxyTriangles(vtkImageData* image, const vtkRaystageFramePlan& plan);

  // Drawing.
  bool UpdateEntryExit(vtkRenderer* ren, vtkImageData* image, vtkVolume* vol,
                       const vtkRaystageFramePlan& plan);
  void DrawFrame(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
                 const vtkRaystageFramePlan& plan);
  /// The cached program of a configuration, composed and built if new; nullptr if it fails.
  vtkShaderProgram* FindOrBuildProgram(vtkOpenGLRenderWindow* window, vtkVolume* vol,
                                       const vtkRaystageShaderConfiguration& config, bool remember);
  /// One pass of the program (built for `config`: the frame's or the counting one) into the
  /// bound framebuffer.
  void DrawRayTraversal(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
                        vtkShaderProgram* program, const vtkRaystageShaderConfiguration& config,
                        const vtkRaystageFramePlan& plan);
  void BindResources(vtkShaderProgram* program, vtkVolume* vol, unsigned needs,
                     const vtkRaystageFramePlan& plan);
  void UnbindResources(unsigned needs, const vtkRaystageFramePlan& plan);
  void SetRayTraversalUniforms(vtkShaderProgram* program,
                               const vtkRaystageShaderConfiguration& config,
                               const vtkRaystageFramePlan& plan);
  void RunStatisticsPass(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
                         const vtkRaystageFramePlan& plan);
  void RecordStatistics(const vtkRaystageFramePlan& plan);
  void RunTracePass(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
                    const vtkRaystageFramePlan& plan);
  std::string CompositingEndReason(const vtkRaystageFramePlan& plan) const;
  /// Draws and reads back every stage (CaptureStages) after the frame.
  void RunStageCapture(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
                       const vtkRaystageFramePlan& plan);
  /// The proxy geometry stage: the frame's proxy triangles, nearest front faces.
  bool CaptureProxyStage(vtkOpenGLRenderWindow* window, const vtkRaystageFramePlan& plan);
  /// One stage: the frame's configuration with that Output module (by name) into a float target.
  bool CaptureRayStage(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
                       const vtkRaystageFramePlan& plan, int stage, const char* output,
                       bool writesDepth);
  void ReadTimers();

  /// A warning about the configuration (a fallback), once per distinct message.
  void ReportConfigurationNote(const std::string& message);
  /// vtkErrorMacro, once per distinct message (not every frame).
  void ReportError(const std::string& message);
  /// Whether a slot has a module of that mode (else an error is reported).
  bool HasModule(int slot, int mode);
  /// `value` clamped to [lo, hi] into `member` (Modified if it changed); NaN is refused with an
  /// error.
  void SetFiniteClamped(const char* name, double value, double lo, double hi, double& member);
  /// False, after saying why, when the image's geometry makes no volume (zero spacing...).
  bool HasUsableGeometry(vtkMatrix4x4* textureToWorld);

  int MaximumTextureMemory = 0;
  int MaximumBrickSize = 0;
  bool EmptySpaceSkipping = true;
  double InteractiveSamplingRate = 1.0;
  double InteractiveUpdateRate = 1.0;
  bool CollectStatistics = false;
  vtkRaystageFrameStatistics Statistics;
  double SamplingRate = 2.0;
  double EarlyRayTermination = 0.99;
  bool WriteDepth = false;
  double DepthThreshold = 0.5;
  bool Jittering = false;
  int DebugOutput = FINAL;
  int VectorMode = NO_VECTOR_MODE;
  int VectorComponent = 0;
  int DrawnComponents = 1; // of the last SelectScalars
  // This piece's ranges for ShareDataRanges: the value's, then each of up to four
  // components' (NaN: none); found as the one-process texture finds them (one typed
  // pass) when the array, its MTime or the vector mode changes, not every frame.
  double LocalRanges[10] = {};
  const void* LocalRangesArray = nullptr;
  vtkMTimeType LocalRangesTime = 0;
  int LocalRangesMode[2] = { -1, -1 }; // VectorMode, VectorComponent
  int GradientMode = CENTRAL_DIFFERENCE;
  int ClassificationMode = TRANSFER_FUNCTION_1D;
  int ShadingMode = SHADING_NONE;
  int CompositingMode = DVR;
  char* GradientArrayName = nullptr;
  char* GradientShader = nullptr;
  char* ClassificationShader = nullptr;
  char* ShadingShader = nullptr;
  char* CompositingShader = nullptr;
  std::string LastConfigurationNote;
  std::string LastError;

  // GPU resources, each knowing when it is stale (vtkRaystageResources.h).
  std::unique_ptr<vtkRaystageResourceSet> Resources;
  std::unique_ptr<vtkRaystageEmptySpace> EmptySpace;

  // Stage 2.
  vtkNew<vtkRaystageEntryExitPoints> EntryExitPoints;
  vtkNew<vtkRaystageBoxEntryExit> BoxEntryExit;
  vtkSmartPointer<vtkRaystageEntryExitProvider> EntryExitProvider;
  vtkRaystageEntryExitProvider* LastEntryExitProvider = nullptr;

  // Programs, the proxy's triangles, the statistics pass and GPU timers.
  std::unique_ptr<vtkRaystageProgramCache> Programs;
  std::unique_ptr<vtkRaystageProxySource> ProxySource;
  std::unique_ptr<vtkRaystageStatisticsPass> StatisticsPass;
  std::unique_ptr<vtkRaystagePieceCompositor> PieceCompositor;
  std::unique_ptr<vtkRaystageRayTrace> RayTrace;
  bool TracePending = false;
  std::unique_ptr<vtkRaystageStageCapture> StageCapture;
  bool StageCapturePending = false;
  int TracedPixel[2] = { 0, 0 };
  vtkSmartPointer<vtkTable> LastRayTrace;
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  int OwnedExtent[6] = { 0, -1, 0, -1, 0, -1 };
  std::unique_ptr<vtkOpenGLRenderTimer> EntryExitTimer;
  std::unique_ptr<vtkOpenGLRenderTimer> RayTraversalTimer;

private:
  vtkRaystageMapper(const vtkRaystageMapper&) = delete;
  void operator=(const vtkRaystageMapper&) = delete;
};

#endif
