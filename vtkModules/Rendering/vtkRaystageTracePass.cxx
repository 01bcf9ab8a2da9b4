// VTK-HeaderTest-Exclude: vtkRaystageTracePass.cxx
#include "vtkRaystageTracePass.h"

#include "vtkRaystageFramePlan.h"
#include "vtkRaystageMessages.h"
#include "vtkRaystageModules.h"
#include "vtkRaystageProgramCache.h"
#include "vtkRaystageRayCaster.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtk_glew.h"

vtkRaystageTracePass::vtkRaystageTracePass() = default;
vtkRaystageTracePass::~vtkRaystageTracePass() = default;

void vtkRaystageTracePass::Request(int x, int y)
{
  this->Pending = true;
  this->Pixel[0] = x;
  this->Pixel[1] = y;
}

vtkRaystageShaderConfiguration vtkRaystageTracePass::Configure(
  const vtkRaystageFramePlan& plan) const
{
  vtkRaystageShaderConfiguration tracing = plan.Config;
  tracing.Trace = true;
  return tracing;
}

std::string vtkRaystageTracePass::CompositingEndReason(const vtkRaystageFramePlan& plan)
{
  const vtkRaystageModule* compositing = plan.Config.Get(vtkRaystageSlot::Compositing);
  if (compositing->EndsAtHit)
  {
    return "Hit";
  }
  return compositing->TerminatesEarly ? "EarlyTermination" : "CompositingEnded";
}

bool vtkRaystageTracePass::CanTrace(const vtkRaystageFrame& frame) const
{
  const vtkRaystageFramePlan& plan = *frame.Plan;
  const int* pixel = this->Pixel;
  if (pixel[0] < plan.Origin[0] || pixel[1] < plan.Origin[1] ||
    pixel[0] >= plan.Origin[0] + plan.Size[0] || pixel[1] >= plan.Origin[1] + plan.Size[1])
  {
    frame.Messages->Error("Raystage: TracePixel(" + std::to_string(pixel[0]) + ", " +
      std::to_string(pixel[1]) + ") lies outside the renderer's viewport");
    return false;
  }
  if (!vtkRaystageRayTrace::IsSupported(frame.Window))
  {
    frame.Messages->Error("Raystage: the ray trace needs shader storage buffers (OpenGL 4.3)");
    return false;
  }
  return true;
}

void vtkRaystageTracePass::Run(const vtkRaystageFrame& frame)
{
  this->Pending = false;
  if (!this->CanTrace(frame))
  {
    return;
  }
  const vtkRaystageShaderConfiguration tracing = this->Configure(*frame.Plan);
  vtkShaderProgram* program = frame.RayCaster->FindOrBuildProgram(frame, tracing, false);
  std::string error;
  if (!program || !vtkRaystageProgramCache::Use(frame.Window, program) ||
    !this->Trace.Begin(program, vtkRaystageRayCaster::MaxStepsPerRay, error))
  {
    frame.Messages->Error(error.empty() ? "Raystage: the ray trace program did not build" : error);
    return;
  }
  vtkOpenGLState* state = frame.Window->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglScissor savedScissor(state);
  vtkOpenGLState::ScopedglColorMask savedColorMask(state);
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglScissor(this->Pixel[0], this->Pixel[1], 1, 1);
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE); // the image stays as drawn
  vtkRaystageRayCaster::DrawOverScene(
    frame, [&] { frame.RayCaster->Draw(frame, program, tracing); });
  this->LastTrace = this->Trace.Read(frame.RayCaster->GetVolume().GetDataRange(), this->Pixel,
    CompositingEndReason(*frame.Plan));
}

void vtkRaystageTracePass::Release(vtkWindow* window)
{
  this->Trace.Release(window);
}
