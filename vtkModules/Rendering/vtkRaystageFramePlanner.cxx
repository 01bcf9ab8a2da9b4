// VTK-HeaderTest-Exclude: vtkRaystageFramePlanner.cxx
#include "vtkRaystageFramePlanner.h"

#include "vtkRaystageMaskTextures.h"

#include "vtkRaystageBoxEntryExit.h"
#include "vtkRaystageEntryExitPoints.h"
#include "vtkRaystageFramePlan.h"
#include "vtkRaystageMatrixUtilities.h"
#include "vtkRaystageMessages.h"
#include "vtkRaystageModuleUniforms.h"
#include "vtkRaystagePass.h"
#include "vtkRaystageProxyGeometry.h"
#include "vtkRaystageRayCaster.h"
#include "vtkRaystageScalars.h"
#include "vtkRaystageStockLighting.h"
#include "vtkRaystageVolumeUpload.h"

#include "ErrorTargetSteps.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
// The mapper's clipping planes (world; VTK keeps n.(p - o) >= 0) as texture-space
// half-spaces of the box provider (4 numbers each: inside where n.t + d >= 0).
std::vector<double> TextureClipPlanes(vtkPlaneCollection* planes, vtkMatrix4x4* textureToWorld)
{
  std::vector<double> cut;
  const int count = planes ? planes->GetNumberOfItems() : 0;
  for (int i = 0; i < count; ++i)
  {
    vtkPlane* plane = planes->GetItem(i);
    const double* n = plane->GetNormal();
    const double* o = plane->GetOrigin();
    double offset = -(n[0] * o[0] + n[1] * o[1] + n[2] * o[2]);
    for (int row = 0; row < 3; ++row)
    {
      offset += n[row] * textureToWorld->GetElement(row, 3);
    }
    for (int column = 0; column < 3; ++column)
    {
      cut.push_back(n[0] * textureToWorld->GetElement(0, column) +
        n[1] * textureToWorld->GetElement(1, column) + n[2] * textureToWorld->GetElement(2, column));
    }
    cut.push_back(offset);
  }
  return cut;
}

using Slot = vtkRaystageSlot;
using Role = vtkRaystageModuleRole;

// Whether extent `inner` is set (not empty) and lies within `outer`.
bool Contains(const int* outer, const int* inner)
{
  bool inside = inner != nullptr;
  for (int axis = 0; inside && axis < 3; ++axis)
  {
    inside = inner[2 * axis] <= inner[2 * axis + 1] && outer[2 * axis] <= inner[2 * axis] &&
      inner[2 * axis + 1] <= outer[2 * axis + 1];
  }
  return inside;
}

// Where the rays of the drawn proxy can be (the ray traversal's scissor box).
void SetRayBox(const raystage::ProxyTriangles& triangles, vtkRaystageFramePlan& plan)
{
  plan.DeformedProxy = triangles.Deformed;
  for (int axis = 0; axis < 3; ++axis)
  {
    plan.DrawnMin[axis] = triangles.PositionMin[axis];
    plan.DrawnMax[axis] = triangles.PositionMax[axis];
  }
}

// The unit distance the frame uses (1 where the property's is not a positive length).
double UsableUnitDistance(vtkVolumeProperty* property, std::string& note)
{
  const double unitDistance = property->GetScalarOpacityUnitDistance(0);
  const double usable = unitDistance > 0.0 && std::isfinite(unitDistance) ? unitDistance : 1.0;
  if (usable != unitDistance)
  {
    note += "Raystage: the scalar opacity unit distance " + std::to_string(unitDistance) +
      " is not a positive length; using 1. ";
  }
  return usable;
}

// VTK's stock lighting takes every light switched on; its module, at most MaxLights.
void NoteStockLights(const vtkRaystageFrame& frame, const vtkRaystageFramePlan& plan,
  std::string& note)
{
  using vtkRaystageStockLighting::MaxLights;
  const vtkRaystageModule* shading = plan.Config.Get(Slot::Shading);
  const int lights = vtkRaystageStockLighting::CountLights(frame.Renderer).Count;
  if (shading && shading->Mode == vtkRaystageModes::STOCK && lights > MaxLights)
  {
    note += "Raystage: " + std::to_string(lights) + " lights are switched on; the Stock "
      "shading takes the first " + std::to_string(MaxLights) + " (positional ones first). ";
  }
}
} // namespace

