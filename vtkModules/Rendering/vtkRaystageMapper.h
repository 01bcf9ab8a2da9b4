/**
 * @class   vtkRaystageMapper
 * @brief   Ray traversal stage: a GPU volume mapper assembled from GLSL modules.
 *
 * Renders the point scalars of a vtkImageData (input port 0) by ray casting
 * between entry and exit points that vtkRaystageEntryExitPoints rasterises from
 * a proxy geometry: the output of vtkRaystageProxyGeometry connected to input
 * port 1, or the plain box of the volume when port 1 is empty.
 *
 * The fragment program is the skeleton shaders/raycast.glsl with one file per
 * slot: ray start, gradient (GradientMode), classification (ClassificationMode),
 * shading (ShadingMode), compositing (CompositingMode) and output (DebugOutput).
 * Only what the configuration needs is compiled in: a gradient only for
 * shading, 2D classification and the first-hit normal; shading only for the
 * compositing modes that shade (DVR, ISO, MIDA); early ray termination only in
 * the compositing modes that allow it. The volume's vtkOpenGLShaderProperty
 * fragment replacements are applied on top, and each slot's module can be
 * replaced by user GLSL (GradientShader, ClassificationShader, ShadingShader,
 * CompositingShader). Programs are cached by their text: returning to a used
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
 * magnitude of a multi-component array (VectorMode). Unsupported input (cell
 * data, bit arrays, empty or 2D images, vectors without a mode) is reported
 * through vtkErrorMacro and nothing is drawn.
 */
#ifndef vtkRaystageMapper_h
#define vtkRaystageMapper_h

#include "RaystageRenderingModule.h" // for export macro
#include "vtkNew.h"                  // for vtkNew
#include "vtkVolumeMapper.h"

