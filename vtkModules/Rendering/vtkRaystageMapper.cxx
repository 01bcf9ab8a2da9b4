#include "vtkRaystageMapper.h"

#include "vtkRaystageBoxEntryExit.h"
#include "vtkRaystageEmptySpace.h"
#include "vtkRaystageEntryExitPoints.h"
#include "vtkRaystageFramePlan.h"
#include "vtkRaystageMatrixUtilities.h"
#include "vtkRaystageModuleChoice.h"
#include "vtkRaystageModuleUniforms.h"
#include "vtkRaystageModules.h"
#include "vtkRaystagePieceCompositor.h"
#include "vtkRaystageRayTrace.h"
#include "vtkRaystageProgramCache.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRaystageProxySource.h"
#include "vtkRaystageResources.h"
#include "vtkRaystageScalars.h"
#include "vtkRaystageShaderComposer.h"
#include "vtkRaystageStageCapture.h"
#include "vtkRaystageStatisticsPass.h"

#include "ScreenRectangle.h"

#include <glm/gtc/type_ptr.hpp>

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTable.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkRaystageMapper);

namespace
{
using Slot = vtkRaystageSlot;

// Upper bound on samples per ray, a guard against absurd sampling rates.
constexpr int MaxStepsPerRay = 16384;
// The Output module of the statistics pass (not a DebugOutput choice).
constexpr int StatisticsOutput = -1;
// The modules of the two passes that combine pieces on several ranks.
const char* const PartialOutput = "Partial";
const char* const ResolveOutput = "Resolve";
const char* const PieceOrderOutput = "PieceOrder";
const char* const ResumedCompositing = "MIDAResumed";
const char* const ResolveEntryExit = "Everywhere";

std::string TextOrEmpty(const char* text)
{
  return text ? text : "";
}

// Runs `draw` in the frame's viewport, its premultiplied colour composited
// over the scene ("over"), and restores the state it changed.
void DrawOverScene(
  vtkOpenGLRenderWindow* window, const vtkRaystageFramePlan& plan, const std::function<void()>& draw)
{
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedBlend(state, GL_BLEND);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(state);
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  state->vtkglViewport(plan.Origin[0], plan.Origin[1], plan.Size[0], plan.Size[1]);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  draw();
}

// Confines the ray traversal to the pixels the piece's owned box can cover
// (rays are cast only there: a fragment elsewhere would only discard), within
// a scissor box already set. The whole viewport where the box reaches around
// the camera. The caller saves and restores the scissor state.
void ScissorToOwnedBox(vtkOpenGLState* state, const vtkRaystageFramePlan& plan)
{
  // vtkMatrix4x4 is row-major, glm column-major.
  const glm::dmat4 toClip = glm::transpose(glm::make_mat4(plan.TextureToClip->GetData()));
  const double box[6] = { plan.OwnedMin[0], plan.OwnedMax[0], plan.OwnedMin[1], plan.OwnedMax[1],
    plan.OwnedMin[2], plan.OwnedMax[2] };
  raystage::PixelRectangle r;
  if (!raystage::ProjectedBoxRectangle(toClip, box, plan.Origin, plan.Size, r))
  {
    return;
  }
  if (state->GetEnumState(GL_SCISSOR_TEST))
  {
    int current[4];
    state->vtkglGetIntegerv(GL_SCISSOR_BOX, current);
    const int x0 = std::max(r.X, current[0]), y0 = std::max(r.Y, current[1]);
    const int x1 = std::min(r.X + r.Width, current[0] + current[2]);
    const int y1 = std::min(r.Y + r.Height, current[1] + current[3]);
    r = { x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0) };
  }
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglScissor(r.X, r.Y, r.Width, r.Height);
}

} // namespace

vtkRaystageMapper::vtkRaystageMapper()
  : Resources(new vtkRaystageResourceSet)
  , EmptySpace(new vtkRaystageEmptySpace)
  , Programs(new vtkRaystageProgramCache)
  , ProxySource(new vtkRaystageProxySource)
  , StatisticsPass(new vtkRaystageStatisticsPass)
  , PieceCompositor(new vtkRaystagePieceCompositor)
  , RayTrace(new vtkRaystageRayTrace)
  , StageCapture(new vtkRaystageStageCapture)
  , EntryExitTimer(new vtkOpenGLRenderTimer)
  , RayTraversalTimer(new vtkOpenGLRenderTimer)
{
  this->SetNumberOfInputPorts(2);
  this->SetGradientArrayName("Gradient");
}

vtkRaystageMapper::~vtkRaystageMapper()
{
  this->SetGradientArrayName(nullptr);
  this->SetGradientShader(nullptr);
  this->SetClassificationShader(nullptr);
  this->SetShadingShader(nullptr);
  this->SetCompositingShader(nullptr);
}

int vtkRaystageMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkRaystageMapper::SetProxyGeometryConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkRaystageMapper::SetProxyGeometryData(vtkPolyData* proxy)
{
  this->SetInputDataObject(1, proxy);
}

bool vtkRaystageMapper::HasModule(int slot, int mode)
{
  const auto s = static_cast<Slot>(slot);
  if (vtkRaystageModules::Find(s, mode))
  {
    return true;
  }
  vtkErrorMacro(<< "Raystage: the " << vtkRaystageModules::SlotName(s) << " slot has no module "
                << "of mode " << mode << "; the setting stays.");
  return false;
}

#define RAYSTAGE_MODE_SETTER(Name, SlotValue)                                                      \
  void vtkRaystageMapper::Set##Name(int mode)                                                      \
  {                                                                                                \
    if (mode != this->Name && this->HasModule(static_cast<int>(SlotValue), mode))                  \
    {                                                                                              \
      this->Name = mode;                                                                           \
      this->Modified();                                                                            \
    }                                                                                              \
  }
RAYSTAGE_MODE_SETTER(GradientMode, Slot::Gradient)
RAYSTAGE_MODE_SETTER(ClassificationMode, Slot::Classification)
RAYSTAGE_MODE_SETTER(ShadingMode, Slot::Shading)
RAYSTAGE_MODE_SETTER(CompositingMode, Slot::Compositing)
#undef RAYSTAGE_MODE_SETTER

void vtkRaystageMapper::SetFiniteClamped(const char* name, double value, double lo, double hi,
                                         double& member)
{
  if (std::isnan(value))
  {
    vtkErrorMacro(<< "Raystage: " << name << " NaN refused; it stays " << member << ".");
    return;
  }
  const double clamped = std::min(std::max(value, lo), hi);
  if (clamped != member)
  {
    member = clamped;
    this->Modified();
  }
}

void vtkRaystageMapper::SetSamplingRate(double rate)
{
  this->SetFiniteClamped("SamplingRate", rate, 0.01, 64.0, this->SamplingRate);
}

void vtkRaystageMapper::SetEarlyRayTermination(double threshold)
{
  this->SetFiniteClamped("EarlyRayTermination", threshold, 0.0, 1.0, this->EarlyRayTermination);
}

void vtkRaystageMapper::SetDepthThreshold(double threshold)
{
  this->SetFiniteClamped("DepthThreshold", threshold, 0.0, 1.0, this->DepthThreshold);
}

void vtkRaystageMapper::SetInteractiveSamplingRate(double rate)
{
  this->SetFiniteClamped("InteractiveSamplingRate", rate, 0.01, 64.0,
                         this->InteractiveSamplingRate);
}

