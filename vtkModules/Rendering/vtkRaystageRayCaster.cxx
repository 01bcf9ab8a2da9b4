// VTK-HeaderTest-Exclude: vtkRaystageRayCaster.cxx
#include "vtkRaystageRayCaster.h"

#include "vtkRaystageMaskTextures.h"

#include "vtkRaystageEntryExitProvider.h"
#include "vtkRaystageFramePlan.h"
#include "vtkRaystageMessages.h"
#include "vtkRaystageMatrixUtilities.h"
#include "vtkRaystageModuleUniforms.h"
#include "vtkRaystagePass.h"
#include "vtkRaystageProgramCache.h"

#include "vtkMatrix4x4.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>

namespace
{
using Slot = vtkRaystageSlot;
} // namespace

vtkRaystageRayCaster::vtkRaystageRayCaster()
  : Programs(new vtkRaystageProgramCache)
{
}

vtkRaystageRayCaster::~vtkRaystageRayCaster() = default;

void vtkRaystageRayCaster::ResetPrograms(size_t capacity)
{
  this->Programs.reset(new vtkRaystageProgramCache(capacity));
}

vtkRaystageResourceContext vtkRaystageRayCaster::MakeResourceContext(
  const vtkRaystageFrame& frame) const
{
  const vtkRaystageFramePlan& plan = *frame.Plan;
  vtkRaystageResourceContext context;
  context.Window = frame.Window;
  context.Image = frame.Image;
  context.Property = frame.Volume->GetProperty();
  context.PropMatrix = frame.Volume->GetMatrix();
  context.TextureToWorld = plan.TextureToWorld;
  context.SamplingRate = plan.SamplingRate;
  context.UnitDistance = plan.UnitDistance;
  context.GradientArrayName = plan.GradientArrayName;
  context.Volume = &this->Volume;
  context.Table1D = &this->Table1D;
  vtkRaystageMaskTextures::FillContext(frame.Volume->GetMapper(), context);
  return context;
}

bool vtkRaystageRayCaster::PrepareResources(
  const vtkRaystageFrame& frame, std::vector<std::string>& warnings)
{
  vtkRaystageResourceContext context = this->MakeResourceContext(frame);
  context.Warnings = &warnings;
  return this->ModuleResources.Prepare(frame.Plan->Config.Resources(), context);
}

vtkShaderProgram* vtkRaystageRayCaster::FindOrBuildProgram(
  const vtkRaystageFrame& frame, const vtkRaystageShaderConfiguration& config, bool remember)
{
  const bool framesOwn = !this->FrameProgramAsked;
  this->FrameProgramAsked = true;
  if (this->FrameProgramFailed)
  {
    return nullptr; // derived from the frame's program, which does not compile (said)
  }
  std::string error;
  bool built = false;
  vtkShaderProgram* program = this->Programs->Get(
    frame.Window, config, frame.Volume->GetShaderProperty(), remember, error, &built);
  if (!error.empty())
  {
    frame.Messages->Error("Raystage: " + error);
  }
  this->FrameProgramFailed = framesOwn && !built;
  return program;
}

void vtkRaystageRayCaster::DrawOverScene(
  const vtkRaystageFrame& frame, const std::function<void()>& draw)
{
  const vtkRaystageFramePlan& plan = *frame.Plan;
  vtkOpenGLState* state = frame.Window->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(state);
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  state->vtkglViewport(plan.Origin[0], plan.Origin[1], plan.Size[0], plan.Size[1]);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  draw();
}

void vtkRaystageRayCaster::Draw(const vtkRaystageFrame& frame, vtkShaderProgram* program,
  const vtkRaystageShaderConfiguration& config)
{
  vtkRaystageProgramCache::Use(frame.Window, program);
  vtkOpenGLState* state = frame.Window->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedCull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(state);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDepthMask(GL_FALSE);
  if (config.WritesDepth)
  {
    this->BindDepthOutput(frame, program);
  }
  this->BindResources(frame, program, config);
  this->SetUniforms(frame, program, config);
  this->Programs->DrawQuad(program);
  this->UnbindResources(frame, config);
  if (config.WritesDepth)
  {
    frame.Plan->EntryExit->GetSceneDepth()->Deactivate();
  }
}

