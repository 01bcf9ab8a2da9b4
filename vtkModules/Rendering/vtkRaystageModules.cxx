// VTK-HeaderTest-Exclude: vtkRaystageModules.cxx
#include "vtkRaystageModules.h"

#include "vtkRaystageComponentTables.h"
#include "vtkRaystageModuleUniforms.h"
#include "vtkRaystageResources.h"
#include "vtkRaystageShaderFolder.h"
#include "vtkRaystageShaderLibrary.h"
#include "vtkRaystageStockLighting.h"

#include <algorithm>
#include <deque>
#include <map>

namespace
{
using Slot = vtkRaystageSlot;
using Rule = vtkRaystageBlockRule;
using Role = vtkRaystageModuleRole;
using Combine = vtkRaystagePieceCombine;
using M = vtkRaystageModes;

template <class T>
vtkRaystageResourceFactory Resource()
{
  return &vtkRaystageMakeResource<T>;
}

// One record, said field by field: Record(slot, mode, name, file).Needs(...).Shades()...
class Record
{
public:
  Record(Slot slot, int mode, const char* name, const char* file)
  {
    this->M.Slot = slot;
    this->M.Mode = mode;
    this->M.Name = name;
    this->M.File = file;
  }
  /// A module the mapper or a pass picks for its role (no mode).
  Record(Slot slot, Role role, const char* name, const char* file)
    : Record(slot, -1, name, file)
  {
    this->M.Role = role;
  }
  Record& Needs(unsigned needs) { return this->M.Needs |= needs, *this; }
  Record& Reads(vtkRaystageResourceFactory kind) { return this->M.Resources.push_back(kind), *this; }
  Record& Uniforms(vtkRaystageUniformSetter setter) { return this->M.SetUniforms = setter, *this; }
  Record& Skips(Rule rule) { return this->M.BlockRule = rule, *this; }
  Record& EndsStepsAtSamples() { return this->M.StepsEndAtSamples = true, *this; }
  Record& ReadsRayEnds() { return this->M.ReadsRayEnds = true, *this; }
  Record& BoundedByBlockGradients() { return this->M.BoundedByBlockGradients = true, *this; }
  Record& Shades() { return this->M.Shades = true, *this; }
  Record& LitByPropertyShade() { return this->M.LitByPropertyShade = true, *this; }
  Record& ExactWithoutInvisibleSamples() { return this->M.ExactWithoutInvisibleSamples = true, *this; }
  Record& TerminatesEarly() { return this->M.TerminatesEarly = true, *this; }
  Record& HasDepth() { return this->M.HasDepth = true, *this; }
  Record& AdaptsSteps() { return this->M.AdaptsSteps = true, *this; }
  Record& EndsAtHit() { return this->M.EndsAtHit = true, *this; }
  Record& CombinedBy(Combine combine) { return this->M.PieceCombine = combine, *this; }
  operator vtkRaystageModule() const { return this->M; }

private:
  vtkRaystageModule M;
};

Record Lit(int mode, const char* name, const char* file)
{
  return Record(Slot::Shading, mode, name, file)
    .Needs(RS_NEEDS_GRADIENT)
    .Uniforms(vtkRaystageModuleUniforms::SetLighting);
}

// Multi-component volumes (chosen from the input and IndependentComponents, not by a mode).
// Not skippable: the block grid holds one value per point, not the components' opacities.
Record Components(Role role, const char* name, const char* file)
{
  return Record(Slot::Classification, role, name, file).Reads(Resource<vtkRaystageComponentTables>());
}

Record Compositing(int mode, const char* name, const char* file)
{
  return Record(Slot::Compositing, mode, name, file);
}

std::deque<vtkRaystageModule> RayStartAndGradients()
{
  return {
    Record(Slot::RayStart, M::MIDPOINT, "Midpoint", "raystart/midpoint"),
    Record(Slot::RayStart, M::JITTERED, "Jittered", "raystart/jittered"),
    Record(Slot::Gradient, M::GRADIENT_NONE, "None", "gradient/none"),
    Record(Slot::Gradient, M::FORWARD_DIFFERENCE, "ForwardDifference", "gradient/forward_difference"),
    Record(Slot::Gradient, M::BACKWARD_DIFFERENCE, "BackwardDifference",
      "gradient/backward_difference"),
    // Central differences are what the block grid's gradient ranges are built from.
    Record(Slot::Gradient, M::CENTRAL_DIFFERENCE, "CentralDifference", "gradient/central_difference")
      .BoundedByBlockGradients(),
    Record(Slot::Gradient, M::SOBEL, "Sobel", "gradient/sobel"),
    Record(Slot::Gradient, M::PRECOMPUTED, "Precomputed", "gradient/precomputed")
      .Reads(Resource<vtkRaystageGradientTexture>()),
  };
}

std::deque<vtkRaystageModule> ClassificationsAndShadings()
{
  return {
    Record(Slot::Classification, M::INTENSITY, "Intensity", "classification/intensity")
      .Skips(Rule::Intensity),
    Record(Slot::Classification, M::TRANSFER_FUNCTION_1D, "TransferFunction1D",
      "classification/transfer_function_1d")
      .Skips(Rule::Table1D)
      .AdaptsSteps(),
    Record(Slot::Classification, M::TRANSFER_FUNCTION_2D, "TransferFunction2D",
      "classification/transfer_function_2d")
      .Skips(Rule::Table2D)
      .Needs(RS_NEEDS_GRADIENT | RS_NEEDS_TRANSFER_FUNCTION_2D)
      .Reads(Resource<vtkRaystageTransferFunction2DTable>()),
    Record(Slot::Classification, M::PRE_INTEGRATED, "PreIntegrated", "classification/pre_integrated")
      .Skips(Rule::PreIntegrated)
      .Reads(Resource<vtkRaystagePreIntegrationTable>())
      .EndsStepsAtSamples()
      .ReadsRayEnds()
      .AdaptsSteps(),
    Components(Role::DependentRGBA, "DependentRGBA", "classification/dependent_rgba"),
    Components(Role::LuminanceAlpha, "LuminanceAlpha", "classification/luminance_alpha"),
    Components(Role::IndependentComponents, "IndependentComponents",
      "classification/independent_components"),
    Record(Slot::Shading, M::SHADING_NONE, "None", "shading/none"),
    Lit(M::LAMBERT, "Lambert", "shading/lambert"),
    Lit(M::PHONG, "Phong", "shading/phong"),
    Lit(M::BLINN_PHONG, "BlinnPhong", "shading/blinn_phong"),
    // VTK's stock model: its own gradient (the stock mapper's), not the gradient slot's.
    Record(Slot::Shading, M::STOCK, "Stock", "shading/stock")
      .Uniforms(vtkRaystageStockLighting::SetUniforms),
  };
}

std::deque<vtkRaystageModule> Compositings()
{
  return {
    Compositing(M::DVR, "DVR", "compositing/dvr")
      .Shades().LitByPropertyShade().ExactWithoutInvisibleSamples().TerminatesEarly().HasDepth()
      .AdaptsSteps().CombinedBy(Combine::OrderedOver),
    Compositing(M::MIP, "MIP", "compositing/mip").CombinedBy(Combine::MaximumValue),
    Compositing(M::MINIP, "MinIP", "compositing/minip").CombinedBy(Combine::MinimumValue),
    Compositing(M::AVERAGE, "Average", "compositing/average").CombinedBy(Combine::ValueSum),
    Compositing(M::ADDITIVE, "Additive", "compositing/additive")
      .ExactWithoutInvisibleSamples().CombinedBy(Combine::Sum),
    Compositing(M::ISO, "ISO", "compositing/iso")
      .Shades().LitByPropertyShade().TerminatesEarly().HasDepth().EndsAtHit()
      .Reads(Resource<vtkRaystageIsoValueTable>())
      .Uniforms(vtkRaystageModuleUniforms::SetIsosurfaces).CombinedBy(Combine::OrderedOver),
    Compositing(M::FIRST_HIT_POINT, "FirstHitPoint", "compositing/first_hit_point")
      .ExactWithoutInvisibleSamples().HasDepth().EndsAtHit(),
    Compositing(M::FIRST_HIT_NORMAL, "FirstHitNormal", "compositing/first_hit_normal")
      .ExactWithoutInvisibleSamples().HasDepth().EndsAtHit().Needs(RS_NEEDS_GRADIENT),
    // VTK's own average and additive (BlendMode AVERAGE_INTENSITY_BLEND, ADDITIVE_BLEND).
    Compositing(M::AVERAGE_STOCK, "AverageStock", "compositing/average_stock")
      .CombinedBy(Combine::ValueSum),
    Compositing(M::ADDITIVE_STOCK, "AdditiveStock", "compositing/additive_stock")
      .ExactWithoutInvisibleSamples().CombinedBy(Combine::Sum),
    Compositing(M::MIDA, "MIDA", "compositing/mida")
      .Shades().TerminatesEarly().CombinedBy(Combine::Ordered),
    // MIDA continuing the pieces in front (the rounds of the Ordered combination).
    Record(Slot::Compositing, Role::ResumedMIDA, "MIDAResumed", "compositing/mida_resumed")
      .Shades().TerminatesEarly(),
  };
}

std::deque<vtkRaystageModule> OutputsAndFrameModules()
{
  return {
    Record(Slot::Output, M::FINAL, "Final", "output/final"),
    Record(Slot::Output, M::ENTRY_POINTS, "EntryPoints", "output/entry_points"),
    Record(Slot::Output, M::EXIT_POINTS, "ExitPoints", "output/exit_points"),
    Record(Slot::Output, M::RAY_LENGTH, "RayLength", "output/ray_length"),
    Record(Slot::Output, M::SAMPLE_COUNT, "SampleCount", "output/sample_count")
      .Needs(RS_NEEDS_SAMPLE_COUNTS),
    Record(Slot::Output, Role::StatisticsOutput, "Statistics", "output/statistics")
      .Needs(RS_NEEDS_SAMPLE_COUNTS),
    Record(Slot::Output, Role::PartialOutput, "Partial", "output/partial"),
    Record(Slot::Output, Role::ResolveOutput, "Resolve", "output/resolve"),
    Record(Slot::Output, Role::PieceOrderOutput, "PieceOrder", "output/piece_order"),
    Record(Slot::Output, Role::PieceEntryOutput, "PieceEntry", "output/piece_entry"),
    Record(Slot::Output, Role::ResolvedImageOutput, "ResolveImage", "output/resolve_image"),
    // The stage capture's (vtkRaystageMapper::CaptureStages); Depth only with parts/depth/write.
    Record(Slot::Output, Role::SkippedFractionOutput, "SkippedFraction", "output/skipped_fraction"),
    Record(Slot::Output, Role::DepthOutput, "Depth", "output/depth"),
    Record(Slot::Skipping, Role::NoSkipping, "None", "skipping/none"),
    Record(Slot::Skipping, Role::EmptyBlockSkipping, "EmptyBlocks", "skipping/empty_blocks"),
    Record(Slot::Statistics, Role::NoCounting, "None", "statistics/none"),
    Record(Slot::Statistics, Role::Counting, "Count", "statistics/count"),
    Record(Slot::EntryExit, Role::TexturesEntryExit, "Textures", "entryexit/textures")
      .Needs(RS_NEEDS_ENTRY_EXIT_TEXTURES),
    Record(Slot::EntryExit, Role::BoxEntryExit, "Box", "entryexit/box"),
    Record(Slot::EntryExit, Role::EverywhereEntryExit, "Everywhere", "entryexit/everywhere"),
  };
}

// The built-in modules: every choice of every slot, in the order of their modes.
std::deque<vtkRaystageModule> BuiltInModules()
{
  std::deque<vtkRaystageModule> all;
  for (const auto& part :
    { RayStartAndGradients(), ClassificationsAndShadings(), Compositings(), OutputsAndFrameModules() })
  {
    all.insert(all.end(), part.begin(), part.end());
  }
  return all;
}

struct Registry
{
  std::deque<vtkRaystageModule> Modules = BuiltInModules(); // a deque: records never move
  std::map<std::string, std::string> Sources;               // GLSL of registered modules
};

Registry& TheRegistry()
{
  static Registry registry;
  return registry;
}
} // namespace