void vtkRaystageMapper::SetInteractiveUpdateRate(double rate)
{
  this->SetFiniteClamped("InteractiveUpdateRate", rate, 0.0, 1000.0, this->InteractiveUpdateRate);
}

void vtkRaystageMapper::SetEntryExitProvider(vtkRaystageEntryExitProvider* provider)
{
  if (provider != this->EntryExitProvider)
  {
    this->EntryExitProvider = provider;
    this->Modified();
  }
}

vtkRaystageEntryExitProvider* vtkRaystageMapper::GetEntryExitProvider()
{
  return this->EntryExitProvider;
}

const std::string& vtkRaystageMapper::GetFragmentShaderSource() const
{
  return this->Programs->GetLastGoodSource();
}

int vtkRaystageMapper::GetNumberOfProgramBuilds() const
{
  return this->Programs->GetNumberOfBuilds();
}

int vtkRaystageMapper::GetNumberOfCachedPrograms() const
{
  return this->Programs->GetNumberOfPrograms();
}

void vtkRaystageMapper::SetProgramCacheCapacity(int capacity)
{
  if (capacity < 2 || static_cast<size_t>(capacity) == this->Programs->GetCapacity())
  {
    return;
  }
  this->Programs.reset(new vtkRaystageProgramCache(static_cast<size_t>(capacity)));
  this->Modified();
}

int vtkRaystageMapper::GetProgramCacheCapacity() const
{
  return static_cast<int>(this->Programs->GetCapacity());
}

void vtkRaystageMapper::ReportConfigurationNote(const std::string& message)
{
  if (!message.empty() && message != this->LastConfigurationNote)
  {
    vtkWarningMacro(<< message);
  }
  this->LastConfigurationNote = message;
}

void vtkRaystageMapper::ReportError(const std::string& message)
{
  if (message != this->LastError)
  {
    this->LastError = message;
    vtkErrorMacro(<< message);
  }
}

double* vtkRaystageMapper::GetBounds()
{
  double* bounds = this->Superclass::GetBounds();
  if (!std::all_of(bounds, bounds + 6, [](double b) { return std::isfinite(b); }))
  {
    vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
    const double* o = image ? image->GetOrigin() : bounds;
    const double* s = image ? image->GetSpacing() : bounds;
    this->ReportError("Raystage: the image's bounds are not finite (origin " + std::to_string(o[0]) +
      ", " + std::to_string(o[1]) + ", " + std::to_string(o[2]) + "; spacing " +
      std::to_string(s[0]) + ", " + std::to_string(s[1]) + ", " + std::to_string(s[2]) +
      "); nothing is drawn.");
  }
  // A box the camera culls before Render (smaller than its near plane allows) says why here.
  auto* input = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  const std::string geometry = input ? vtkRaystageScalars::CheckGeometry(input) : std::string();
  if (!geometry.empty())
  {
    this->ReportError(geometry);
  }
  return bounds;
}

vtkImageData* vtkRaystageMapper::GetInputImage()
{
  for (int port = 0; port < 2; ++port)
  {
    if (this->GetNumberOfInputConnections(port) > 0 && this->GetInputAlgorithm(port, 0))
    {
      this->GetInputAlgorithm(port, 0)->Update();
    }
  }
  vtkDataObject* input = this->GetInputDataObject(0, 0);
  vtkImageData* image = vtkImageData::SafeDownCast(input);
  if (!image)
  {
    this->ReportError("Raystage renders vtkImageData; the input is " +
                      std::string(input ? input->GetClassName() : "missing") + ".");
  }
  return image;
}

vtkDataArray* vtkRaystageMapper::SelectScalars(vtkImageData* image, vtkVolumeProperty* property)
{
  std::string error;
  // Components drawn together (as the stock mapper draws them) whatever the vector mode asks.
  vtkDataArray* whole = vtkRaystageScalars::Select(image, this->ScalarMode, this->ArrayAccessMode,
    this->ArrayId, this->ArrayName, vtkRaystageScalars::COMPONENT, 0, error);
  const int components = whole ? whole->GetNumberOfComponents() : 1;
  this->DrawnComponents =
    vtkRaystageModuleChoice::ReadsAllComponents(components, property, this->VectorMode)
    ? components
    : 1;
  if (this->DrawnComponents > 1)
  {
    return whole;
  }
  error.clear();
  vtkDataArray* scalars =
    vtkRaystageScalars::Select(image, this->ScalarMode, this->ArrayAccessMode, this->ArrayId,
                               this->ArrayName, this->VectorMode, this->VectorComponent, error);
  if (!scalars)
  {
    this->ReportError(error);
  }
  return scalars;
}

vtkPolyData* vtkRaystageMapper::GetUsableProxy()
{
  vtkPolyData* connected = this->GetNumberOfInputConnections(1) > 0
    ? vtkPolyData::SafeDownCast(this->GetInputDataObject(1, 0))
    : nullptr;
  std::string warning;
  vtkPolyData* proxy = this->ProxySource->Usable(connected, warning);
  if (!warning.empty())
  {
    this->ReportError(warning);
  }
  return proxy;
}

//------------------------------------------------------------------------------
// The frame plan.

void vtkRaystageMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  vtkRaystageModules::RefreshShaderDirectory(); // edited live module files compile now
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkImageData* image = window && vol && vol->GetProperty() ? this->GetInputImage() : nullptr;
  vtkDataArray* scalars = image ? this->SelectScalars(image, vol->GetProperty()) : nullptr;
  // On several ranks every rank gets here every frame: the collectives below
  // are made whether this rank has data or not.
  vtkRaystageSharedRanges sharedRanges;
  const vtkRaystageSharedRanges* shared = this->ShareDataRanges(scalars, sharedRanges);
  vtkRaystageFramePlan plan;
  const bool drawn = scalars && this->DrawPiece(window, ren, image, scalars, vol, shared, plan);
  if (this->CombinesPieces())
  {
    this->CompositePieces(window, ren, vol, plan, drawn);
  }
  this->RecordStatistics(plan);
  // Every rank's texture bytes (collective as the data range above).
  const auto mine =
    static_cast<vtkIdType>(drawn ? this->Resources->Volume.GetResidentTextureBytes() : 0);
  this->PieceCompositor->ShareBytes(
    mine, this->Statistics.TextureBytesAllRanks, this->Statistics.TextureBytesLargestRank);
}

bool vtkRaystageMapper::DrawPiece(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
                                  vtkImageData* image, vtkDataArray* scalars, vtkVolume* vol,
                                  const vtkRaystageSharedRanges* shared,
                                  vtkRaystageFramePlan& plan)
{
  bool uploaded = false;
  std::string error;
  this->Resources->Volume.SetBricking(this->TextureBudgetBytes(window), this->MaximumBrickSize);
  if (!this->Resources->Volume.Update(window, image, scalars, this->UploadVectorMode(),
                                      this->UploadVectorComponent(), shared, uploaded, error))
  {
    this->ReportError(error);
    return false;
  }
  if (uploaded)
  {
    // The block grid reads its values from the scalars, a slab at a time (no copy).
    this->EmptySpace->SetVolume(scalars,
                                this->DrawnComponents > 1 ? vtkRaystageScalars::COMPONENT
                                                          : this->VectorMode,
                                this->UploadVectorComponent(),
                                this->Resources->Volume.GetDataRange(),
                                this->Resources->Volume.GetDimensions());
  }
  this->Resources->Table1D.Update(window, vol->GetProperty());
  this->ReadTimers();
  if (!this->PlanFrame(ren, window, image, vol, plan) ||
      !this->UpdateEntryExit(ren, image, vol, plan))
  {
    return false;
  }
  this->DrawFrame(window, ren, vol, plan);
  this->LastError.clear(); // a later error is news again
  return true;
}