void vtkRaystageRayCaster::BindDepthOutput(const vtkRaystageFrame& frame, vtkShaderProgram* program)
{
  // GL_ALWAYS: the volume's own composition is unchanged; parts/depth/write puts
  // back the incoming depth wherever the threshold is not reached.
  const vtkRaystageFramePlan& plan = *frame.Plan;
  vtkOpenGLState* state = frame.Window->GetState();
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_ALWAYS);
  state->vtkglDepthMask(GL_TRUE);
  vtkTextureObject* incoming = plan.EntryExit->GetSceneDepth();
  incoming->Activate();
  program->SetUniformi("in_depthIncoming", incoming->GetTextureUnit());
  program->SetUniformf("in_depthThreshold", static_cast<float>(plan.DepthThreshold));
  const vtkRaystageModule* classification = plan.Config.Get(Slot::Classification);
  program->SetUniformf(
    "in_depthStepEnd", classification && classification->StepsEndAtSamples ? 0.0f : 0.5f);
  // The depth of a texture position is taken where the proxy draws it: through
  // a moved proxy's affine map back to its position (exact for translated,
  // scaled, rotated proxies; the affine fit of a bent one).
  vtkNew<vtkMatrix4x4> toClip;
  toClip->DeepCopy(plan.TextureToClip);
  if (plan.DeformedProxy)
  {
    vtkNew<vtkMatrix4x4> textureToPosition;
    vtkMatrix4x4::Invert(this->ProxySource.GetPositionToTexture(), textureToPosition);
    vtkMatrix4x4::Multiply4x4(plan.TextureToClip, textureToPosition, toClip);
  }
  float textureToClip[16];
  vtkRaystageMatrixUtilities::ToColumnMajor(toClip, textureToClip);
  program->SetUniformMatrix4x4("in_textureToClip", textureToClip);
}

void vtkRaystageRayCaster::BindResources(const vtkRaystageFrame& frame, vtkShaderProgram* program,
  const vtkRaystageShaderConfiguration& config)
{
  this->Volume.Bind(program);
  this->Table1D.Bind(program, this->Volume.GetDataRange());
  this->ModuleResources.Bind(config.Resources(), program, this->MakeResourceContext(frame));
  frame.Plan->EntryExit->Bind(program);
  if (this->EmptySpace.GetDistanceTexture()->GetHandle())
  {
    this->EmptySpace.GetDistanceTexture()->Activate();
    this->EmptySpace.SetUniforms(program);
  }
  if (config.AdaptiveSteps)
  {
    this->StepLengths.Bind(program);
  }
}

void vtkRaystageRayCaster::UnbindResources(
  const vtkRaystageFrame& frame, const vtkRaystageShaderConfiguration& config)
{
  this->Volume.UnbindVolume();
  this->Table1D.Unbind();
  this->ModuleResources.Unbind(config.Resources());
  frame.Plan->EntryExit->Unbind();
  if (this->EmptySpace.GetDistanceTexture()->GetHandle())
  {
    this->EmptySpace.GetDistanceTexture()->Deactivate();
  }
  if (config.AdaptiveSteps)
  {
    this->StepLengths.Unbind();
  }
}

void vtkRaystageRayCaster::SetUniforms(const vtkRaystageFrame& frame, vtkShaderProgram* program,
  const vtkRaystageShaderConfiguration& config)
{
  const vtkRaystageFramePlan& plan = *frame.Plan;
  vtkRaystageModuleUniforms::SkeletonInputs inputs;
  inputs.TextureToWorld = plan.TextureToWorld;
  inputs.ViewportSize = plan.Size;
  inputs.Dimensions = this->Volume.GetDimensions();
  inputs.DataRange = this->Volume.GetDataRange();
  inputs.SamplingRate = plan.SamplingRate;
  inputs.MaxSteps = MaxStepsPerRay;
  inputs.UnitDistance = plan.UnitDistance;
  inputs.LatticeMin = plan.LatticeMin;
  inputs.LatticeMax = plan.LatticeMax;
  inputs.OwnedMin = plan.OwnedMin;
  inputs.OwnedMax = plan.OwnedMax;
  inputs.InternalFacesLow = plan.InternalFacesLow;
  inputs.InternalFacesHigh = plan.InternalFacesHigh;
  vtkRaystageModuleUniforms::SetSkeleton(program, inputs);
  if (config.Get(Slot::Compositing)->TerminatesEarly)
  {
    program->SetUniformf("in_earlyRayTermination", static_cast<float>(plan.EarlyRayTermination));
  }
  const vtkRaystageUniformContext context{ frame.Renderer, frame.Volume->GetProperty(),
    this->Volume.GetDataRange(), frame.Image, plan.TextureToWorld, frame.Volume->GetMatrix() };
  for (const vtkRaystageModule* module : config.Modules)
  {
    if (module && module->SetUniforms)
    {
      module->SetUniforms(program, context);
    }
  }
  if (!config.Override(Slot::Shading).empty())
  {
    vtkRaystageModuleUniforms::SetLighting(program, context); // a user's shading may light
  }
}

const raystage::ProxyTriangles& vtkRaystageRayCaster::ProxyTriangles(const vtkRaystageFrame& frame)
{
  const vtkRaystageFramePlan& plan = *frame.Plan;
  return this->ProxySource.Triangles(frame.Image, plan.Proxy,
    plan.TightProxy ? &this->EmptySpace.GetTightPlanes() : nullptr,
    this->EmptySpace.GetNumberOfClassifications(), plan.CropBox);
}

void vtkRaystageRayCaster::Release(vtkWindow* window)
{
  this->Volume.Release(window);
  this->Table1D.Release(window);
  this->ModuleResources.Release(window);
  this->EmptySpace.ReleaseGraphicsResources(window);
  this->StepLengths.Release(window);
  this->Programs->Release(window);
}
