/**
 * @class   vtkRaystageFramePlanner
 * @brief   Decides a frame (vtkRaystageFramePlan) from the mapper's settings, and readies its resources.
 *
 * In one place: the volume texture and the 1D table brought up to date, the
 * sampling rate (interactive or still), the frame's matrices and sample
 * lattice, the module of every slot (vtkRaystageModuleChoice), the modules'
 * resources, the block classification and brick residency, whether empty
 * space is skipped, the proxy, the crop box and the entry/exit provider, whose
 * points are then made ready. Fallbacks are said once as a configuration
 * note; what stops the frame is an error.
 */
#ifndef vtkRaystageFramePlanner_h
#define vtkRaystageFramePlanner_h

#include "vtkRaystageModuleChoice.h" // for vtkRaystageModuleSettings

#include <string> // for std::string

class vtkDataArray;
class vtkMatrix4x4;
class vtkOpenGLRenderTimer;
class vtkPlaneCollection;
class vtkPolyData;
class vtkRaystageBoxEntryExit;
class vtkRaystageEntryExitPoints;
class vtkRaystageEntryExitProvider;
struct vtkRaystageFrame;
struct vtkRaystageFramePlan;
struct vtkRaystageSharedRanges;

/// The mapper's settings a frame is planned from (vtkRaystageMapper's properties).
struct vtkRaystageFrameSettings
{
  vtkRaystageModuleSettings Modules; ///< modes, overrides, gradient array, components drawn
  double SamplingRate = 2.0;
  double InteractiveSamplingRate = 1.0;
  double InteractiveUpdateRate = 1.0;
  double EarlyRayTermination = 0.99;
  double ErrorTarget = 0.0; ///< 1/255 units; 0: the fixed sampling rate
  double DepthThreshold = 0.5;
  bool WriteDepth = false;
  bool EmptySpaceSkipping = true;
  int VectorMode = -1;      ///< how the texture and the block grid read the scalars
  int VectorComponent = 0;
  int MaximumTextureMemory = 0; ///< MiB, 0: automatic
  int MaximumBrickSize = 0;
  bool Cropping = false;
  int CroppingRegionFlags = 0;
  const double* CroppingRegionPlanes = nullptr; ///< data coordinates
  const int* WholeExtent = nullptr;
  /// What the 2D transfer function's opacities are per (world length; 0: the unit distance).
  double TransferFunction2DUnitDistance = 0.0;
  const int* OwnedExtent = nullptr;
  vtkRaystageEntryExitProvider* Provider = nullptr; ///< the user's, or nullptr: automatic
  vtkPolyData* ConnectedProxy = nullptr;            ///< the proxy geometry port's, or nullptr
  vtkPlaneCollection* ClippingPlanes = nullptr;     ///< the mapper's (world coordinates)
  bool CombinesPieces = false;
  bool CollectStatistics = false; ///< run the statistics pass after the frame
};

class vtkRaystageFramePlanner
{
public:
  /// The built-in providers, and the GPU timer of the entry/exit passes.
  vtkRaystageFramePlanner(vtkRaystageEntryExitPoints* rasterised, vtkRaystageBoxEntryExit* box,
    vtkOpenGLRenderTimer* entryExitTimer);
  vtkRaystageFramePlanner(const vtkRaystageFramePlanner&) = delete;
  void operator=(const vtkRaystageFramePlanner&) = delete;

  /**
   * Uploads what changed, plans the frame into `frame.Plan` and readies its
   * entry and exit points; false (after saying why) when nothing can be drawn.
   * `shared`: the ranges of all ranks' pieces (nullptr: the piece's own).
   */
  bool Prepare(const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings,
    vtkDataArray* scalars, const vtkRaystageSharedRanges* shared, vtkRaystageFramePlan& plan);

private:
  bool UploadVolume(const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings,
    vtkDataArray* scalars, const vtkRaystageSharedRanges* shared);
  bool Plan(const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings,
    vtkRaystageFramePlan& plan);
  bool PlanModules(const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings,
    vtkRaystageFramePlan& plan, std::string& note);
  bool PlanEntryExit(const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings,
    vtkRaystageFramePlan& plan, std::string& note);
  void ComputeFrameGeometry(const vtkRaystageFrame& frame, vtkRaystageFramePlan& plan) const;
  static void ComputeLattice(
    const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings, vtkRaystageFramePlan& plan);
  bool HasUsableGeometry(const vtkRaystageFrame& frame, vtkMatrix4x4* textureToWorld) const;
  bool PrepareModuleResources(const vtkRaystageFrame& frame);
  void ClassifyBlocks(const vtkRaystageFrame& frame, const vtkRaystageFramePlan& plan);
  /// Whether the frame's modules can keep the settings' error target (then its finest rate).
  static bool ChooseErrorTarget(const vtkRaystageFrameSettings& settings,
    vtkRaystageFramePlan& plan, std::string& note);
  /// The step lengths of plan.ErrorTarget; the fixed rate (said) when they cannot be made.
  void PlanSteps(const vtkRaystageFrame& frame, vtkRaystageFramePlan& plan, std::string& note);
  bool UpdateResidency(const vtkRaystageFrame& frame, const vtkRaystageFramePlan& plan);
  /// The usable connected proxy, unless it is a Tight hull the configuration must not use.
  vtkPolyData* ChooseProxy(const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings,
    const vtkRaystageFramePlan& plan, std::string& note);
  /// The vtkVolumeMapper cropping sub-volume in texture space (plan.CropBox), if it applies.
  static void ChooseCropBox(const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings,
    vtkRaystageFramePlan& plan, std::string& note);
  vtkRaystageEntryExitProvider* ChooseEntryExit(
    const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings, const vtkRaystageFramePlan& plan);
  bool UpdateEntryExit(const vtkRaystageFrame& frame, const vtkRaystageFramePlan& plan);
  /// MaximumTextureMemory in bytes, or the automatic budget.
  static double TextureBudgetBytes(int maximumTextureMemory);

  vtkRaystageEntryExitPoints* Rasterised;
  vtkRaystageBoxEntryExit* Box;
  vtkOpenGLRenderTimer* EntryExitTimer;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageFramePlanner.h