//------------------------------------------------------------------------------
// Pieces on several ranks.

void vtkRaystageMapper::SetController(vtkMultiProcessController* controller)
{
  if (controller != this->PieceCompositor->GetController())
  {
    this->PieceCompositor->SetController(controller);
    this->Modified();
  }
}

vtkMultiProcessController* vtkRaystageMapper::GetController()
{
  return this->PieceCompositor->GetController();
}

int vtkRaystageMapper::UploadVectorMode() const
{
  return this->DrawnComponents > 1 ? vtkRaystageVolumeUpload::ALL_COMPONENTS : this->VectorMode;
}

const vtkRaystageSharedRanges* vtkRaystageMapper::ShareDataRanges(
  vtkDataArray* scalars, vtkRaystageSharedRanges& shared)
{
  if (!this->PieceCompositor->IsDistributed())
  {
    return nullptr;
  }
  // One collective of five ranges, whatever this rank holds: the value's, then
  // each of four components' (for components drawn together; NaN: none).
  constexpr int Ranges = 5;
  const double* local = scalars ? this->FindLocalRanges(scalars) : nullptr;
  double all[2 * Ranges];
  bool usable[Ranges];
  this->PieceCompositor->ShareRanges(local, Ranges, all, usable);
  if (!usable[0])
  {
    return nullptr;
  }
  shared.Value[0] = all[0];
  shared.Value[1] = all[1];
  for (int c = 0; c < Ranges - 1; ++c)
  {
    shared.HasComponent[c] = usable[c + 1];
    shared.Components[c][0] = all[2 * (c + 1)];
    shared.Components[c][1] = all[2 * (c + 1) + 1];
  }
  return &shared;
}

const double* vtkRaystageMapper::FindLocalRanges(vtkDataArray* scalars)
{
  if (scalars == this->LocalRangesArray && scalars->GetMTime() == this->LocalRangesTime &&
    this->LocalRangesMode[0] == this->VectorMode &&
    this->LocalRangesMode[1] == this->VectorComponent)
  {
    return this->LocalRanges;
  }
  // A range of (0, 0) with no finite value at all is no range (NaN).
  auto find = [scalars](int mode, int component, double* range) {
    vtkRaystageScalars::FindFiniteRange(scalars, mode, component, range);
    if (range[0] == range[1] && !vtkRaystageScalars::HasFiniteValue(scalars, mode, component))
    {
      range[0] = range[1] = std::numeric_limits<double>::quiet_NaN();
    }
  };
  double* ranges = this->LocalRanges;
  std::fill(ranges, ranges + 10, std::numeric_limits<double>::quiet_NaN());
  find(this->VectorMode, this->VectorComponent, ranges);
  const int components = std::min(scalars->GetNumberOfComponents(), 4);
  for (int c = 0; components > 1 && c < components; ++c)
  {
    find(vtkRaystageScalars::COMPONENT, c, ranges + 2 * (c + 1));
  }
  this->LocalRangesArray = scalars;
  this->LocalRangesTime = scalars->GetMTime();
  this->LocalRangesMode[0] = this->VectorMode;
  this->LocalRangesMode[1] = this->VectorComponent;
  return ranges;
}

vtkRaystagePieceCombine vtkRaystageMapper::GetPieceCombine() const
{
  const vtkRaystageModule* compositing =
    vtkRaystageModules::Find(Slot::Compositing, this->CompositingMode);
  return compositing ? compositing->PieceCombine : vtkRaystagePieceCombine::Over;
}

bool vtkRaystageMapper::CombinesPieces() const
{
  // Debug outputs show one stage's image per piece: "over" is what they mean.
  return this->PieceCompositor->IsDistributed() && this->DebugOutput == 0 &&
    this->GetPieceCombine() != vtkRaystagePieceCombine::Over;
}

bool vtkRaystageMapper::WritesDepthIn(const vtkRaystageShaderConfiguration& config) const
{
  // Pieces combined by a rule other than "over" draw accumulators, not this
  // frame's image: they never come here (DrawPartial), and write no depth.
  const vtkRaystageModule* compositing = config.Get(Slot::Compositing);
  return this->WriteDepth && this->DebugOutput == FINAL && compositing && compositing->HasDepth;
}

void vtkRaystageMapper::BindDepthOutput(
  vtkOpenGLRenderWindow* window, vtkShaderProgram* program, const vtkRaystageFramePlan& plan)
{
  // GL_ALWAYS: the volume's own composition is unchanged; parts/depth/write puts back
  // the incoming depth wherever the threshold is not reached.
  vtkOpenGLState* state = window->GetState();
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_ALWAYS);
  state->vtkglDepthMask(GL_TRUE);
  vtkTextureObject* incoming = plan.EntryExit->GetSceneDepth();
  incoming->Activate();
  program->SetUniformi("in_depthIncoming", incoming->GetTextureUnit());
  program->SetUniformf("in_depthThreshold", static_cast<float>(this->DepthThreshold));
  const vtkRaystageModule* classification = plan.Config.Get(Slot::Classification);
  program->SetUniformf(
    "in_depthStepEnd", classification && classification->StepsEndAtSamples ? 0.0f : 0.5f);
  float textureToClip[16];
  vtkRaystageMatrixUtilities::ToColumnMajor(plan.TextureToClip, textureToClip);
  program->SetUniformMatrix4x4("in_textureToClip", textureToClip);
}

std::function<void()> vtkRaystageMapper::RoundDrawer(vtkOpenGLRenderWindow* window,
  vtkRenderer* ren, vtkVolume* vol, const vtkRaystageFramePlan& plan)
{
  // One round of an ordered combination: the frame's modules, the accumulator
  // as output, continuing from the pieces in front.
  vtkRaystageShaderConfiguration partial = plan.Config;
  partial.Set(Slot::Output, vtkRaystageModules::FindByName(Slot::Output, PartialOutput));
  partial.Set(
    Slot::Compositing, vtkRaystageModules::FindByName(Slot::Compositing, ResumedCompositing));
  vtkShaderProgram* program = this->FindOrBuildProgram(window, vol, partial, false);
  if (!program)
  {
    return nullptr;
  }
  return [this, window, ren, vol, program, partial, &plan] {
    vtkRaystageProgramCache::Use(window, program);
    this->PieceCompositor->BindIncoming(program);
    this->DrawRayTraversal(window, ren, vol, program, partial, plan);
    this->PieceCompositor->UnbindIncoming();
  };
}

void vtkRaystageMapper::CompositePieces(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
                                        vtkVolume* vol, const vtkRaystageFramePlan& plan,
                                        bool hasPartial)
{
  std::string error;
  const bool draws = this->GetPieceCombine() == vtkRaystagePieceCombine::Ordered
    ? this->PieceCompositor->CombineOrdered(window, hasPartial,
        hasPartial ? this->RoundDrawer(window, ren, vol, plan) : nullptr, error)
    : this->PieceCompositor->Combine(window, this->GetPieceCombine(), hasPartial, error);
  if (!error.empty())
  {
    this->ReportError(error);
  }
  if (!draws)
  {
    return;
  }
  vtkRaystageShaderConfiguration resolve = plan.Config;
  resolve.Set(Slot::Output, vtkRaystageModules::FindByName(Slot::Output, ResolveOutput));
  resolve.Set(Slot::EntryExit, vtkRaystageModules::FindByName(Slot::EntryExit, ResolveEntryExit));
  vtkShaderProgram* program = this->FindOrBuildProgram(window, vol, resolve, false);
  if (!program)
  {
    return;
  }
  DrawOverScene(window, plan, [&] {
    vtkRaystageProgramCache::Use(window, program);
    this->PieceCompositor->BindCombined(program);
    this->DrawRayTraversal(window, ren, vol, program, resolve, plan);
    this->PieceCompositor->UnbindCombined();
  });
}