bool vtkRaystageModule::Reads(vtkRaystageResourceFactory kind) const
{
  return std::find(this->Resources.begin(), this->Resources.end(), kind) != this->Resources.end();
}

const vtkRaystageModule* vtkRaystageModules::Find(vtkRaystageSlot slot, int mode)
{
  for (const vtkRaystageModule& m : TheRegistry().Modules)
  {
    if (m.Slot == slot && m.Role == Role::Selectable && m.Mode == mode)
    {
      return &m;
    }
  }
  return nullptr;
}

const vtkRaystageModule* vtkRaystageModules::Get(vtkRaystageModuleRole role)
{
  for (const vtkRaystageModule& m : TheRegistry().Modules)
  {
    if (role != Role::Selectable && m.Role == role)
    {
      return &m;
    }
  }
  return nullptr;
}

std::vector<const vtkRaystageModule*> vtkRaystageModules::InSlot(vtkRaystageSlot slot)
{
  std::vector<const vtkRaystageModule*> modules;
  for (const vtkRaystageModule& m : TheRegistry().Modules)
  {
    if (m.Slot == slot)
    {
      modules.push_back(&m);
    }
  }
  return modules;
}

bool vtkRaystageModules::Register(
  const vtkRaystageModule& module, const std::string& glsl, std::string* why)
{
  std::string reason;
  for (const vtkRaystageModule* other : InSlot(module.Slot))
  {
    if ((other->Role == Role::Selectable && other->Mode == module.Mode) || other->Name == module.Name || other->File == module.File)
    {
      reason = std::string("the ") + SlotName(module.Slot) + " slot already has a module '" +
        other->Name + "' (mode " + std::to_string(other->Mode) + ", " + other->File + ")";
    }
  }
  if (module.Mode < 0 || module.Role != Role::Selectable)
  {
    reason = "a registered module is chosen by its mode: it needs a Mode of 0 or more";
  }
  if (module.Name.empty() || module.File.empty() || glsl.empty())
  {
    reason = "a module needs a name, a file name and GLSL text";
  }
  if (!reason.empty())
  {
    if (why)
    {
      *why = reason;
    }
    return false;
  }
  Registry& registry = TheRegistry();
  registry.Modules.push_back(module);
  registry.Sources[module.File] = glsl;
  return true;
}