vtkRaystageFramePlanner::vtkRaystageFramePlanner(vtkRaystageEntryExitPoints* rasterised,
  vtkRaystageBoxEntryExit* box, vtkOpenGLRenderTimer* entryExitTimer)
  : Rasterised(rasterised)
  , Box(box)
  , EntryExitTimer(entryExitTimer)
{
}

bool vtkRaystageFramePlanner::Prepare(const vtkRaystageFrame& frame,
  const vtkRaystageFrameSettings& settings, vtkDataArray* scalars,
  const vtkRaystageSharedRanges* shared, vtkRaystageFramePlan& plan)
{
  if (!this->UploadVolume(frame, settings, scalars, shared))
  {
    return false;
  }
  frame.RayCaster->GetTable1D().Update(frame.Window, frame.Volume->GetProperty());
  return this->Plan(frame, settings, plan) && this->UpdateEntryExit(frame, plan);
}

bool vtkRaystageFramePlanner::UploadVolume(const vtkRaystageFrame& frame,
  const vtkRaystageFrameSettings& settings, vtkDataArray* scalars,
  const vtkRaystageSharedRanges* shared)
{
  vtkRaystageVolumeTexture& volume = frame.RayCaster->GetVolume();
  const bool allComponents = settings.Modules.Components > 1;
  const int uploadMode = allComponents ? vtkRaystageVolumeUpload::ALL_COMPONENTS : settings.VectorMode;
  const int component = allComponents ? 0 : settings.VectorComponent;
  bool uploaded = false;
  std::string error;
  volume.SetBricking(TextureBudgetBytes(settings.MaximumTextureMemory), settings.MaximumBrickSize);
  if (!volume.Update(frame.Window, frame.Image, scalars, uploadMode, component, shared, uploaded,
        error))
  {
    frame.Messages->Error(error);
    return false;
  }
  if (uploaded)
  {
    // The block grid reads its values from the scalars, a slab at a time (no copy).
    frame.RayCaster->GetEmptySpace().SetVolume(scalars,
      allComponents ? vtkRaystageScalars::COMPONENT : settings.VectorMode, component,
      volume.GetDataRange(), volume.GetDimensions());
  }
  return true;
}

bool vtkRaystageFramePlanner::Plan(
  const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings, vtkRaystageFramePlan& plan)
{
  // Coarser sampling while the view is interacted with.
  plan.Interactive = frame.Window->GetDesiredUpdateRate() >= settings.InteractiveUpdateRate;
  plan.SamplingRate = plan.Interactive ? settings.InteractiveSamplingRate : settings.SamplingRate;
  plan.EarlyRayTermination = settings.EarlyRayTermination;
  plan.DepthThreshold = settings.DepthThreshold;
  plan.GradientArrayName = settings.Modules.GradientArrayName;
  plan.CombinesPieces = settings.CombinesPieces;
  this->ComputeFrameGeometry(frame, plan);
  ComputeLattice(frame, settings, plan);
  if (!this->HasUsableGeometry(frame, plan.TextureToWorld))
  {
    return false;
  }
  std::string note; // fallbacks taken, reported once per distinct text
  plan.UnitDistance = UsableUnitDistance(frame.Volume->GetProperty(), note);
  if (!this->PlanModules(frame, settings, plan, note))
  {
    return false;
  }
  const vtkRaystageModule* classification = plan.Config.Get(Slot::Classification);
  if (classification && (classification->Needs & RS_NEEDS_TRANSFER_FUNCTION_2D) &&
    settings.TransferFunction2DUnitDistance > 0.0)
  {
    plan.UnitDistance = settings.TransferFunction2DUnitDistance; // what the 2D opacities are per
  }
  return this->PlanEntryExit(frame, settings, plan, note);
}