bool vtkRaystageMapper::PlanFrame(vtkRenderer* ren, vtkOpenGLRenderWindow* window,
                                  vtkImageData* image, vtkVolume* vol, vtkRaystageFramePlan& plan)
{
  // Coarser sampling while the view is interacted with.
  plan.Interactive = window->GetDesiredUpdateRate() >= this->InteractiveUpdateRate;
  plan.SamplingRate = plan.Interactive ? this->InteractiveSamplingRate : this->SamplingRate;
  this->ComputeFrameGeometry(ren, image, vol, plan);
  this->ComputeLattice(image, plan);
  if (!this->HasUsableGeometry(plan.TextureToWorld))
  {
    return false;
  }
  std::string note; // fallbacks taken, reported once per distinct text
  const double unitDistance = vol->GetProperty()->GetScalarOpacityUnitDistance(0);
  plan.UnitDistance = unitDistance > 0.0 && std::isfinite(unitDistance) ? unitDistance : 1.0;
  if (plan.UnitDistance != unitDistance)
  {
    note += "Raystage: the scalar opacity unit distance " + std::to_string(unitDistance) +
      " is not a positive length; using 1. ";
  }
  plan.Config = this->ChooseModules(image, vol, note);
  if (!this->UpdateModuleResources(window, image, vol, plan))
  {
    this->ReportError("Raystage: could not upload the textures of the " +
                      plan.Config.Get(Slot::Classification)->Name + " classification / " +
                      plan.Config.Get(Slot::Gradient)->Name + " gradient.");
    return false;
  }
  plan.Classified = this->SkipsEmptySpace(plan.Config);
  if (plan.Classified)
  {
    this->ClassifyBlocks(window, plan);
  }
  if (!this->UpdateResidency(window, plan))
  {
    return false;
  }
  plan.Config.Bricked = this->Resources->Volume.IsBricked();
  // Nothing to skip: do not pay for looking.
  plan.Skipping = plan.Classified && this->EmptySpace->GetEmptyFraction() > 0.0;
  plan.Config.Set(Slot::Skipping, vtkRaystageModules::Find(Slot::Skipping, plan.Skipping ? 1 : 0));
  plan.TightProxy = plan.Skipping && !this->EmptySpace->GetTightPlanes().empty();
  plan.Proxy = this->ChooseProxy(plan.Config, note);
  plan.Cropped = this->ChooseCropBox(image, plan, note);
  this->ReportConfigurationNote(note);
  plan.EntryExit = this->ChooseEntryExit(plan);
  plan.Config.Set(Slot::EntryExit,
                  vtkRaystageModules::FindByName(Slot::EntryExit, plan.EntryExit->GetModuleName()));
  if (!plan.Config.Get(Slot::EntryExit))
  {
    this->ReportError(std::string("Raystage: no EntryExit module named '") +
                      plan.EntryExit->GetModuleName() + "' for the entry/exit provider.");
    return false;
  }
  if (plan.EntryExit->UsesProxyGeometry())
  {
    this->UpdateProxyTriangles(image, plan);
  }
  return true;
}

void vtkRaystageMapper::ComputeFrameGeometry(vtkRenderer* ren, vtkImageData* image, vtkVolume* vol,
                                             vtkRaystageFramePlan& plan)
{
  // texture -> data -> world -> clip, composed in double so huge or tiny
  // coordinates cancel before anything reaches the GPU in float.
  vtkNew<vtkMatrix4x4> textureToData, textureToView;
  vtkRaystageProxyGeometry::ComputeTextureToData(image, textureToData);
  vtkMatrix4x4::Multiply4x4(vol->GetMatrix(), textureToData, plan.TextureToWorld);
  vtkCamera* camera = ren->GetActiveCamera();
  vtkMatrix4x4* worldToClip =
    camera->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1);
  vtkMatrix4x4::Multiply4x4(worldToClip, plan.TextureToWorld, plan.TextureToClip);
  vtkMatrix4x4::Multiply4x4(camera->GetViewTransformMatrix(), plan.TextureToWorld, textureToView);
  plan.Mirrored = vtkRaystageMatrixUtilities::LinearDeterminant(textureToView) < 0.0;
  ren->GetTiledSizeAndOrigin(&plan.Size[0], &plan.Size[1], &plan.Origin[0], &plan.Origin[1]);
}

namespace
{
// Whether extent `inner` is set (not empty) and lies within `outer`.
bool Contains(const int* outer, const int* inner)
{
  bool inside = true;
  for (int axis = 0; axis < 3; ++axis)
  {
    inside = inside && inner[2 * axis] <= inner[2 * axis + 1] &&
      outer[2 * axis] <= inner[2 * axis] && inner[2 * axis + 1] <= outer[2 * axis + 1];
  }
  return inside;
}
}

void vtkRaystageMapper::ComputeLattice(vtkImageData* image, vtkRaystageFramePlan& plan) const
{
  const int* extent = image->GetExtent();
  // Unset or unrelated extents: the image is the whole, and all its own.
  const int* owned = Contains(extent, this->OwnedExtent) ? this->OwnedExtent : extent;
  const int* whole = Contains(this->WholeExtent, owned) ? this->WholeExtent : owned;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double first = extent[2 * axis];
    const double count = std::max(extent[2 * axis + 1] - extent[2 * axis], 1);
    plan.LatticeMin[axis] = (whole[2 * axis] - first) / count;
    plan.LatticeMax[axis] = (whole[2 * axis + 1] - first) / count;
    plan.OwnedMin[axis] = (owned[2 * axis] - first) / count;
    plan.OwnedMax[axis] = (owned[2 * axis + 1] - first) / count;
    plan.InternalFacesLow[axis] = owned[2 * axis] > whole[2 * axis] ? 1.0 : 0.0;
    plan.InternalFacesHigh[axis] = owned[2 * axis + 1] < whole[2 * axis + 1] ? 1.0 : 0.0;
  }
}

bool vtkRaystageMapper::HasUsableGeometry(vtkMatrix4x4* textureToWorld)
{
  const double determinant = vtkRaystageMatrixUtilities::LinearDeterminant(textureToWorld);
  if (std::isfinite(determinant) && determinant != 0.0)
  {
    return true;
  }
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  const double* spacing = image->GetSpacing();
  this->ReportError("Raystage: the image spans no volume (spacing " + std::to_string(spacing[0]) +
                    ", " + std::to_string(spacing[1]) + ", " + std::to_string(spacing[2]) +
                    "; or a singular direction matrix or volume transform); nothing is drawn.");
  return false;
}

