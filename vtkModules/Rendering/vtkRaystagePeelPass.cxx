// VTK-HeaderTest-Exclude: vtkRaystagePeelPass.cxx
#include "vtkRaystagePeelPass.h"

#include "vtkRaystageFramePlan.h"
#include "vtkRaystageMatrixUtilities.h"
#include "vtkRaystageMessages.h"
#include "vtkRaystageModes.h"
#include "vtkRaystageModules.h"
#include "vtkRaystageProgramCache.h"
#include "vtkRaystageRayCaster.h"

#include "vtkAbstractVolumeMapper.h"
#include "vtkDualDepthPeelingPass.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkVolume.h"

namespace
{
// The dual depth peeling pass among the render passes the volume is drawn in, or nullptr.
vtkDualDepthPeelingPass* FindPeelingPass(vtkVolume* volume)
{
  vtkInformation* info = volume->GetPropertyKeys();
  vtkInformationObjectBaseVectorKey* key = vtkOpenGLRenderPass::RenderPasses();
  const int passes = info && info->Has(key) ? info->Length(key) : 0;
  for (int i = 0; i < passes; ++i)
  {
    if (auto* peeling = vtkDualDepthPeelingPass::SafeDownCast(info->Get(key, i)))
    {
      return peeling;
    }
  }
  return nullptr;
}

// The stage the pass is in, read from the textures it declares for a volume
// shader (its PreReplaceShaderValues hook): false if not one of the three.
bool ReadStage(vtkDualDepthPeelingPass* peeling, vtkVolume* volume, vtkRaystagePeel& stage)
{
  std::string vertex, geometry, fragment = "//VTK::DepthPeeling::Dec\n";
  if (!peeling->PreReplaceShaderValues(vertex, geometry, fragment, volume->GetMapper(), volume))
  {
    return false;
  }
  const auto declares = [&](const char* name) { return fragment.find(name) != std::string::npos; };
  if (declares("depthRangeTex"))
  {
    stage = vtkRaystagePeel::Remaining;
  }
  else if (declares("lastFrontColorTex") && declares("innerDepthTex"))
  {
    stage = vtkRaystagePeel::Between;
  }
  else if (declares("innerDepthTex") && declares("outerDepthTex"))
  {
    stage = vtkRaystagePeel::Outside;
  }
  else
  {
    return false;
  }
  return true;
}
} // namespace

vtkRaystagePeelPass::vtkRaystagePeelPass() = default;
vtkRaystagePeelPass::~vtkRaystagePeelPass() = default;

bool vtkRaystagePeelPass::Find(const vtkRaystageFrame& frame)
{
  this->Stage = vtkRaystagePeel::None;
  this->Unknown = false;
  this->Peeling = FindPeelingPass(frame.Volume);
  if (!this->Peeling)
  {
    return false;
  }
  if (!ReadStage(this->Peeling, frame.Volume, this->Stage))
  {
    this->Stage = vtkRaystagePeel::None;
    this->Unknown = true;
    this->WarnOnce(frame,
      "Raystage: VTK's dual depth peeling asks for a volume pass Raystage does not know; "
      "the volume is not drawn in it (turn off Depth Peeling for Volumes).");
  }
  return true;
}

std::string vtkRaystagePeelPass::WhyUnpeelable(const vtkRaystageFramePlan& plan)
{
  const vtkRaystageModule* output = plan.Config.Get(vtkRaystageSlot::Output);
  const vtkRaystageModule* compositing = plan.Config.Get(vtkRaystageSlot::Compositing);
  if (!output || output->Mode != vtkRaystageModes::FINAL)
  {
    return "the " + (output ? output->Name : std::string("debug")) + " debug output";
  }
  // Only front-to-back ("over") compositing can be cut into depth segments; on
  // several ranks DVR and ISO say OrderedOver, which is "over" done in float.
  const bool over = compositing &&
    (compositing->PieceCombine == vtkRaystagePieceCombine::Over ||
      compositing->PieceCombine == vtkRaystagePieceCombine::OrderedOver);
  if (!over || plan.CombinesPieces)
  {
    return (compositing ? compositing->Name : std::string("this")) + " compositing";
  }
  return std::string();
}

vtkRaystageShaderConfiguration vtkRaystagePeelPass::Configure(
  const vtkRaystageFramePlan& plan) const
{
  vtkRaystageShaderConfiguration config = plan.Config;
  config.WritesDepth = false; // the peeling's targets have no depth
  config.Peel = this->Stage;
  if (!WhyUnpeelable(plan).empty())
  {
    config.Peel =
      this->Stage == vtkRaystagePeel::Outside ? vtkRaystagePeel::Unpeeled : vtkRaystagePeel::None;
  }
  return config;
}

void vtkRaystagePeelPass::Run(const vtkRaystageFrame& frame)
{
  if (!this->Peeling || this->Unknown)
  {
    return;
  }
  const std::string why = WhyUnpeelable(*frame.Plan);
  if (!why.empty() && this->Stage == vtkRaystagePeel::Outside)
  {
    this->WarnOnce(frame, "Raystage: " + why +
        " cannot be cut at the depths of translucent geometry (depth peeling); the volume is "
        "drawn whole behind the translucent geometry (turn off Depth Peeling for Volumes to "
        "draw it over it).");
  }
  const vtkRaystageShaderConfiguration config = this->Configure(*frame.Plan);
  if (config.Peel == vtkRaystagePeel::None)
  {
    return; // a later stage of an unpeeled frame: drawn whole already
  }
  vtkShaderProgram* program = frame.RayCaster->FindOrBuildProgram(frame, config, false);
  if (!program || !vtkRaystageProgramCache::Use(frame.Window, program))
  {
    return;
  }
  // The pass's textures are active already: it names their units.
  this->Peeling->SetShaderParameters(program, frame.Volume->GetMapper(), frame.Volume);
  float textureToClip[16];
  vtkRaystageMatrixUtilities::ToColumnMajor(frame.Plan->TextureToClip, textureToClip);
  program->SetUniformMatrix4x4("in_peelTextureToClip", textureToClip);
  // Its targets are the viewport's size, drawn from (0, 0); its blending stays.
  vtkOpenGLState* state = frame.Window->GetState();
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  state->vtkglViewport(0, 0, frame.Plan->Size[0], frame.Plan->Size[1]);
  frame.RayCaster->Draw(frame, program, config);
  if (why.empty())
  {
    this->LastWarning.clear(); // a later failure is news again
  }
}

void vtkRaystagePeelPass::WarnOnce(const vtkRaystageFrame& frame, const std::string& warning)
{
  if (warning != this->LastWarning)
  {
    this->LastWarning = warning;
    frame.Messages->Warning(warning);
  }
}
