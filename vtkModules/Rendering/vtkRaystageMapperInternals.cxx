// VTK-HeaderTest-Exclude: vtkRaystageMapperInternals.cxx
#include "vtkRaystageMapperInternals.h"

#include "vtkRaystageFramePlan.h"
#include "vtkRaystagePass.h"

#include "ScreenRectangle.h"

#include <glm/gtc/type_ptr.hpp>

#include "vtkImageData.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtk_glew.h"

#include <algorithm>

namespace
{
// Confines the ray traversal to the pixels the piece's owned box (or a moved proxy) can cover
// (rays are cast only there: a fragment elsewhere would only discard), within
// a scissor box already set. The whole viewport where the box reaches around
// the camera. The caller saves and restores the scissor state.
void ScissorToOwnedBox(vtkOpenGLState* state, const vtkRaystageFramePlan& plan)
{
  // vtkMatrix4x4 is row-major, glm column-major.
  const glm::dmat4 toClip = glm::transpose(glm::make_mat4(plan.TextureToClip->GetData()));
  // A proxy whose points were moved draws its rays where its points are.
  const double* lo = plan.DeformedProxy ? plan.DrawnMin : plan.OwnedMin;
  const double* hi = plan.DeformedProxy ? plan.DrawnMax : plan.OwnedMax;
  const double box[6] = { lo[0], hi[0], lo[1], hi[1], lo[2], hi[2] };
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

vtkRaystageMapperInternals::vtkRaystageMapperInternals(vtkObject* mapper)
  : Messages(mapper)
  , Planner(this->EntryExitPoints, this->BoxEntryExit, &this->EntryExitTimer)
{
}

void vtkRaystageMapperInternals::Render(vtkOpenGLRenderWindow* window, vtkRenderer* ren,
  vtkVolume* vol, vtkImageData* image, vtkDataArray* scalars,
  const vtkRaystageFrameSettings& settings)
{
  // On several ranks every rank gets here every frame: the collectives below
  // are made whether this rank has data or not.
  vtkRaystageSharedRanges sharedRanges;
  const vtkRaystageSharedRanges* shared = this->PiecePasses.ShareDataRanges(
    scalars, settings.VectorMode, settings.VectorComponent, sharedRanges);
  vtkRaystageFramePlan plan;
  const vtkRaystageFrame frame{ window, ren, vol, image, &plan, &this->RayCaster, &this->Messages };
  const bool drawn = scalars && this->DrawPiece(frame, settings, scalars, shared, plan);
  if (settings.CombinesPieces)
  {
    this->PiecePasses.Composite(drawn ? &frame : nullptr, window,
      vtkRaystageModules::Find(vtkRaystageSlot::Compositing,
        settings.Modules.Modes[static_cast<int>(vtkRaystageSlot::Compositing)]),
      this->Messages);
  }
  this->RecordStatistics(plan);
  // Every rank's texture bytes (collective as the data range above).
  const auto mine =
    static_cast<vtkIdType>(drawn ? this->RayCaster.GetVolume().GetResidentTextureBytes() : 0);
  this->PiecePasses.ShareBytes(
    mine, this->Statistics.TextureBytesAllRanks, this->Statistics.TextureBytesLargestRank);
}

bool vtkRaystageMapperInternals::DrawPiece(const vtkRaystageFrame& frame,
  const vtkRaystageFrameSettings& settings, vtkDataArray* scalars,
  const vtkRaystageSharedRanges* shared, vtkRaystageFramePlan& plan)
{
  this->ReadTimers();
  vtkRaystageFrameSettings planned = settings;
  planned.Provider = this->UserProvider;
  const bool ready = this->Planner.Prepare(frame, planned, scalars, shared, plan);
  this->LastEntryExitProvider = plan.EntryExit ? plan.EntryExit : this->LastEntryExitProvider;
  if (!ready)
  {
    return false;
  }
  this->DrawFrame(frame, settings);
  this->Messages.ForgetError(); // a later error is news again
  // A piece whose partial program does not compile drew nothing to combine.
  return !(plan.CombinesPieces && this->RayCaster.GetFrameProgramFailed());
}

void vtkRaystageMapperInternals::DrawFrame(
  const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings)
{
  this->RayCaster.BeginFrame();
  const bool peeling = this->PeelPass.Find(frame); // drawn by VTK's dual depth peeling
  if (frame.Plan->CombinesPieces)
  {
    this->PiecePasses.Run(frame); // the partial, combined after every rank drew its own
  }
  else if (peeling)
  {
    // The segments of the stage the peeling is in; its first stage is the one timed.
    const bool timed = this->PeelPass.IsFirstOfFrame();
    if (timed)
    {
      this->RayTraversalTimer.ReusableStart();
    }
    this->PeelPass.Run(frame);
    if (timed)
    {
      this->RayTraversalTimer.ReusableStop();
    }
  }
  else
  {
    this->DrawFinalImage(frame);
  }
  // The passes derived from a frame whose program does not compile would fail
  // with it (the frame's error is said once): skipped, a requested trace or
  // capture waits for a frame that compiles.
  const bool derived =
    !this->RayCaster.GetFrameProgramFailed() && this->PeelPass.IsFirstOfFrame();
  const bool image = this->PiecePasses.DrawsImage(*frame.Plan);
  if (derived && image && settings.CollectStatistics)
  {
    this->StatisticsPass.Run(frame);
  }
  if (derived && image && this->TracePass.IsPending())
  {
    this->TracePass.Run(frame);
  }
  if (derived && this->StageCapturePass.IsPending())
  {
    this->StageCapturePass.Run(frame);
  }
}

void vtkRaystageMapperInternals::DrawFinalImage(const vtkRaystageFrame& frame)
{
  vtkRaystageShaderConfiguration config = frame.Plan->Config;
  config.WritesDepth = frame.Plan->WritesDepth;
  vtkShaderProgram* program = this->RayCaster.FindOrBuildProgram(frame, config, true);
  if (!program)
  {
    return;
  }
  vtkRaystageRayCaster::DrawOverScene(frame, [&] {
    vtkOpenGLState* state = frame.Window->GetState();
    vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglScissor savedScissor(state);
    ScissorToOwnedBox(state, *frame.Plan);
    this->RayTraversalTimer.ReusableStart();
    this->RayCaster.Draw(frame, program, config);
    this->RayTraversalTimer.ReusableStop();
  });
}

void vtkRaystageMapperInternals::RecordStatistics(const vtkRaystageFramePlan& plan)
{
  vtkRaystageFrameStatistics& stats = this->Statistics;
  if (!plan.Config.Get(vtkRaystageSlot::Classification))
  {
    return; // nothing was planned
  }
  const vtkRaystageStatisticsPass::Counts& counts = this->StatisticsPass.GetCounts();
  stats.RaysCast = counts.Rays;
  stats.SamplesTaken = counts.Samples;
  stats.SamplesInNonEmptyBlocks = counts.SamplesInNonEmptyBlocks;
  stats.TextureSamples = counts.TextureSamples;
  stats.Interactive = plan.Interactive;
  stats.SamplingRate = plan.SamplingRate;
  stats.ErrorTarget = plan.Config.AdaptiveSteps ? plan.ErrorTarget : 0.0;
  stats.EmptySpaceSkipped = plan.Skipping;
  const vtkRaystageEmptySpace& emptySpace = this->RayCaster.GetEmptySpace();
  stats.EmptyBlockFraction = plan.Classified ? emptySpace.GetEmptyFraction() : 0.0;
  stats.EntryExitRedrawn = plan.EntryExit && plan.EntryExit->GetLastUpdateRedrew();
  stats.EntryExitRenders = this->EntryExitPoints->GetNumberOfRedraws() +
    this->BoxEntryExit->GetNumberOfRedraws() +
    (this->UserProvider ? this->UserProvider->GetNumberOfRedraws() : 0);
  const vtkRaystageVolumeTexture& volume = this->RayCaster.GetVolume();
  stats.VolumeUploads = volume.GetNumberOfUploads();
  stats.TransferFunctionUploads = this->RayCaster.GetTable1D().GetNumberOfUploads();
  stats.OccupancyUpdates = emptySpace.GetNumberOfClassifications();
  stats.ResidentTextureBytes = static_cast<vtkIdType>(volume.GetResidentTextureBytes());
  stats.ResidentBricks = volume.GetNumberOfResidentBricks();
  stats.Bricks = volume.GetNumberOfBricks();
}

void vtkRaystageMapperInternals::ReadTimers()
{
  // Results of earlier frames, read without waiting for the GPU.
  this->Statistics.EntryExitMilliseconds =
    1000.0 * this->EntryExitTimer.GetReusableElapsedSeconds();
  this->Statistics.RayTraversalMilliseconds =
    1000.0 * this->RayTraversalTimer.GetReusableElapsedSeconds();
}

void vtkRaystageMapperInternals::Release(vtkWindow* window)
{
  this->RayCaster.Release(window);
  this->EntryExitPoints->ReleaseGraphicsResources(window);
  this->BoxEntryExit->ReleaseGraphicsResources(window);
  if (this->UserProvider)
  {
    this->UserProvider->ReleaseGraphicsResources(window);
  }
  this->StatisticsPass.Release(window);
  this->PiecePasses.Release(window);
  this->TracePass.Release(window);
  this->StageCapturePass.Release(window);
  this->EntryExitTimer.ReleaseGraphicsResources();
  this->RayTraversalTimer.ReleaseGraphicsResources();
}