vtkRaystageShaderConfiguration vtkRaystageMapper::ChooseModules(vtkImageData* image, vtkVolume* vol,
                                                                std::string& note)
{
  vtkRaystageModuleSettings settings;
  settings.Modes[static_cast<int>(Slot::RayStart)] = this->Jittering ? 1 : 0;
  settings.Modes[static_cast<int>(Slot::Gradient)] = this->GradientMode;
  settings.Modes[static_cast<int>(Slot::Classification)] = this->ClassificationMode;
  settings.Modes[static_cast<int>(Slot::Shading)] = this->ShadingMode;
  settings.Modes[static_cast<int>(Slot::Compositing)] = this->CompositingMode;
  settings.Modes[static_cast<int>(Slot::Output)] = this->DebugOutput;
  settings.Overrides[static_cast<int>(Slot::Gradient)] = TextOrEmpty(this->GradientShader);
  settings.Overrides[static_cast<int>(Slot::Classification)] =
    TextOrEmpty(this->ClassificationShader);
  settings.Overrides[static_cast<int>(Slot::Shading)] = TextOrEmpty(this->ShadingShader);
  settings.Overrides[static_cast<int>(Slot::Compositing)] = TextOrEmpty(this->CompositingShader);
  settings.GradientArrayName = this->GradientArrayName;
  settings.Components = this->DrawnComponents;
  settings.IndependentComponents = vol->GetProperty()->GetIndependentComponents() != 0;
  return vtkRaystageModuleChoice::Choose(settings, image, vol->GetProperty(), note);
}

bool vtkRaystageMapper::SkipsEmptySpace(const vtkRaystageShaderConfiguration& config,
                                        bool whenSwitchedOn) const
{
  return (this->EmptySpaceSkipping || !whenSwitchedOn) &&
    vtkRaystageModuleChoice::IsExactWithoutInvisibleBlocks(config);
}

vtkPolyData* vtkRaystageMapper::ChooseProxy(const vtkRaystageShaderConfiguration& config,
                                            std::string& note)
{
  vtkPolyData* proxy = this->GetUsableProxy();
  if (proxy && vtkRaystageProxyGeometry::IsTightHull(proxy) &&
      !this->SkipsEmptySpace(config, false))
  {
    // A Tight hull leaves out blocks that are invisible: wrong where they count.
    note += "Raystage: the proxy geometry is a Tight hull, which leaves out invisible blocks "
            "that " +
      config.Get(Slot::Compositing)->Name +
      " compositing (or this classification or "
      "override) reads; drawing the box of the volume instead. ";
    return nullptr;
  }
  return proxy;
}

bool vtkRaystageMapper::ChooseCropBox(vtkImageData* image, vtkRaystageFramePlan& plan,
                                      std::string& note)
{
  if (!this->Cropping)
  {
    return false;
  }
  if (this->CroppingRegionFlags != VTK_CROP_SUBVOLUME || plan.Proxy)
  {
    note += plan.Proxy
      ? "Raystage: Cropping is ignored with a connected proxy geometry (use its crop box). "
      : "Raystage: Cropping draws only the central sub-volume (VTK_CROP_SUBVOLUME); other "
        "region flags are ignored. ";
    return false;
  }
  // The planes are in data coordinates: their corners in texture space.
  const double* planes = this->CroppingRegionPlanes;
  double lo[3], hi[3];
  const double cornerLo[3] = { planes[0], planes[2], planes[4] };
  const double cornerHi[3] = { planes[1], planes[3], planes[5] };
  image->TransformPhysicalPointToContinuousIndex(cornerLo, lo);
  image->TransformPhysicalPointToContinuousIndex(cornerHi, hi);
  const int* extent = image->GetExtent();
  for (int axis = 0; axis < 3; ++axis)
  {
    const double first = extent[2 * axis], count = extent[2 * axis + 1] - first;
    const double a = (lo[axis] - first) / count, b = (hi[axis] - first) / count;
    plan.CropBox[2 * axis] = std::min(std::max(std::min(a, b), 0.0), 1.0);
    plan.CropBox[2 * axis + 1] = std::min(std::max(std::max(a, b), 0.0), 1.0);
  }
  return true;
}

vtkRaystageEntryExitProvider* vtkRaystageMapper::ChooseEntryExit(const vtkRaystageFramePlan& plan)
{
  // A connected proxy is rasterised; the box, its crop and the tight hull of
  // the visible blocks are one convex cut, computed per ray.
  vtkRaystageEntryExitProvider* chosen = this->EntryExitProvider;
  if (!chosen)
  {
    chosen = plan.Proxy ? static_cast<vtkRaystageEntryExitProvider*>(this->EntryExitPoints)
                        : static_cast<vtkRaystageEntryExitProvider*>(this->BoxEntryExit);
  }
  static const std::vector<double> noPlanes;
  const std::vector<double>& planes =
    plan.TightProxy ? this->EmptySpace->GetTightPlanes() : noPlanes;
  auto* box = vtkRaystageBoxEntryExit::SafeDownCast(chosen);
  if (box && !box->SetCut(plan.CropBox, planes) && !this->EntryExitProvider)
  {
    chosen = this->EntryExitPoints; // more planes than the module holds
  }
  return chosen;
}

//------------------------------------------------------------------------------
// Resources.

bool vtkRaystageMapper::UpdateModuleResources(vtkOpenGLRenderWindow* window, vtkImageData* image,
                                              vtkVolume* vol, const vtkRaystageFramePlan& plan)
{
  const bool ready = this->Resources->UpdateForModules(
    window, plan.Config.Needs(), image, vol->GetProperty(), this->GradientArrayName,
    vtkRaystagePreIntegrationTable::NominalStep(
      plan.TextureToWorld, this->Resources->Volume.GetDimensions(), plan.SamplingRate),
    plan.UnitDistance);
  if (ready && (plan.Config.Needs() & RS_NEEDS_ISO_VALUES) &&
      this->Resources->IsoValues.TakeIgnoredValuesNotice())
  {
    const int used = this->Resources->IsoValues.GetNumberOfValues();
    vtkWarningMacro(<< "Raystage: the volume property has "
                    << used + this->Resources->IsoValues.GetNumberOfIgnoredValues()
                    << " isosurface values; ISO compositing takes at most "
                    << vtkRaystageModuleUniforms::MaxIsoValues << " and uses the first " << used
                    << ".");
  }
  return ready;
}

void vtkRaystageMapper::ClassifyBlocks(vtkOpenGLRenderWindow* window,
                                       const vtkRaystageFramePlan& plan)
{
  const double* range = this->Resources->Volume.GetDataRange();
  double differenceToGradient[9];
  vtkRaystageModuleUniforms::CentralDifferenceToStockLookupGradient(
    plan.TextureToWorld, range, this->Resources->Volume.GetDimensions(), differenceToGradient);
  this->EmptySpace->SetDifferenceToGradient(differenceToGradient);
  const vtkRaystageModule* classification = plan.Config.Get(Slot::Classification);
  if (classification->BlockRule == vtkRaystageBlockRule::Table2D)
  {
    this->EmptySpace->SetTransferFunction2D(
      this->Resources->Table2D.GetOpacity(), this->Resources->Table2D.GetSize()[0],
      this->Resources->Table2D.GetSize()[1], this->Resources->Table2D.GetValueTo2D(),
      this->Resources->Table2D.GetGradientTo2D(),
      static_cast<unsigned long>(this->Resources->Table2D.GetVersion()));
  }
  double valueToTable[2];
  this->Resources->Table1D.ValueToTable(range, valueToTable);
  this->EmptySpace->Classify(window, classification->BlockRule, this->Resources->Table1D.GetTable(),
                             static_cast<unsigned long>(this->Resources->Table1D.GetVersion()),
                             valueToTable, vtkRaystagePreIntegrationTable::Size);
}

