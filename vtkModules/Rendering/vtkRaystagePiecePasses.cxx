// VTK-HeaderTest-Exclude: vtkRaystagePiecePasses.cxx
#include "vtkRaystagePiecePasses.h"

#include "vtkRaystageFramePlan.h"
#include "vtkRaystageMessages.h"
#include "vtkRaystageProgramCache.h"
#include "vtkRaystageRayCaster.h"
#include "vtkRaystageScalars.h"

#include "vtkDataArray.h"

#include <algorithm>
#include <limits>

namespace
{
using Slot = vtkRaystageSlot;
using Role = vtkRaystageModuleRole;

vtkRaystagePieceCombine CombineOf(const vtkRaystageModule* compositing)
{
  return compositing ? compositing->PieceCombine : vtkRaystagePieceCombine::Over;
}
} // namespace

vtkRaystagePiecePasses::vtkRaystagePiecePasses() = default;
vtkRaystagePiecePasses::~vtkRaystagePiecePasses() = default;

void vtkRaystagePiecePasses::SetController(vtkMultiProcessController* controller)
{
  this->Compositor.SetController(controller);
}

vtkMultiProcessController* vtkRaystagePiecePasses::GetController() const
{
  return this->Compositor.GetController();
}

bool vtkRaystagePiecePasses::IsDistributed() const
{
  return this->Compositor.IsDistributed();
}

bool vtkRaystagePiecePasses::CombinesPieces(const vtkRaystageModule* compositing) const
{
  return this->IsDistributed() && CombineOf(compositing) != vtkRaystagePieceCombine::Over;
}

void vtkRaystagePiecePasses::ShareBytes(vtkIdType local, vtkIdType& sum, vtkIdType& largest)
{
  this->Compositor.ShareBytes(local, sum, largest);
}

