// VTK-HeaderTest-Exclude: vtkRaystageStageCapturePass.cxx
#include "vtkRaystageStageCapturePass.h"

#include "vtkRaystageFramePlan.h"
#include "vtkRaystageMessages.h"
#include "vtkRaystageMatrixUtilities.h"
#include "vtkRaystageModules.h"
#include "vtkRaystageRayCaster.h"

#include "vtkOpenGLRenderWindow.h"

namespace
{
using M = vtkRaystageModes;
using Role = vtkRaystageModuleRole;
} // namespace

vtkRaystageStageCapturePass::vtkRaystageStageCapturePass() = default;
vtkRaystageStageCapturePass::~vtkRaystageStageCapturePass() = default;

bool vtkRaystageStageCapturePass::CaptureProxyStage(const vtkRaystageFrame& frame)
{
  const vtkRaystageFramePlan& plan = *frame.Plan;
  float textureToClip[16];
  vtkRaystageMatrixUtilities::ToColumnMajor(plan.TextureToClip, textureToClip);
  if (!this->Capture.DrawProxy(
        frame.Window, frame.RayCaster->ProxyTriangles(frame).Corners, textureToClip, plan.Mirrored))
  {
    frame.Messages->Error("Raystage: the stage capture's proxy program did not build.");
    return false;
  }
  return true;
}

bool vtkRaystageStageCapturePass::CaptureRayStage(
  const vtkRaystageFrame& frame, const RayStage& stage)
{
  // The frame's modules with the stage's output: its own program-cache entry
  // (the Final one with the frame's depth is the frame's program itself).
  vtkRaystageShaderConfiguration config = frame.Plan->Config;
  config.Set(vtkRaystageSlot::Output, stage.Output);
  if (stage.Output->Needs & RS_NEEDS_SAMPLE_COUNTS)
  {
    config.Set(vtkRaystageSlot::Statistics, vtkRaystageModules::Get(Role::Counting));
  }
  config.WritesDepth = stage.WritesDepth;
  vtkShaderProgram* program = frame.RayCaster->FindOrBuildProgram(frame, config, false);
  if (!program)
  {
    frame.Messages->Error("Raystage: the stage capture's " + stage.Output->Name +
      " program did not build; no stages were captured.");
    return false;
  }
  this->Capture.DrawStage(
    frame.Window, stage.Stage, [&] { frame.RayCaster->Draw(frame, program, config); });
  return true;
}

bool vtkRaystageStageCapturePass::CaptureRayStages(const vtkRaystageFrame& frame)
{
  const vtkRaystageFramePlan& plan = *frame.Plan;
  const bool hasDepth = plan.Config.Get(vtkRaystageSlot::Compositing)->HasDepth;
  const RayStage stages[] = {
    { M::STAGE_ENTRY_POINTS, vtkRaystageModules::Find(vtkRaystageSlot::Output, M::ENTRY_POINTS),
      true, false },
    { M::STAGE_EXIT_POINTS, vtkRaystageModules::Find(vtkRaystageSlot::Output, M::EXIT_POINTS), true,
      false },
    { M::STAGE_SAMPLE_COUNT, vtkRaystageModules::Get(Role::StatisticsOutput), true, false },
    { M::STAGE_SKIPPED_FRACTION, vtkRaystageModules::Get(Role::SkippedFractionOutput),
      plan.Skipping, false },
    { M::STAGE_DEPTH, vtkRaystageModules::Get(Role::DepthOutput), hasDepth, true },
    { M::STAGE_FINAL_COLOUR, vtkRaystageModules::Find(vtkRaystageSlot::Output, M::FINAL), true,
      plan.WritesDepth },
  };
  for (const RayStage& stage : stages)
  {
    if (stage.Drawn && !this->CaptureRayStage(frame, stage))
    {
      return false;
    }
  }
  return true;
}

void vtkRaystageStageCapturePass::Run(const vtkRaystageFrame& frame)
{
  this->Pending = false;
  const vtkRaystageFramePlan& plan = *frame.Plan;
  vtkRaystageStageCapture& capture = this->Capture;
  capture.Begin(plan.Size);
  if (!this->CaptureProxyStage(frame) || !this->CaptureRayStages(frame))
  {
    capture.Release(frame.Window);
    return;
  }
  if (!plan.Skipping)
  {
    capture.FillEmpty(M::STAGE_SKIPPED_FRACTION, M::STAGE_ENTRY_POINTS); // nothing skipped
  }
  if (!plan.Config.Get(vtkRaystageSlot::Compositing)->HasDepth)
  {
    capture.FillEmpty(M::STAGE_DEPTH, -1); // this compositing writes no depth
  }
  capture.Finish();
  capture.Release(frame.Window); // no GPU memory held between captures
}

void vtkRaystageStageCapturePass::Release(vtkWindow* window)
{
  this->Capture.Release(window);
}