bool vtkRaystageMapper::UpdateResidency(
  vtkOpenGLRenderWindow* window, const vtkRaystageFramePlan& plan)
{
  // Bricks far from visible blocks are left out only where no sample is taken in
  // an invisible block (empty ones are skipped) and nothing reads further than a
  // gradient tap from a visible sample. Pre-integration also reads the volume at
  // the ray's entry and exit points (its first and last segments), which may lie
  // in any brick: there every brick stays, as for the modules that read
  // invisible samples (plan.Classified is false for those).
  const vtkRaystageModule* classification = plan.Config.Get(Slot::Classification);
  const bool culls = plan.Classified && this->EmptySpace->GetEmptyFraction() > 0.0 &&
    classification->BlockRule != vtkRaystageBlockRule::PreIntegrated;
  std::string error;
  if (!this->Resources->Volume.UpdateResidency(
        window, culls ? &this->EmptySpace->GetOccupancy() : nullptr, error))
  {
    this->ReportError(error);
    return false;
  }
  return true;
}

double vtkRaystageMapper::TextureBudgetBytes(vtkOpenGLRenderWindow* window) const
{
  constexpr double MiB = 1024.0 * 1024.0;
  if (this->MaximumTextureMemory > 0)
  {
    return this->MaximumTextureMemory * MiB;
  }
  // Dedicated video memory in KiB, where the driver says (NVIDIA, AMD); half of it.
  GLint kib[4] = { 0, 0, 0, 0 };
  (void)window;
  if (glewIsSupported("GL_NVX_gpu_memory_info"))
  {
    glGetIntegerv(0x9047, kib); // GL_GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX
  }
  else if (glewIsSupported("GL_ATI_meminfo"))
  {
    glGetIntegerv(0x87FC, kib); // GL_TEXTURE_FREE_MEMORY_ATI: total free, largest block...
  }
  while (glGetError() != GL_NO_ERROR)
  {
  }
  return kib[0] > 0 ? 0.5 * kib[0] * 1024.0 : 512.0 * MiB;
}

void vtkRaystageMapper::UpdateProxyTriangles(vtkImageData* image, const vtkRaystageFramePlan& plan)
{
  // Rebuilt only when the geometry changed; equal triangles change nothing.
  plan.EntryExit->SetProxyTriangles(this->ProxySource->Triangles(
    image, plan.Proxy, plan.TightProxy ? &this->EmptySpace->GetTightPlanes() : nullptr,
    this->EmptySpace->GetNumberOfClassifications(), plan.CropBox));
}

//------------------------------------------------------------------------------
// Drawing.

bool vtkRaystageMapper::UpdateEntryExit(vtkRenderer* ren, vtkImageData* image, vtkVolume* vol,
                                        const vtkRaystageFramePlan& plan)
{
  const vtkMTimeType geometryTime = plan.EntryExit->UsesProxyGeometry()
    ? this->ProxySource->GetGeometryTime(image, plan.Proxy)
    : image->GetMTime();
  this->EntryExitTimer->ReusableStart();
  const bool ready =
    plan.EntryExit->Update(ren, vol, plan.TextureToClip, plan.Mirrored, geometryTime);
  this->EntryExitTimer->ReusableStop();
  this->LastEntryExitProvider = plan.EntryExit;
  return ready;
}

void vtkRaystageMapper::DrawFrame(vtkOpenGLRenderWindow* window, vtkRenderer* ren, vtkVolume* vol,
                                  const vtkRaystageFramePlan& plan)
{
  if (this->CombinesPieces())
  {
    this->DrawPartial(window, ren, vol, plan);
    if (this->StageCapturePending)
    {
      this->RunStageCapture(window, ren, vol, plan);
    }
    return;
  }
  vtkRaystageShaderConfiguration config = plan.Config;
  config.WritesDepth = this->WritesDepthIn(config);
  vtkShaderProgram* program = this->FindOrBuildProgram(window, vol, config, true);
  if (!program)
  {
    return;
  }
  DrawOverScene(window, plan, [&] {
    vtkOpenGLState* state = window->GetState();
    vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglScissor savedScissor(state);
    ScissorToOwnedBox(state, plan);
    this->RayTraversalTimer->ReusableStart();
    this->DrawRayTraversal(window, ren, vol, program, config, plan);
    this->RayTraversalTimer->ReusableStop();
  });
  if (this->CollectStatistics)
  {
    this->RunStatisticsPass(window, ren, vol, plan);
  }
  if (this->TracePending)
  {
    this->RunTracePass(window, ren, vol, plan);
  }
  if (this->StageCapturePending)
  {
    this->RunStageCapture(window, ren, vol, plan);
  }
}

void vtkRaystageMapper::DrawPartial(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
                                    vtkVolume* vol, const vtkRaystageFramePlan& plan)
{
  // The frame's modules with the accumulator as output, combined in
  // CompositePieces (for an ordered combination, first the pieces' order).
  vtkRaystageShaderConfiguration partial = plan.Config;
  const bool ordered = this->GetPieceCombine() == vtkRaystagePieceCombine::Ordered;
  partial.Set(Slot::Output,
    vtkRaystageModules::FindByName(Slot::Output, ordered ? PieceOrderOutput : PartialOutput));
  vtkShaderProgram* program = this->FindOrBuildProgram(window, vol, partial, false);
  if (program)
  {
    this->PieceCompositor->DrawPartial(window, plan.Size, this->GetPieceCombine(), [&] {
      this->DrawRayTraversal(window, ren, vol, program, partial, plan);
    });
  }
}

vtkShaderProgram* vtkRaystageMapper::FindOrBuildProgram(
  vtkOpenGLRenderWindow* window, vtkVolume* vol, const vtkRaystageShaderConfiguration& config,
  bool remember)
{
  std::string error;
  vtkShaderProgram* program =
    this->Programs->Get(window, config, vol->GetShaderProperty(), remember, error);
  if (!error.empty())
  {
    this->ReportError("Raystage: " + error);
  }
  return program;
}

void vtkRaystageMapper::DrawRayTraversal(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
                                         vtkVolume* vol, vtkShaderProgram* program,
                                         const vtkRaystageShaderConfiguration& config,
                                         const vtkRaystageFramePlan& plan)
{
  vtkRaystageProgramCache::Use(window, program);
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedCull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(state);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDepthMask(GL_FALSE);
  if (config.WritesDepth)
  {
    this->BindDepthOutput(window, program, plan);
  }
  this->BindResources(program, vol, config.Needs(), plan);
  this->SetRayTraversalUniforms(program, config, plan);
  const vtkRaystageUniformContext context{ ren, vol->GetProperty(),
                                           this->Resources->Volume.GetDataRange() };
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
  this->Programs->DrawQuad(program);
  this->UnbindResources(config.Needs(), plan);
  if (config.WritesDepth)
  {
    plan.EntryExit->GetSceneDepth()->Deactivate();
  }
}

void vtkRaystageMapper::BindResources(vtkShaderProgram* program, vtkVolume* vol, unsigned needs,
                                      const vtkRaystageFramePlan& plan)
{
  this->Resources->Bind(program, needs, vol->GetMatrix());
  if (needs & RS_NEEDS_TRANSFER_FUNCTION_2D)
  {
    vtkRaystageModuleUniforms::SetStockLookupGradient(
      program, plan.TextureToWorld, this->Resources->Volume.GetDimensions());
  }
  plan.EntryExit->Bind(program);
  if (this->EmptySpace->GetDistanceTexture()->GetHandle())
  {
    this->EmptySpace->GetDistanceTexture()->Activate();
    this->EmptySpace->SetUniforms(program);
  }
}