const char* vtkRaystageModules::GetSource(const std::string& file)
{
  const Registry& registry = TheRegistry();
  auto found = registry.Sources.find(file);
  if (found != registry.Sources.end())
  {
    return found->second.c_str();
  }
  const char* live = vtkRaystageShaderFolder::Instance().Find(file);
  return live ? live : vtkRaystageShaderLibrary::GetSource(file.c_str());
}

void vtkRaystageModules::SetShaderDirectory(const std::string& folder)
{
  vtkRaystageShaderFolder::Instance().SetPath(folder);
}

std::string vtkRaystageModules::GetShaderDirectory()
{
  return vtkRaystageShaderFolder::Instance().GetPath();
}

unsigned long vtkRaystageModules::RefreshShaderDirectory()
{
  return vtkRaystageShaderFolder::Instance().Refresh();
}

unsigned long vtkRaystageModules::GetShaderDirectoryVersion()
{
  return vtkRaystageShaderFolder::Instance().GetVersion();
}

const char* vtkRaystageModules::SlotName(vtkRaystageSlot slot)
{
  static const char* const names[vtkRaystageSlotCount] = { "Skeleton", "RayStart", "Gradient",
    "Classification", "Shading", "Compositing", "Output", "Skipping", "Statistics", "EntryExit" };
  return names[static_cast<int>(slot)];
}

const char* vtkRaystageModules::SlotFolder(vtkRaystageSlot slot)
{
  static const char* const folders[vtkRaystageSlotCount] = { "", "raystart", "gradient",
    "classification", "shading", "compositing", "output", "skipping", "statistics", "entryexit" };
  return folders[static_cast<int>(slot)];
}
