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
 * slot (ray start, gradient, classification, shading, compositing, output); the
 * volume's vtkOpenGLShaderProperty fragment replacements are applied on top.
 * Programs are cached by their text, so returning to a used configuration
 * compiles nothing.
 *
 * Supported: 1D colour/opacity transfer function with ParaView's scalar opacity
 * unit distance, opacity correction for the step, early ray termination, jitter.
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
struct vtkRaystageShaderConfiguration;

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
    RAY_LENGTH = 3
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
  vtkSetClampMacro(DebugOutput, int, FINAL, RAY_LENGTH);
  vtkGetMacro(DebugOutput, int);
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
  const std::string& GetFragmentShaderSource() const { return this->FragmentShaderSource; }

  /// The entry/exit stage, for reading its textures after a render.
  vtkRaystageEntryExitPoints* GetEntryExitPoints() { return this->EntryExitPoints; }

  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkRaystageMapper();
  ~vtkRaystageMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  /// The scalars to render, or nullptr after reporting why there are none.
  vtkDataArray* SelectScalars(vtkImageData* image);
  bool UploadVolume(vtkOpenGLRenderWindow* window, vtkImageData* image, vtkDataArray* scalars);
  bool UploadTransferFunction(vtkOpenGLRenderWindow* window, vtkVolumeProperty* property);
  bool UpdateProxyTriangles(vtkImageData* image);
  vtkOpenGLQuadHelper* ReadyRayTraversalProgram(vtkOpenGLRenderWindow* window, vtkVolume* vol);
  void SetRayTraversalUniforms(vtkShaderProgram* program, const int viewportSize[2],
    vtkVolume* vol, vtkMatrix4x4* textureToWorld, vtkMatrix4x4* clipToTexture);
  vtkRaystageShaderConfiguration GetShaderConfiguration() const;
  /// vtkErrorMacro, once per distinct message (not every frame).
  void ReportError(const std::string& message);

  double SamplingRate = 2.0;
  double EarlyRayTermination = 0.99;
  bool Jittering = false;
  int DebugOutput = FINAL;
  int VectorMode = NO_VECTOR_MODE;
  int VectorComponent = 0;

  std::string FragmentShaderSource;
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

  // Proxy geometry.
  vtkNew<vtkRaystageProxyGeometry> DefaultProxy;
  vtkNew<vtkRaystageEntryExitPoints> EntryExitPoints;
  vtkMTimeType ProxyTime = 0;
  vtkPolyData* UploadedProxy = nullptr; // identity only, never dereferenced

  // Ray-traversal programs by fragment source.
  std::map<std::string, std::unique_ptr<vtkOpenGLQuadHelper>> Programs;
  vtkOpenGLQuadHelper* LastGoodProgram = nullptr;
  // What the current program was built from (skips composing on unchanged frames).
  std::string ProgramKey;
  vtkShaderProperty* ProgramShaderProperty = nullptr; // identity only
  vtkMTimeType ProgramShaderPropertyTime = 0;

private:
  vtkRaystageMapper(const vtkRaystageMapper&) = delete;
  void operator=(const vtkRaystageMapper&) = delete;
};

#endif