void vtkRaystageMapper::UnbindResources(unsigned needs, const vtkRaystageFramePlan& plan)
{
  this->Resources->Unbind(needs);
  plan.EntryExit->Unbind();
  if (this->EmptySpace->GetDistanceTexture()->GetHandle())
  {
    this->EmptySpace->GetDistanceTexture()->Deactivate();
  }
}

void vtkRaystageMapper::SetRayTraversalUniforms(vtkShaderProgram* program,
                                                const vtkRaystageShaderConfiguration& config,
                                                const vtkRaystageFramePlan& plan)
{
  vtkRaystageModuleUniforms::SkeletonInputs inputs;
  inputs.TextureToWorld = plan.TextureToWorld;
  inputs.ViewportSize = plan.Size;
  inputs.Dimensions = this->Resources->Volume.GetDimensions();
  inputs.DataRange = this->Resources->Volume.GetDataRange();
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
    program->SetUniformf("in_earlyRayTermination", static_cast<float>(this->EarlyRayTermination));
  }
}

void vtkRaystageMapper::RunStatisticsPass(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
                                          vtkVolume* vol, const vtkRaystageFramePlan& plan)
{
  // The frame's modules with the counting output and statistics.
  vtkRaystageShaderConfiguration counting = plan.Config;
  counting.Set(Slot::Output, vtkRaystageModules::Find(Slot::Output, StatisticsOutput));
  counting.Set(Slot::Statistics, vtkRaystageModules::Find(Slot::Statistics, 1));
  vtkShaderProgram* program = this->FindOrBuildProgram(window, vol, counting, false);
  vtkRaystageFrameStatistics& stats = this->Statistics;
  if (program)
  {
    this->StatisticsPass->Run(
      window, plan.Size, [&] { this->DrawRayTraversal(window, ren, vol, program, counting, plan); },
      stats.RaysCast, stats.SamplesTaken, stats.SamplesInNonEmptyBlocks, stats.TextureSamples);
  }
}

void vtkRaystageMapper::TracePixel(int x, int y)
{
  this->TracePending = true;
  this->TracedPixel[0] = x;
  this->TracedPixel[1] = y;
  this->Modified();
}

vtkTable* vtkRaystageMapper::GetLastRayTrace()
{
  return this->LastRayTrace;
}

std::string vtkRaystageMapper::CompositingEndReason(const vtkRaystageFramePlan& plan) const
{
  const vtkRaystageModule* compositing = plan.Config.Get(Slot::Compositing);
  if (compositing->EndsAtHit)
  {
    return "Hit";
  }
  return compositing->TerminatesEarly ? "EarlyTermination" : "CompositingEnded";
}

void vtkRaystageMapper::RunTracePass(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
                                     vtkVolume* vol, const vtkRaystageFramePlan& plan)
{
  this->TracePending = false;
  const int* pixel = this->TracedPixel;
  if (pixel[0] < plan.Origin[0] || pixel[1] < plan.Origin[1] ||
    pixel[0] >= plan.Origin[0] + plan.Size[0] || pixel[1] >= plan.Origin[1] + plan.Size[1])
  {
    this->ReportError("Raystage: TracePixel(" + std::to_string(pixel[0]) + ", " +
      std::to_string(pixel[1]) + ") lies outside the renderer's viewport");
    return;
  }
  if (!vtkRaystageRayTrace::IsSupported(window))
  {
    this->ReportError("Raystage: the ray trace needs shader storage buffers (OpenGL 4.3)");
    return;
  }
  vtkRaystageShaderConfiguration tracing = plan.Config;
  tracing.Trace = true;
  vtkShaderProgram* program = this->FindOrBuildProgram(window, vol, tracing, false);
  std::string error;
  if (!program || !vtkRaystageProgramCache::Use(window, program) ||
    !this->RayTrace->Begin(program, MaxStepsPerRay, error))
  {
    this->ReportError(error.empty() ? "Raystage: the ray trace program did not build" : error);
    return;
  }
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglScissor savedScissor(state);
  vtkOpenGLState::ScopedglColorMask savedColorMask(state);
  state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglScissor(pixel[0], pixel[1], 1, 1);
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE); // the image stays as drawn
  DrawOverScene(window, plan, [&] { this->DrawRayTraversal(window, ren, vol, program, tracing, plan); });
  this->LastRayTrace = this->RayTrace->Read(
    this->Resources->Volume.GetDataRange(), pixel, this->CompositingEndReason(plan));
}

//------------------------------------------------------------------------------
// The stage capture.

void vtkRaystageMapper::CaptureStages()
{
  this->StageCapturePending = true;
  this->Modified();
}

vtkImageData* vtkRaystageMapper::GetStageImage(int stage)
{
  return this->StageCapture->Get(stage);
}

const char* vtkRaystageMapper::GetStageName(int stage)
{
  return vtkRaystageStageCapture::Name(stage);
}

int vtkRaystageMapper::GetStageCaptureCount() const
{
  return this->StageCapture->GetCount();
}

bool vtkRaystageMapper::CaptureRayStage(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
  vtkVolume* vol, const vtkRaystageFramePlan& plan, int stage, const char* output,
  bool writesDepth)
{
  // The frame's modules with the stage's output: its own program-cache entry
  // (the Final one with the frame's depth is the frame's program itself).
  vtkRaystageShaderConfiguration config = plan.Config;
  const vtkRaystageModule* module = vtkRaystageModules::FindByName(Slot::Output, output);
  config.Set(Slot::Output, module);
  if (module && (module->Needs & RS_NEEDS_SAMPLE_COUNTS))
  {
    config.Set(Slot::Statistics, vtkRaystageModules::Find(Slot::Statistics, 1));
  }
  config.WritesDepth = writesDepth;
  vtkShaderProgram* program =
    module ? this->FindOrBuildProgram(window, vol, config, false) : nullptr;
  if (!program)
  {
    this->ReportError(std::string("Raystage: the stage capture's ") + output +
      " program did not build; no stages were captured.");
    return false;
  }
  this->StageCapture->DrawStage(window, stage,
    [&] { this->DrawRayTraversal(window, ren, vol, program, config, plan); });
  return true;
}

bool vtkRaystageMapper::CaptureProxyStage(
  vtkOpenGLRenderWindow* window, const vtkRaystageFramePlan& plan)
{
  // The frame's proxy as triangles: the connected one, or the box cut to the
  // crop box and the tight hull (what the box provider computes per ray).
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInputDataObject(0, 0));
  const std::vector<float>& triangles = this->ProxySource->Triangles(image, plan.Proxy,
    plan.TightProxy ? &this->EmptySpace->GetTightPlanes() : nullptr,
    this->EmptySpace->GetNumberOfClassifications(), plan.CropBox);
  float textureToClip[16];
  vtkRaystageMatrixUtilities::ToColumnMajor(plan.TextureToClip, textureToClip);
  if (!this->StageCapture->DrawProxy(window, triangles, textureToClip, plan.Mirrored))
  {
    this->ReportError("Raystage: the stage capture's proxy program did not build.");
    return false;
  }
  return true;
}

