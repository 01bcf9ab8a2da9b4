/**
 * @file    vtkRaystagePass.h
 * @brief   A pass of the ray traversal derived from the frame, and the frame it runs from.
 *
 * A pass (statistics, ray trace, stage capture, the rounds that combine pieces
 * on several ranks) draws the frame's modules with a change of its own (its
 * Output module, a counter, a trace) into a target of its own, after or
 * instead of the frame's image. It states that change (Configure) and runs
 * from the one vtkRaystageFrame, as VTK's render passes run from a
 * vtkRenderState: the mapper plans, prepares the resources, draws and runs its
 * passes, and no pass needs more than this.
 */
#ifndef vtkRaystagePass_h
#define vtkRaystagePass_h

#include "vtkRaystageShaderComposer.h" // for vtkRaystageShaderConfiguration

#include <string> // for std::string

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkRaystageMessages;
class vtkRaystageRayCaster;
class vtkRenderer;
class vtkVolume;
class vtkWindow;
struct vtkRaystageFramePlan;

/// One frame: what every pass reads.
struct vtkRaystageFrame
{
  vtkOpenGLRenderWindow* Window = nullptr;
  vtkRenderer* Renderer = nullptr;
  vtkVolume* Volume = nullptr;
  vtkImageData* Image = nullptr;
  const vtkRaystageFramePlan* Plan = nullptr;
  vtkRaystageRayCaster* RayCaster = nullptr; ///< draws one ray traversal with the frame's resources
  vtkRaystageMessages* Messages = nullptr;   ///< errors and warnings, said once
};

class vtkRaystagePass
{
public:
  vtkRaystagePass() = default;
  virtual ~vtkRaystagePass() = default;
  vtkRaystagePass(const vtkRaystagePass&) = delete;
  void operator=(const vtkRaystagePass&) = delete;

  /// The frame's configuration as this pass draws it (by default the frame's own).
  virtual vtkRaystageShaderConfiguration Configure(const vtkRaystageFramePlan& plan) const;
  /// Draws into the pass's target and reads what it needs back.
  virtual void Run(const vtkRaystageFrame& frame) = 0;
  virtual void Release(vtkWindow* window) = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystagePass.h
