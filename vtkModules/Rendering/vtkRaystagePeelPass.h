/**
 * @file    vtkRaystagePeelPass.h
 * @brief   The frame's image as VTK's dual depth peeling asks for it: the volume between translucent layers.
 *
 * With a renderer's UseDepthPeeling and UseDepthPeelingForVolumes (ParaView's
 * *Depth Peeling* and *Depth Peeling for Volumes*, both on by default) and
 * translucent geometry in the scene, vtkDualDepthPeelingPass draws the volume
 * several times a frame, from its volumetric pass: once before the peels, once
 * per peel and once for what the peels did not reach, each time into its own
 * targets and between depths it holds in textures (the translucent layers peeled
 * so far). It tells a volume mapper which of those it asks for through the
 * vtkOpenGLRenderPass::RenderPasses() key of the volume and the pass's shader
 * hooks, and gives its textures through SetShaderParameters.
 *
 * This pass reads the stage from those hooks (Find) and draws the frame's modules
 * with the part of shaders/parts/peel/ of that stage (Run): each of the ray's
 * segments between the stage's depths is a range of its lattice samples
 * (parts/peel/segment), so the segments a frame draws take each sample of the
 * unpeeled ray once and the peeling composites them with the layers, each at its
 * depth in the volume. A configuration whose rays do not composite "over" (MIP,
 * Average, ...; a debug view) is warned about once and drawn whole behind the
 * translucent layers (parts/peel/unpeeled); a stage it does not know, once, and
 * not drawn.
 */
#ifndef vtkRaystagePeelPass_h
#define vtkRaystagePeelPass_h

#include "vtkRaystagePass.h"

#include <string> // for std::string

class vtkDualDepthPeelingPass;
class vtkWindow;

class vtkRaystagePeelPass : public vtkRaystagePass
{
public:
  vtkRaystagePeelPass();
  ~vtkRaystagePeelPass() override;

  /**
   * Reads what the frame is drawn for: false outside dual depth peeling (the
   * frame draws its own image), true inside it (then Run draws, or draws
   * nothing for a stage it does not know or a later stage of an unpeeled
   * configuration).
   */
  bool Find(const vtkRaystageFrame& frame);

  /// The stage of the last Find (None outside depth peeling or where unknown).
  vtkRaystagePeel GetStage() const { return this->Stage; }

  /// Whether the volume passes derived from the frame (statistics, trace) run at this stage.
  bool IsFirstOfFrame() const
  {
    return !this->Unknown &&
      (this->Stage == vtkRaystagePeel::None || this->Stage == vtkRaystagePeel::Outside);
  }

  /// The frame's modules writing what the stage asks for (no depth).
  vtkRaystageShaderConfiguration Configure(const vtkRaystageFramePlan& plan) const override;
  void Run(const vtkRaystageFrame& frame) override;
  void Release(vtkWindow*) override {}

  /// Why a frame's rays cannot be cut into segments, or "" where they can.
  static std::string WhyUnpeelable(const vtkRaystageFramePlan& plan);

private:
  void WarnOnce(const vtkRaystageFrame& frame, const std::string& warning);

  vtkDualDepthPeelingPass* Peeling = nullptr; ///< of the last Find, nullptr outside it
  vtkRaystagePeel Stage = vtkRaystagePeel::None;
  bool Unknown = false; ///< the last Find's peeling pass asked for a stage this pass does not know
  std::string LastWarning;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystagePeelPass.h