void vtkRaystageMapper::RunStageCapture(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
  vtkVolume* vol, const vtkRaystageFramePlan& plan)
{
  this->StageCapturePending = false;
  vtkRaystageStageCapture& capture = *this->StageCapture;
  capture.Begin(plan.Size);
  if (!this->CaptureProxyStage(window, plan))
  {
    capture.Release(window);
    return;
  }
  const vtkRaystageModule* compositing = plan.Config.Get(Slot::Compositing);
  // Stage, Output module, drawn this frame, compiled with parts/depth/write. The
  // final colour is the frame's own program (its depth setting included).
  struct RayStage
  {
    int Stage;
    const char* Output;
    bool Drawn;
    bool WritesDepth;
  };
  const RayStage stages[] = { { STAGE_ENTRY_POINTS, "EntryPoints", true, false },
    { STAGE_EXIT_POINTS, "ExitPoints", true, false },
    { STAGE_SAMPLE_COUNT, "Statistics", true, false },
    { STAGE_SKIPPED_FRACTION, "SkippedFraction", plan.Skipping, false },
    { STAGE_DEPTH, "Depth", compositing->HasDepth, true },
    { STAGE_FINAL_COLOUR, "Final", true, this->WritesDepthIn(plan.Config) } };
  bool ok = true;
  for (const RayStage& stage : stages)
  {
    ok = ok && (!stage.Drawn ||
      this->CaptureRayStage(window, ren, vol, plan, stage.Stage, stage.Output, stage.WritesDepth));
  }
  if (!ok)
  {
    capture.Release(window);
    return;
  }
  if (!plan.Skipping)
  {
    capture.FillEmpty(STAGE_SKIPPED_FRACTION, STAGE_ENTRY_POINTS); // nothing skipped
  }
  if (!compositing->HasDepth)
  {
    capture.FillEmpty(STAGE_DEPTH, -1); // this compositing writes no depth
  }
  capture.Finish();
  capture.Release(window); // no GPU memory held between captures
}

void vtkRaystageMapper::RecordStatistics(const vtkRaystageFramePlan& plan)
{
  vtkRaystageFrameStatistics& stats = this->Statistics;
  if (!plan.Config.Get(Slot::Classification))
  {
    return; // nothing was planned
  }
  stats.Interactive = plan.Interactive;
  stats.SamplingRate = plan.SamplingRate;
  stats.EmptySpaceSkipped = plan.Skipping;
  stats.EmptyBlockFraction = plan.Classified ? this->EmptySpace->GetEmptyFraction() : 0.0;
  stats.EntryExitRedrawn = plan.EntryExit && plan.EntryExit->GetLastUpdateRedrew();
  stats.EntryExitRenders = this->EntryExitPoints->GetNumberOfRedraws() +
    this->BoxEntryExit->GetNumberOfRedraws() +
    (this->EntryExitProvider ? this->EntryExitProvider->GetNumberOfRedraws() : 0);
  stats.VolumeUploads = this->Resources->Volume.GetNumberOfUploads();
  stats.TransferFunctionUploads = this->Resources->Table1D.GetNumberOfUploads();
  stats.OccupancyUpdates = this->EmptySpace->GetNumberOfClassifications();
  stats.ResidentTextureBytes =
    static_cast<vtkIdType>(this->Resources->Volume.GetResidentTextureBytes());
  stats.ResidentBricks = this->Resources->Volume.GetNumberOfResidentBricks();
  stats.Bricks = this->Resources->Volume.GetNumberOfBricks();
}

void vtkRaystageMapper::ReadTimers()
{
  // Results of earlier frames, read without waiting for the GPU.
  this->Statistics.EntryExitMilliseconds =
    1000.0 * this->EntryExitTimer->GetReusableElapsedSeconds();
  this->Statistics.RayTraversalMilliseconds =
    1000.0 * this->RayTraversalTimer->GetReusableElapsedSeconds();
}

void vtkRaystageMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Resources->Release(window);
  this->EntryExitPoints->ReleaseGraphicsResources(window);
  this->BoxEntryExit->ReleaseGraphicsResources(window);
  if (this->EntryExitProvider)
  {
    this->EntryExitProvider->ReleaseGraphicsResources(window);
  }
  this->Programs->Release(window);
  this->EmptySpace->ReleaseGraphicsResources(window);
  this->StatisticsPass->Release(window);
  this->PieceCompositor->Release(window);
  this->RayTrace->Release(window);
  this->StageCapture->Release(window);
  this->EntryExitTimer->ReleaseGraphicsResources();
  this->RayTraversalTimer->ReleaseGraphicsResources();
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkRaystageMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SamplingRate: " << this->SamplingRate << "\n";
  os << indent << "EarlyRayTermination: " << this->EarlyRayTermination << "\n";
  os << indent << "WriteDepth: " << this->WriteDepth << "\n";
  os << indent << "DepthThreshold: " << this->DepthThreshold << "\n";
  os << indent << "Jittering: " << this->Jittering << "\n";
  os << indent << "DebugOutput: " << this->DebugOutput << "\n";
  os << indent << "VectorMode: " << this->VectorMode << "\n";
  os << indent << "VectorComponent: " << this->VectorComponent << "\n";
  const std::pair<Slot, int> modes[] = { { Slot::Gradient, this->GradientMode },
                                         { Slot::Classification, this->ClassificationMode },
                                         { Slot::Shading, this->ShadingMode },
                                         { Slot::Compositing, this->CompositingMode } };
  for (const auto& mode : modes)
  {
    os << indent << vtkRaystageModules::SlotName(mode.first)
       << "Mode: " << vtkRaystageModules::Find(mode.first, mode.second)->Name << "\n";
  }
  os << indent
     << "GradientArrayName: " << (this->GradientArrayName ? this->GradientArrayName : "(none)")
     << "\n";
  for (const auto& entry : { std::make_pair("GradientShader", this->GradientShader),
                             std::make_pair("ClassificationShader", this->ClassificationShader),
                             std::make_pair("ShadingShader", this->ShadingShader),
                             std::make_pair("CompositingShader", this->CompositingShader) })
  {
    os << indent << entry.first << ": "
       << (entry.second && *entry.second ? "(override)" : "(built in)") << "\n";
  }
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "MaximumTextureMemory: " << this->MaximumTextureMemory << " MiB"
     << (this->MaximumTextureMemory ? "" : " (automatic)") << "\n";
  os << indent << "MaximumBrickSize: " << this->MaximumBrickSize << "\n";
  os << indent << "InteractiveSamplingRate: " << this->InteractiveSamplingRate << "\n";
  os << indent << "InteractiveUpdateRate: " << this->InteractiveUpdateRate << "\n";
  os << indent << "CollectStatistics: " << this->CollectStatistics << "\n";
  os << indent << "Controller: " << this->PieceCompositor->GetController() << "\n";
  os << indent << "WholeExtent: " << this->WholeExtent[0] << " " << this->WholeExtent[1] << " "
     << this->WholeExtent[2] << " " << this->WholeExtent[3] << " " << this->WholeExtent[4] << " "
     << this->WholeExtent[5] << "\n";
  os << indent << "OwnedExtent: " << this->OwnedExtent[0] << " " << this->OwnedExtent[1] << " "
     << this->OwnedExtent[2] << " " << this->OwnedExtent[3] << " " << this->OwnedExtent[4] << " "
     << this->OwnedExtent[5] << "\n";
  os << indent << "EntryExitProvider: "
     << (this->EntryExitProvider ? this->EntryExitProvider->GetClassName() : "(automatic)") << "\n";
  os << indent << "Programs cached: " << this->GetNumberOfCachedPrograms() << " of at most "
     << this->GetProgramCacheCapacity() << "\n";
  os << indent << "NumberOfProgramBuilds: " << this->GetNumberOfProgramBuilds() << "\n";
  os << indent << "StageCaptureCount: " << this->GetStageCaptureCount()
     << (this->StageCapturePending ? " (capture pending)" : "") << "\n";
}