bool vtkRaystageFramePlanner::PlanModules(const vtkRaystageFrame& frame,
  const vtkRaystageFrameSettings& settings, vtkRaystageFramePlan& plan, std::string& note)
{
  plan.Config = vtkRaystageModuleChoice::Choose(
    settings.Modules, frame.Image, frame.Volume->GetProperty(), note);
  plan.Config.Mask = vtkRaystageMaskTextures::KindOf(frame.Volume->GetMapper());
  NoteStockLights(frame, plan, note);
  const vtkRaystageModule* compositing = plan.Config.Get(Slot::Compositing);
  // Pieces combined by a rule other than "over" draw accumulators: no depth.
  plan.WritesDepth = settings.WriteDepth &&
    settings.Modules.Modes[static_cast<int>(Slot::Output)] == vtkRaystageModes::FINAL &&
    compositing && compositing->HasDepth;
  const bool targeted = ChooseErrorTarget(settings, plan, note);
  if (!this->PrepareModuleResources(frame))
  {
    frame.Messages->Error("Raystage: could not upload the textures of the " +
      plan.Config.Get(Slot::Classification)->Name + " classification / " +
      plan.Config.Get(Slot::Gradient)->Name + " gradient.");
    return false;
  }
  plan.Classified = (settings.EmptySpaceSkipping || targeted) &&
    vtkRaystageModuleChoice::IsExactWithoutInvisibleBlocks(plan.Config);
  if (plan.Classified)
  {
    this->ClassifyBlocks(frame, plan);
  }
  if (targeted)
  {
    this->PlanSteps(frame, plan, note);
  }
  const vtkRaystageEmptySpace& emptySpace = frame.RayCaster->GetEmptySpace();
  // Nothing to skip: do not pay for looking.
  plan.Skipping =
    settings.EmptySpaceSkipping && plan.Classified && emptySpace.GetEmptyFraction() > 0.0;
  if (!this->UpdateResidency(frame, plan))
  {
    return false;
  }
  plan.Config.Bricked = frame.RayCaster->GetVolume().IsBricked();
  plan.Config.Set(Slot::Skipping,
    vtkRaystageModules::Get(plan.Skipping ? Role::EmptyBlockSkipping : Role::NoSkipping));
  plan.TightProxy = plan.Skipping && !emptySpace.GetTightPlanes().empty();
  return true;
}

bool vtkRaystageFramePlanner::PlanEntryExit(const vtkRaystageFrame& frame,
  const vtkRaystageFrameSettings& settings, vtkRaystageFramePlan& plan, std::string& note)
{
  plan.Proxy = this->ChooseProxy(frame, settings, plan, note);
  ChooseCropBox(frame, settings, plan, note);
  if (settings.ClippingPlanes && settings.ClippingPlanes->GetNumberOfItems() > 0 &&
    (plan.Proxy || settings.Provider))
  {
    note += "Raystage: the mapper's clipping planes are ignored with a connected proxy geometry "
            "or entry/exit provider (use the proxy's clip plane). ";
  }
  frame.Messages->ConfigurationNote(note);
  plan.EntryExit = this->ChooseEntryExit(frame, settings, plan);
  const vtkRaystageModule* module = plan.EntryExit->GetModule();
  plan.Config.Set(Slot::EntryExit, module);
  if (!module || module->Slot != Slot::EntryExit)
  {
    frame.Messages->Error(std::string("Raystage: the entry/exit provider ") +
      plan.EntryExit->GetClassName() + " names no EntryExit module.");
    return false;
  }
  if (plan.EntryExit->UsesProxyGeometry())
  {
    // Rebuilt only when the geometry changed; equal triangles change nothing.
    const raystage::ProxyTriangles& triangles = frame.RayCaster->ProxyTriangles(frame);
    plan.EntryExit->SetProxyTriangles(
      triangles.Corners, frame.RayCaster->GetProxySource().GetPositionToTexture());
    SetRayBox(triangles, plan);
  }
  return true;
}

void vtkRaystageFramePlanner::ComputeFrameGeometry(
  const vtkRaystageFrame& frame, vtkRaystageFramePlan& plan) const
{
  // texture -> data -> world -> clip, composed in double so huge or tiny
  // coordinates cancel before anything reaches the GPU in float.
  vtkRenderer* ren = frame.Renderer;
  vtkNew<vtkMatrix4x4> textureToData, textureToView;
  vtkRaystageProxyGeometry::ComputeTextureToData(frame.Image, textureToData);
  vtkMatrix4x4::Multiply4x4(frame.Volume->GetMatrix(), textureToData, plan.TextureToWorld);
  vtkCamera* camera = ren->GetActiveCamera();
  vtkMatrix4x4* worldToClip =
    camera->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1);
  vtkMatrix4x4::Multiply4x4(worldToClip, plan.TextureToWorld, plan.TextureToClip);
  vtkMatrix4x4::Multiply4x4(camera->GetViewTransformMatrix(), plan.TextureToWorld, textureToView);
  plan.Mirrored = vtkRaystageMatrixUtilities::LinearDeterminant(textureToView) < 0.0;
  ren->GetTiledSizeAndOrigin(&plan.Size[0], &plan.Size[1], &plan.Origin[0], &plan.Origin[1]);
}