#include <map>    // for std::map
#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkAlgorithmOutput;
class vtkDataArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkPolyData;
class vtkRaystageEntryExitPoints;
class vtkRaystageProxyGeometry;
class vtkShaderProgram;
class vtkShaderProperty;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderTimer;
class vtkRaystageEmptySpace;
struct vtkRaystageComposedShader;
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
  vtkIdType RaysCast = 0;              ///< pixels whose ray met the volume
  vtkIdType SamplesTaken = 0;          ///< ray samples composited
  vtkIdType SamplesInNonEmptyBlocks = 0; ///< of those, in blocks that can be visible
  vtkIdType TextureSamples = 0;        ///< volume texture reads, gradients included
  double EntryExitMilliseconds = -1;   ///< GPU time of the entry/exit passes (-1: not known)
  double RayTraversalMilliseconds = -1; ///< GPU time of the ray-traversal pass
  double SamplingRate = 0;             ///< samples per voxel used (interactive or still)
  bool Interactive = false;            ///< the frame was rendered at InteractiveSamplingRate
  bool EntryExitRedrawn = false;       ///< this frame redrew the entry/exit textures
  bool EmptySpaceSkipped = false;      ///< this frame skipped empty blocks
  double EmptyBlockFraction = 0;       ///< blocks empty under the current classification
  int EntryExitRenders = 0;            ///< totals since construction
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
    NO_VECTOR_MODE = -1, ///< the scalars must have one component
    MAGNITUDE = 0,       ///< same values as vtkScalarsToColors::MAGNITUDE
    COMPONENT = 1        ///< same values as vtkScalarsToColors::COMPONENT
  };

  ///@{
  /// Samples per voxel along each ray (default 2).
  vtkSetClampMacro(SamplingRate, double, 0.01, 64.0);
  vtkGetMacro(SamplingRate, double);
  ///@}

  ///@{
  /// A ray stops once its opacity reaches this threshold; 1 disables early termination.
  vtkSetClampMacro(EarlyRayTermination, double, 0.0, 1.0);
  vtkGetMacro(EarlyRayTermination, double);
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
  vtkSetClampMacro(InteractiveSamplingRate, double, 0.01, 64.0);
  vtkGetMacro(InteractiveSamplingRate, double);
  vtkSetClampMacro(InteractiveUpdateRate, double, 0.0, 1000.0);
  vtkGetMacro(InteractiveUpdateRate, double);
  ///@}

  ///@{
  /// Run the statistics pass after each frame (ray and sample counts; costs a second pass).
  vtkSetMacro(CollectStatistics, bool);
  vtkGetMacro(CollectStatistics, bool);
  vtkBooleanMacro(CollectStatistics, bool);
  ///@}

  /// The last frame's statistics.
  const vtkRaystageFrameStatistics& GetLastFrameStatistics() const { return this->Statistics; }

  ///@{
  /// The ray-traversal modules; see the enums.
  vtkSetClampMacro(GradientMode, int, GRADIENT_NONE, PRECOMPUTED);
  vtkGetMacro(GradientMode, int);
  vtkSetClampMacro(ClassificationMode, int, INTENSITY, PRE_INTEGRATED);
  vtkGetMacro(ClassificationMode, int);
  vtkSetClampMacro(ShadingMode, int, SHADING_NONE, BLINN_PHONG);
  vtkGetMacro(ShadingMode, int);
  vtkSetClampMacro(CompositingMode, int, DVR, MIDA);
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
  /// How a multi-component array becomes one scalar.
  vtkSetClampMacro(VectorMode, int, NO_VECTOR_MODE, COMPONENT);
  vtkGetMacro(VectorMode, int);
  vtkSetClampMacro(VectorComponent, int, 0, 3);
  vtkGetMacro(VectorComponent, int);
  ///@}

  ///@{
  /// The proxy geometry (input port 1): a vtkRaystageProxyGeometry output.
  void SetProxyGeometryConnection(vtkAlgorithmOutput* output);
  void SetProxyGeometryData(vtkPolyData* proxy);
  ///@}

  /// The ray-traversal fragment shader of the last render, as compiled.
  const std::string& GetFragmentShaderSource() const;

  /// Ray-traversal programs built (compiled) so far, failed ones included.
  vtkGetMacro(NumberOfProgramBuilds, int);

  /// Ray-traversal programs in the cache.
  int GetNumberOfCachedPrograms() const { return static_cast<int>(this->Programs.size()); }

  /// The entry/exit stage, for reading its textures after a render.
  vtkRaystageEntryExitPoints* GetEntryExitPoints() { return this->EntryExitPoints; }

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  /// A cached program: its fragment source and the helper (nullptr: did not compile).
  using ProgramEntry = std::pair<const std::string, std::unique_ptr<vtkOpenGLQuadHelper>>;

  vtkRaystageMapper();
  ~vtkRaystageMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  /// The scalars to render, or nullptr after reporting why there are none.
  vtkDataArray* SelectScalars(vtkImageData* image);
  bool UploadVolume(vtkOpenGLRenderWindow* window, vtkImageData* image, vtkDataArray* scalars);
  bool UploadTransferFunction(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property);
  bool UploadTransferFunction2D(
    vtkOpenGLRenderWindow* window, vtkVolumeProperty* property, vtkImageData* image);
  bool UploadPreIntegration(vtkOpenGLRenderWindow* window, double stepLength, double unitDistance);
  bool UploadGradientVolume(vtkOpenGLRenderWindow* window, vtkImageData* image);
  /// Uploads what the configuration's modules read (2D function, table, gradients).
  bool UploadModuleTextures(vtkOpenGLRenderWindow* window, vtkImageData* image, vtkVolume* vol,
    vtkMatrix4x4* textureToWorld, const vtkRaystageShaderConfiguration& config);
  /// Clips the default proxy to the tight hull of the visible blocks, or not.
  void UpdateDefaultProxyPlanes(bool tight);
  /// Uploads the proxy's triangles; tight: the default proxy clipped to the tight hull.
  bool UpdateProxyTriangles(vtkImageData* image, bool tight);
  /// One pass of a ray-traversal program into the bound framebuffer.
  void DrawRayTraversal(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
    vtkOpenGLQuadHelper* quad, const vtkRaystageShaderConfiguration& config, const int size[2],
    vtkMatrix4x4* textureToWorld, vtkMatrix4x4* clipToTexture);
  /// The cached program of a configuration, composed and built if new; nullptr if composing fails.
  const ProgramEntry* FindOrBuildProgram(
    vtkOpenGLRenderWindow* window, vtkVolume* vol, const vtkRaystageShaderConfiguration& config);
  /// The program for the configuration: cached, built, or the last good one.
  vtkOpenGLQuadHelper* ReadyRayTraversalProgram(vtkOpenGLRenderWindow* window, vtkVolume* vol,
    const vtkRaystageShaderConfiguration& config);
  /// Compiles a composed program; nullptr (after reporting where) if it does not compile.
  std::unique_ptr<vtkOpenGLQuadHelper> BuildProgram(
    vtkOpenGLRenderWindow* window, const vtkRaystageComposedShader& composed);
  void SetRayTraversalUniforms(vtkShaderProgram* program, const int viewportSize[2],
    vtkVolume* vol, vtkMatrix4x4* textureToWorld, vtkMatrix4x4* clipToTexture);
  void SetModuleUniforms(vtkShaderProgram* program, vtkRenderer* ren, vtkVolume* vol);
  void SetLightUniforms(vtkShaderProgram* program, vtkRenderer* ren);
  /// The textures the configuration's modules read, beyond the volume and 1D table.
  std::vector<vtkTextureObject*> ModuleTextures(const vtkRaystageShaderConfiguration& config);
  /// The slot files this frame needs (what is not needed is "none").
  vtkRaystageShaderConfiguration GetShaderConfiguration(vtkImageData* image, vtkVolume* vol);
  /// A warning about the configuration (a fallback), once per distinct message.
  void ReportConfigurationNote(const std::string& message);
  /// vtkErrorMacro, once per distinct message (not every frame).
  void ReportError(const std::string& message);

  bool EmptySpaceSkipping = true;
  double InteractiveSamplingRate = 1.0;
  double InteractiveUpdateRate = 1.0;
  bool CollectStatistics = false;
  vtkRaystageFrameStatistics Statistics;
  double SamplingRateInUse = 2.0; // this frame's: SamplingRate or InteractiveSamplingRate

  // Empty-space skipping: block grid, classification, distance texture, tight planes.
  std::unique_ptr<vtkRaystageEmptySpace> EmptySpace;
  /// Classifies the blocks for this frame's transfer function (only if it changed).
  void ClassifyBlocks(vtkOpenGLRenderWindow* window, const vtkRaystageShaderConfiguration& config,
    vtkMatrix4x4* textureToWorld);
  /// The mapping of a normalised value to the 1D table's coordinate: u = n * [0] + [1].
  void ValueToTable(double valueToTable[2]) const;
  /// Whether the configuration's compositing is unchanged by skipping invisible samples.
  bool CanSkipEmptySpace(const vtkRaystageShaderConfiguration& config) const;

  // Lazy entry/exit passes: what the textures were drawn for.
  std::vector<double> EntryExitKey;
  std::vector<double> MakeEntryExitKey(vtkRenderer* ren, vtkVolume* vol,
    vtkMatrix4x4* textureToClip, const int size[2], const int origin[2]);

  // Statistics pass and GPU timers.
  vtkNew<vtkOpenGLFramebufferObject> StatisticsFramebuffer;
  vtkNew<vtkTextureObject> StatisticsTexture;
  std::unique_ptr<vtkOpenGLRenderTimer> EntryExitTimer;
  std::unique_ptr<vtkOpenGLRenderTimer> RayTraversalTimer;
  void RunStatisticsPass(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
    const vtkRaystageShaderConfiguration& config, vtkMatrix4x4* textureToWorld,
    vtkMatrix4x4* clipToTexture, const int size[2]);
  void ReadTimers();

  double SamplingRate = 2.0;
  double EarlyRayTermination = 0.99;
  bool Jittering = false;
  int DebugOutput = FINAL;
  int VectorMode = NO_VECTOR_MODE;
  int VectorComponent = 0;
  int GradientMode = CENTRAL_DIFFERENCE;
  int ClassificationMode = TRANSFER_FUNCTION_1D;
  int ShadingMode = SHADING_NONE;
  int CompositingMode = DVR;
  char* GradientArrayName = nullptr;
  char* GradientShader = nullptr;
  char* ClassificationShader = nullptr;
  char* ShadingShader = nullptr;
  char* CompositingShader = nullptr;
  int NumberOfProgramBuilds = 0;
  std::string LastConfigurationNote;

  std::string LastError;

  // Volume texture: scalars normalised to [0,1] over DataRange.
  vtkNew<vtkTextureObject> VolumeTexture;
  vtkMTimeType VolumeUploadTime = 0;
  vtkDataArray* UploadedScalars = nullptr;
  int UploadedVectorMode = -2;
  int UploadedVectorComponent = -1;
  double DataRange[2] = { 0, 1 };
  int Dimensions[3] = { 0, 0, 0 };

  // Transfer function table over TableRange.
  vtkNew<vtkTextureObject> TransferFunctionTexture;
  vtkMTimeType TransferFunctionTime = 0;
  double TableRange[2] = { 0, 1 };

  // 2D transfer function and its mapping from (value, gradient magnitude).
  vtkNew<vtkTextureObject> TransferFunction2DTexture;
  vtkMTimeType TransferFunction2DTime = 0;
  double ValueTo2D[2] = { 1, 0 };
  double GradientTo2D[2] = { 1, 0 };

  // Pre-integration table for the 1D function at PreIntegrationStep.
  vtkNew<vtkTextureObject> PreIntegrationTexture;
  vtkMTimeType PreIntegrationTime = 0;
  double PreIntegrationStep = 0;
  double PreIntegrationUnitDistance = 0;
  std::vector<float> TransferFunctionTable; // RGBA, the 1D table as uploaded

  // Precomputed gradients (GradientArrayName).
  vtkNew<vtkTextureObject> GradientTexture;
  vtkMTimeType GradientUploadTime = 0;
  vtkDataArray* UploadedGradients = nullptr; // identity only

  // Proxy geometry.
  vtkNew<vtkRaystageProxyGeometry> DefaultProxy;
  vtkNew<vtkRaystageEntryExitPoints> EntryExitPoints;
  vtkMTimeType ProxyTime = 0;
  vtkPolyData* UploadedProxy = nullptr; // identity only, never dereferenced
  int TightPlanesClassification = -1;   // the classification the default proxy's planes are from

  // Ray-traversal programs by fragment source (nullptr: it did not compile);
  // by configuration key (nullptr: composing failed); the one in use, whose
  // source GetFragmentShaderSource returns.
  std::map<std::string, std::unique_ptr<vtkOpenGLQuadHelper>> Programs;
  std::map<std::string, const ProgramEntry*> ProgramsByKey;
  const ProgramEntry* LastGoodProgram = nullptr;

private:
  vtkRaystageMapper(const vtkRaystageMapper&) = delete;
  void operator=(const vtkRaystageMapper&) = delete;
};

#endif