const vtkRaystageSharedRanges* vtkRaystagePiecePasses::ShareDataRanges(vtkDataArray* scalars,
  int vectorMode, int vectorComponent, vtkRaystageSharedRanges& shared)
{
  if (!this->IsDistributed())
  {
    return nullptr;
  }
  // One collective of five ranges, whatever this rank holds: the value's, then
  // each of four components' (for components drawn together; NaN: none).
  constexpr int Ranges = 5;
  const double* local =
    scalars ? this->FindLocalRanges(scalars, vectorMode, vectorComponent) : nullptr;
  double all[2 * Ranges];
  bool usable[Ranges];
  this->Compositor.ShareRanges(local, Ranges, all, usable);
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

const double* vtkRaystagePiecePasses::FindLocalRanges(
  vtkDataArray* scalars, int vectorMode, int vectorComponent)
{
  if (scalars == this->LocalRangesArray && scalars->GetMTime() == this->LocalRangesTime &&
    this->LocalRangesMode[0] == vectorMode && this->LocalRangesMode[1] == vectorComponent)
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
  find(vectorMode, vectorComponent, ranges);
  const int components = std::min(scalars->GetNumberOfComponents(), 4);
  for (int c = 0; components > 1 && c < components; ++c)
  {
    find(vtkRaystageScalars::COMPONENT, c, ranges + 2 * (c + 1));
  }
  this->LocalRangesArray = scalars;
  this->LocalRangesTime = scalars->GetMTime();
  this->LocalRangesMode[0] = vectorMode;
  this->LocalRangesMode[1] = vectorComponent;
  return ranges;
}

vtkRaystageShaderConfiguration vtkRaystagePiecePasses::Configure(
  const vtkRaystageFramePlan& plan) const
{
  // For an ordered combination, first the pieces' order along each ray; for
  // one in float "over", first their entries (then the frame's own image).
  vtkRaystageShaderConfiguration partial = plan.Config;
  const vtkRaystagePieceCombine combine = CombineOf(plan.Config.Get(Slot::Compositing));
  partial.Set(Slot::Output,
    vtkRaystageModules::Get(combine == vtkRaystagePieceCombine::Ordered ? Role::PieceOrderOutput
        : combine == vtkRaystagePieceCombine::OrderedOver           ? Role::PieceEntryOutput
                                                                    : Role::PartialOutput));
  return partial;
}

bool vtkRaystagePiecePasses::DrawsImage(const vtkRaystageFramePlan& plan) const
{
  return !plan.CombinesPieces ||
    CombineOf(plan.Config.Get(Slot::Compositing)) == vtkRaystagePieceCombine::OrderedOver;
}

void vtkRaystagePiecePasses::Run(const vtkRaystageFrame& frame)
{
  const vtkRaystageShaderConfiguration partial = this->Configure(*frame.Plan);
  const vtkRaystagePieceCombine combine = CombineOf(frame.Plan->Config.Get(Slot::Compositing));
  vtkShaderProgram* program = frame.RayCaster->FindOrBuildProgram(frame, partial, false);
  if (!program)
  {
    return;
  }
  this->Compositor.DrawPartial(frame.Window, frame.Plan->Size, combine,
    [&] { frame.RayCaster->Draw(frame, program, partial); });
  if (combine != vtkRaystagePieceCombine::OrderedOver)
  {
    return;
  }
  // The frame's own image, unrounded, for the ranks to composite in float.
  this->Compositor.KeepEntries();
  const vtkRaystageShaderConfiguration& image = frame.Plan->Config;
  vtkShaderProgram* imageProgram = frame.RayCaster->FindOrBuildProgram(frame, image, true);
  if (imageProgram)
  {
    this->Compositor.DrawPartial(frame.Window, frame.Plan->Size, combine,
      [&] { frame.RayCaster->Draw(frame, imageProgram, image); });
  }
}

std::function<void()> vtkRaystagePiecePasses::RoundDrawer(const vtkRaystageFrame& frame)
{
  // One round of an ordered combination: the frame's modules, the accumulator
  // as output, continuing from the pieces in front.
  vtkRaystageShaderConfiguration round = frame.Plan->Config;
  round.Set(Slot::Output, vtkRaystageModules::Get(Role::PartialOutput));
  round.Set(Slot::Compositing, vtkRaystageModules::Get(Role::ResumedMIDA));
  vtkShaderProgram* program = frame.RayCaster->FindOrBuildProgram(frame, round, false);
  if (!program)
  {
    return nullptr;
  }
  return [this, &frame, program, round] {
    vtkRaystageProgramCache::Use(frame.Window, program);
    this->Compositor.BindIncoming(program);
    frame.RayCaster->Draw(frame, program, round);
    this->Compositor.UnbindIncoming();
  };
}

void vtkRaystagePiecePasses::Composite(const vtkRaystageFrame* frame,
  vtkOpenGLRenderWindow* window, const vtkRaystageModule* compositing,
  vtkRaystageMessages& messages)
{
  std::string error;
  const vtkRaystagePieceCombine combine = CombineOf(compositing);
  bool draws = false;
  if (combine == vtkRaystagePieceCombine::Ordered)
  {
    draws = this->Compositor.CombineOrdered(
      window, frame != nullptr, frame ? this->RoundDrawer(*frame) : nullptr, error);
  }
  else if (combine == vtkRaystagePieceCombine::OrderedOver)
  {
    draws = this->Compositor.CombineOver(window, frame != nullptr, error);
  }
  else
  {
    draws = this->Compositor.Combine(window, combine, frame != nullptr, error);
  }
  if (!error.empty())
  {
    messages.Error(error);
  }
  if (draws && frame)
  {
    this->DrawResolved(*frame);
  }
}

void vtkRaystagePiecePasses::DrawResolved(const vtkRaystageFrame& frame)
{
  vtkRaystageShaderConfiguration resolve = frame.Plan->Config;
  const bool image =
    CombineOf(frame.Plan->Config.Get(Slot::Compositing)) == vtkRaystagePieceCombine::OrderedOver;
  resolve.Set(Slot::Output,
    vtkRaystageModules::Get(image ? Role::ResolvedImageOutput : Role::ResolveOutput));
  resolve.Set(Slot::EntryExit, vtkRaystageModules::Get(Role::EverywhereEntryExit));
  vtkShaderProgram* program = frame.RayCaster->FindOrBuildProgram(frame, resolve, false);
  if (!program)
  {
    return;
  }
  vtkRaystageRayCaster::DrawOverScene(frame, [&] {
    vtkRaystageProgramCache::Use(frame.Window, program);
    this->Compositor.BindCombined(program);
    frame.RayCaster->Draw(frame, program, resolve);
    this->Compositor.UnbindCombined();
  });
}

void vtkRaystagePiecePasses::Release(vtkWindow* window)
{
  this->Compositor.Release(window);
}