void vtkRaystageFramePlanner::ComputeLattice(const vtkRaystageFrame& frame,
  const vtkRaystageFrameSettings& settings, vtkRaystageFramePlan& plan)
{
  const int* extent = frame.Image->GetExtent();
  // Unset or unrelated extents: the image is the whole, and all its own.
  const int* owned = Contains(extent, settings.OwnedExtent) ? settings.OwnedExtent : extent;
  const int* whole = settings.WholeExtent && Contains(settings.WholeExtent, owned)
    ? settings.WholeExtent
    : owned;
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

bool vtkRaystageFramePlanner::HasUsableGeometry(
  const vtkRaystageFrame& frame, vtkMatrix4x4* textureToWorld) const
{
  const double determinant = vtkRaystageMatrixUtilities::LinearDeterminant(textureToWorld);
  if (std::isfinite(determinant) && determinant != 0.0)
  {
    return true;
  }
  const double* spacing = frame.Image->GetSpacing();
  frame.Messages->Error("Raystage: the image spans no volume (spacing " +
    std::to_string(spacing[0]) + ", " + std::to_string(spacing[1]) + ", " +
    std::to_string(spacing[2]) +
    "; or a singular direction matrix or volume transform); nothing is drawn.");
  return false;
}

bool vtkRaystageFramePlanner::PrepareModuleResources(const vtkRaystageFrame& frame)
{
  std::vector<std::string> warnings;
  const bool ready = frame.RayCaster->PrepareResources(frame, warnings);
  for (const std::string& warning : warnings)
  {
    frame.Messages->Warning(warning);
  }
  return ready;
}

void vtkRaystageFramePlanner::ClassifyBlocks(
  const vtkRaystageFrame& frame, const vtkRaystageFramePlan& plan)
{
  vtkRaystageRayCaster& caster = *frame.RayCaster;
  vtkRaystageEmptySpace& emptySpace = caster.GetEmptySpace();
  const vtkRaystageVolumeTexture& volume = caster.GetVolume();
  double differenceToGradient[9];
  vtkRaystageModuleUniforms::CentralDifferenceToStockLookupGradient(
    plan.TextureToWorld, volume.GetDataRange(), volume.GetDimensions(), differenceToGradient);
  emptySpace.SetDifferenceToGradient(differenceToGradient);
  const vtkRaystageModule* classification = plan.Config.Get(Slot::Classification);
  const auto* table2D = caster.GetModuleResources().Find<vtkRaystageTransferFunction2DTable>();
  if (classification->BlockRule == vtkRaystageBlockRule::Table2D && table2D)
  {
    emptySpace.SetTransferFunction2D(table2D->GetOpacity(), table2D->GetSize()[0],
      table2D->GetSize()[1], table2D->GetValueTo2D(), table2D->GetGradientTo2D(),
      static_cast<unsigned long>(table2D->GetVersion()));
  }
  vtkRaystageTransferFunctionTable& table1D = caster.GetTable1D();
  double valueToTable[2];
  table1D.ValueToTable(volume.GetDataRange(), valueToTable);
  emptySpace.Classify(frame.Window, classification->BlockRule, table1D.GetTable(),
    static_cast<unsigned long>(table1D.GetVersion()), valueToTable,
    vtkRaystagePreIntegrationTable::Size);
}

bool vtkRaystageFramePlanner::ChooseErrorTarget(
  const vtkRaystageFrameSettings& settings, vtkRaystageFramePlan& plan, std::string& note)
{
  plan.ErrorTarget = 0.0;
  if (!(settings.ErrorTarget > 0.0))
  {
    return false;
  }
  const vtkRaystageModule* classification = plan.Config.Get(Slot::Classification);
  const vtkRaystageModule* compositing = plan.Config.Get(Slot::Compositing);
  if (!classification->AdaptsSteps || !compositing->AdaptsSteps ||
    !vtkRaystageModuleChoice::IsExactWithoutInvisibleBlocks(plan.Config))
  {
    note += "ErrorTarget is kept for DVR with TransferFunction1D or PreIntegrated (no "
            "override) only: " + classification->Name + " / " + compositing->Name +
      " is drawn at the fixed SamplingRate.\n";
    return false;
  }
  // A relaxed target while the view is interacted with, in place of the interactive rate.
  plan.ErrorTarget = (plan.Interactive ? 4.0 : 1.0) * settings.ErrorTarget;
  plan.SamplingRate = vtkRaystageStepLengths::FinestRate;
  plan.EarlyRayTermination =
    raystage::ErrorBudget::Termination(plan.EarlyRayTermination, plan.ErrorTarget / 255.0);
  return true;
}

void vtkRaystageFramePlanner::PlanSteps(
  const vtkRaystageFrame& frame, vtkRaystageFramePlan& plan, std::string& note)
{
  vtkRaystageRayCaster& caster = *frame.RayCaster;
  vtkRaystageTransferFunctionTable& table1D = caster.GetTable1D();
  vtkRaystageStepLengths::Inputs inputs;
  inputs.Target = plan.ErrorTarget;
  inputs.VoxelOverUnit = vtkRaystageStepLengths::VoxelOverUnit(
    plan.TextureToWorld, caster.GetVolume().GetDimensions(), plan.UnitDistance);
  inputs.Table = &table1D.GetTable();
  inputs.TableTime = static_cast<unsigned long>(table1D.GetVersion());
  table1D.ValueToTable(caster.GetVolume().GetDataRange(), inputs.ValueToTable);
  inputs.VolumeVersion = caster.GetEmptySpace().GetVolumeVersion();
  inputs.PreIntegrated =
    plan.Config.Get(Slot::Classification)->BlockRule == vtkRaystageBlockRule::PreIntegrated;
  if (plan.Classified &&
    caster.GetStepLengths().Update(frame.Window, caster.GetEmptySpace().GetBlocks(), inputs))
  {
    plan.Config.AdaptiveSteps = true;
    return;
  }
  note += "ErrorTarget: the step lengths could not be made; every step is taken at the finest "
          "rate.\n";
}

bool vtkRaystageFramePlanner::UpdateResidency(
  const vtkRaystageFrame& frame, const vtkRaystageFramePlan& plan)
{
  // Bricks far from visible blocks are left out only where no sample is taken in
  // an invisible block (empty ones are skipped) and nothing reads further than a
  // gradient tap from a visible sample; nor where the classification reads the
  // ray's ends (ReadsRayEnds), which may lie in any brick. Modules that read
  // invisible samples leave plan.Classified false: every brick stays.
  const vtkRaystageEmptySpace& emptySpace = frame.RayCaster->GetEmptySpace();
  const bool culls = plan.Skipping && !plan.Config.Get(Slot::Classification)->ReadsRayEnds;
  std::string error;
  if (!frame.RayCaster->GetVolume().UpdateResidency(
        frame.Window, culls ? &emptySpace.GetOccupancy() : nullptr, error))
  {
    frame.Messages->Error(error);
    return false;
  }
  return true;
}

vtkPolyData* vtkRaystageFramePlanner::ChooseProxy(const vtkRaystageFrame& frame,
  const vtkRaystageFrameSettings& settings, const vtkRaystageFramePlan& plan, std::string& note)
{
  std::string warning;
  vtkPolyData* proxy = frame.RayCaster->GetProxySource().Usable(settings.ConnectedProxy, warning);
  if (!warning.empty())
  {
    frame.Messages->Error(warning);
  }
  if (proxy && vtkRaystageProxyGeometry::IsTightHull(proxy) &&
    !vtkRaystageModuleChoice::IsExactWithoutInvisibleBlocks(plan.Config))
  {
    // A Tight hull leaves out blocks that are invisible: wrong where they count.
    note += "Raystage: the proxy geometry is a Tight hull, which leaves out invisible blocks "
            "that " +
      plan.Config.Get(Slot::Compositing)->Name +
      " compositing (or this classification or "
      "override) reads; drawing the box of the volume instead. ";
    return nullptr;
  }
  return proxy;
}

void vtkRaystageFramePlanner::ChooseCropBox(const vtkRaystageFrame& frame,
  const vtkRaystageFrameSettings& settings, vtkRaystageFramePlan& plan, std::string& note)
{
  if (!settings.Cropping)
  {
    return;
  }
  if (settings.CroppingRegionFlags != VTK_CROP_SUBVOLUME || plan.Proxy)
  {
    note += plan.Proxy
      ? "Raystage: Cropping is ignored with a connected proxy geometry (use its crop box). "
      : "Raystage: Cropping draws only the central sub-volume (VTK_CROP_SUBVOLUME); other "
        "region flags are ignored. ";
    return;
  }
  // The planes are in data coordinates: their corners in texture space.
  const double* planes = settings.CroppingRegionPlanes;
  double lo[3], hi[3];
  const double cornerLo[3] = { planes[0], planes[2], planes[4] };
  const double cornerHi[3] = { planes[1], planes[3], planes[5] };
  frame.Image->TransformPhysicalPointToContinuousIndex(cornerLo, lo);
  frame.Image->TransformPhysicalPointToContinuousIndex(cornerHi, hi);
  const int* extent = frame.Image->GetExtent();
  for (int axis = 0; axis < 3; ++axis)
  {
    const double first = extent[2 * axis], count = extent[2 * axis + 1] - first;
    const double a = (lo[axis] - first) / count, b = (hi[axis] - first) / count;
    plan.CropBox[2 * axis] = std::min(std::max(std::min(a, b), 0.0), 1.0);
    plan.CropBox[2 * axis + 1] = std::min(std::max(std::max(a, b), 0.0), 1.0);
  }
}

vtkRaystageEntryExitProvider* vtkRaystageFramePlanner::ChooseEntryExit(
  const vtkRaystageFrame& frame, const vtkRaystageFrameSettings& settings,
  const vtkRaystageFramePlan& plan)
{
  // A connected proxy is rasterised; the box, its crop and the tight hull of
  // the visible blocks are one convex cut, computed per ray.
  vtkRaystageEntryExitProvider* chosen = settings.Provider;
  if (!chosen)
  {
    chosen = plan.Proxy ? static_cast<vtkRaystageEntryExitProvider*>(this->Rasterised)
                        : static_cast<vtkRaystageEntryExitProvider*>(this->Box);
  }
  // The clipping planes, and the tight hull where they leave room for it (it only saves time).
  std::vector<double> planes = TextureClipPlanes(settings.ClippingPlanes, plan.TextureToWorld);
  const std::vector<double>& tight = frame.RayCaster->GetEmptySpace().GetTightPlanes();
  if (plan.TightProxy &&
    planes.size() + tight.size() <= 4 * static_cast<size_t>(vtkRaystageBoxEntryExit::MaximumCutPlanes))
  {
    planes.insert(planes.end(), tight.begin(), tight.end());
  }
  auto* box = vtkRaystageBoxEntryExit::SafeDownCast(chosen);
  if (box && !box->SetCut(plan.CropBox, planes) && !settings.Provider)
  {
    chosen = this->Rasterised; // more planes than the module holds
  }
  return chosen;
}

bool vtkRaystageFramePlanner::UpdateEntryExit(
  const vtkRaystageFrame& frame, const vtkRaystageFramePlan& plan)
{
  const vtkMTimeType geometryTime = plan.EntryExit->UsesProxyGeometry()
    ? frame.RayCaster->GetProxySource().GetGeometryTime(frame.Image, plan.Proxy)
    : frame.Image->GetMTime();
  this->EntryExitTimer->ReusableStart();
  const bool ready = plan.EntryExit->Update(
    frame.Renderer, frame.Volume, plan.TextureToClip, plan.Mirrored, geometryTime);
  this->EntryExitTimer->ReusableStop();
  return ready;
}

double vtkRaystageFramePlanner::TextureBudgetBytes(int maximumTextureMemory)
{
  constexpr double MiB = 1024.0 * 1024.0;
  if (maximumTextureMemory > 0)
  {
    return maximumTextureMemory * MiB;
  }
  // Dedicated video memory in KiB, where the driver says (NVIDIA, AMD); half of it.
  GLint kib[4] = { 0, 0, 0, 0 };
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
