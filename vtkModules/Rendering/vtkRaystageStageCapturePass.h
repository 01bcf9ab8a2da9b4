/**
 * @file    vtkRaystageStageCapturePass.h
 * @brief   Every intermediate image of one frame (vtkRaystageMapper::CaptureStages) as a pass.
 *
 * After the frame's own pass, each ray stage is drawn with the frame's
 * configuration and that stage's Output module into a float target and read
 * back (vtkRaystageStageCapture); the proxy stage rasterises the frame's
 * proxy triangles. The final colour is drawn by the frame's own Final
 * program (its depth setting included). One request, one capture; the GPU
 * targets are freed after it.
 */
#ifndef vtkRaystageStageCapturePass_h
#define vtkRaystageStageCapturePass_h

#include "vtkRaystagePass.h"
#include "vtkRaystageStageCapture.h"

class vtkImageData;
struct vtkRaystageModule;

class vtkRaystageStageCapturePass : public vtkRaystagePass
{
public:
  vtkRaystageStageCapturePass();
  ~vtkRaystageStageCapturePass() override;

  void Request() { this->Pending = true; }
  bool IsPending() const { return this->Pending; }
  /// The stages of the last capture.
  const vtkRaystageStageCapture& GetCapture() const { return this->Capture; }

  void Run(const vtkRaystageFrame& frame) override;
  void Release(vtkWindow* window) override;

private:
  /// One ray stage drawn with a stage's Output module (this frame's, where it has one).
  struct RayStage
  {
    int Stage;
    const vtkRaystageModule* Output;
    bool Drawn;       ///< this frame has the stage
    bool WritesDepth; ///< compiled with parts/depth/write
  };
  bool CaptureProxyStage(const vtkRaystageFrame& frame);
  bool CaptureRayStage(const vtkRaystageFrame& frame, const RayStage& stage);
  /// Every ray stage, or false after reporting the one that did not build.
  bool CaptureRayStages(const vtkRaystageFrame& frame);

  vtkRaystageStageCapture Capture;
  bool Pending = false;
};

#endif
// VTK-HeaderTest-Exclude: vtkRaystageStageCapturePass.h
