/**
 * @class   vtkRaystageRayCaster
 * @brief   Draws one ray traversal: the frame's resources, its programs and the skeleton's uniforms.
 *
 * Owns what every ray-traversal pass reads: the volume texture, the 1D table,
 * the resources the modules list (vtkRaystageResourceSet), the empty-space
 * grid, the proxy's triangles and the program cache. Prepare makes the modules' resources ready for a
 * configuration; Draw binds them and the entry/exit provider, sets the
 * skeleton's and the modules' uniforms and draws the full-viewport quad with a
 * program built for a configuration (the frame's, or a pass's variant of it)
 * into the bound framebuffer.
 */
#ifndef vtkRaystageRayCaster_h
#define vtkRaystageRayCaster_h

#include "vtkRaystageEmptySpace.h"
#include "vtkRaystageProxySource.h"
#include "vtkRaystageResources.h"
#include "vtkRaystageStepLengths.h"
#include "vtkRaystageVolumeTexture.h"

#include <functional> // for std::function
#include <memory>     // for std::unique_ptr
#include <string>     // for std::string
#include <vector>     // for std::vector

class vtkRaystageProgramCache;
class vtkShaderProgram;
class vtkWindow;
struct vtkRaystageFrame;
struct vtkRaystageFramePlan;
struct vtkRaystageShaderConfiguration;

class vtkRaystageRayCaster
{
public:
  vtkRaystageRayCaster();
  ~vtkRaystageRayCaster();
  vtkRaystageRayCaster(const vtkRaystageRayCaster&) = delete;
  void operator=(const vtkRaystageRayCaster&) = delete;

  /// Upper bound on samples per ray, a guard against absurd sampling rates.
  static constexpr int MaxStepsPerRay = 16384;

  ///@{
  /// The resources every frame reads.
  vtkRaystageVolumeTexture& GetVolume() { return this->Volume; }
  vtkRaystageTransferFunctionTable& GetTable1D() { return this->Table1D; }
  vtkRaystageResourceSet& GetModuleResources() { return this->ModuleResources; }
  vtkRaystageEmptySpace& GetEmptySpace() { return this->EmptySpace; }
  vtkRaystageStepLengths& GetStepLengths() { return this->StepLengths; }
  vtkRaystageProgramCache& GetPrograms() { return *this->Programs; }
  vtkRaystageProxySource& GetProxySource() { return this->ProxySource; }
  ///@}

  /**
   * The frame's proxy as triangles: the connected one, or the box cut to the
   * crop box and the tight hull (what the box provider computes per ray).
   */
  const raystage::ProxyTriangles& ProxyTriangles(const vtkRaystageFrame& frame);

  /// A program cache of that capacity in place of the current one.
  void ResetPrograms(size_t capacity);

  /**
   * Prepares the resources the frame's modules read; false when one cannot
   * be made. Warnings for the user are added to `warnings`.
   */
  bool PrepareResources(const vtkRaystageFrame& frame, std::vector<std::string>& warnings);

  /**
   * The cached program of a configuration, composed and built if new; nullptr
   * if it fails. The first program a frame asks for (after BeginFrame) is the
   * frame's own; once that one does not compile, the programs derived from it
   * are not built (they would fail again) and nullptr is returned without a
   * message: the frame's error is the one said.
   */
  vtkShaderProgram* FindOrBuildProgram(
    const vtkRaystageFrame& frame, const vtkRaystageShaderConfiguration& config, bool remember);

  ///@{
  /// A new frame: its first program is its own. Whether that one did not compile.
  void BeginFrame()
  {
    this->FrameProgramAsked = false;
    this->FrameProgramFailed = false;
  }
  bool GetFrameProgramFailed() const { return this->FrameProgramFailed; }
  ///@}

  /// One ray traversal of `program` (built for `config`) into the bound framebuffer.
  void Draw(const vtkRaystageFrame& frame, vtkShaderProgram* program,
    const vtkRaystageShaderConfiguration& config);

  /**
   * Runs `draw` in the frame's viewport, its premultiplied colour composited
   * over the scene ("over"), and restores the state it changed.
   */
  static void DrawOverScene(const vtkRaystageFrame& frame, const std::function<void()>& draw);

  void Release(vtkWindow* window);

private:
  vtkRaystageResourceContext MakeResourceContext(const vtkRaystageFrame& frame) const;
  void BindDepthOutput(const vtkRaystageFrame& frame, vtkShaderProgram* program);
  void BindResources(const vtkRaystageFrame& frame, vtkShaderProgram* program,
    const vtkRaystageShaderConfiguration& config);
  void UnbindResources(const vtkRaystageFrame& frame, const vtkRaystageShaderConfiguration& config);
  void SetUniforms(const vtkRaystageFrame& frame, vtkShaderProgram* program,
    const vtkRaystageShaderConfiguration& config);

  vtkRaystageVolumeTexture Volume;
  vtkRaystageTransferFunctionTable Table1D;
  vtkRaystageResourceSet ModuleResources;
  vtkRaystageEmptySpace EmptySpace;
  vtkRaystageStepLengths StepLengths;
  vtkRaystageProxySource ProxySource;
  std::unique_ptr<vtkRaystageProgramCache> Programs;
  bool FrameProgramAsked = false;
  bool FrameProgramFailed = false;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageRayCaster.h
