// VTK-HeaderTest-Exclude: vtkRaystageModules.cxx
#include "vtkRaystageModules.h"

#include "vtkRaystageModuleUniforms.h"
#include "vtkRaystageShaderFolder.h"
#include "vtkRaystageShaderLibrary.h"

#include <deque>
#include <map>

namespace
{
using Slot = vtkRaystageSlot;
using Rule = vtkRaystageBlockRule;

vtkRaystageModule Module(Slot slot, int mode, const char* name, const char* file, unsigned needs = 0)
{
  vtkRaystageModule m;
  m.Slot = slot;
  m.Mode = mode;
  m.Name = name;
  m.File = file;
  m.Needs = needs;
  return m;
}

vtkRaystageModule Lit(int mode, const char* name, const char* file)
{
  vtkRaystageModule m = Module(Slot::Shading, mode, name, file, RS_NEEDS_GRADIENT);
  m.SetUniforms = vtkRaystageModuleUniforms::SetLighting;
  return m;
}

vtkRaystageModule WithUniforms(vtkRaystageModule m, vtkRaystageUniformSetter setter)
{
  m.SetUniforms = setter;
  return m;
}

vtkRaystageModule BoundedGradient(int mode, const char* name, const char* file)
{
  vtkRaystageModule m = Module(Slot::Gradient, mode, name, file);
  m.BoundedByBlockGradients = true;
  return m;
}

vtkRaystageModule Classification(int mode, const char* name, const char* file, Rule rule,
  unsigned needs = 0)
{
  vtkRaystageModule m = Module(Slot::Classification, mode, name, file, needs);
  m.BlockRule = rule;
  return m;
}

// Multi-component volumes (chosen from the input and IndependentComponents, not by a mode).
// Not skippable: the block grid holds one value per point, not the components' opacities.
vtkRaystageModule Components(const char* name, const char* file)
{
  return Classification(-1, name, file, Rule::NotSkippable, RS_NEEDS_COMPONENT_TABLES);
}

vtkRaystageModule Compositing(int mode, const char* name, const char* file, bool shades,
  bool exactWithoutInvisible, bool terminatesEarly, unsigned needs = 0)
{
  vtkRaystageModule m = Module(Slot::Compositing, mode, name, file, needs);
  m.Shades = shades;
  m.ExactWithoutInvisibleSamples = exactWithoutInvisible;
  m.TerminatesEarly = terminatesEarly;
  return m;
}

vtkRaystageModule EndingAtSamples(vtkRaystageModule m)
{
  m.StepsEndAtSamples = true;
  return m;
}

vtkRaystageModule WithDepth(vtkRaystageModule m)
{
  m.HasDepth = true;
  return m;
}

vtkRaystageModule EndingAtHit(vtkRaystageModule m)
{
  m.EndsAtHit = true;
  return m;
}

vtkRaystageModule CombinedBy(vtkRaystageModule m, vtkRaystagePieceCombine combine)
{
  m.PieceCombine = combine;
  return m;
}

// The built-in modules. Modes are the values of vtkRaystageMapper's enums.
std::deque<vtkRaystageModule> BuiltInModules()
{
  std::deque<vtkRaystageModule> all = {
    Module(Slot::RayStart, 0, "Midpoint", "raystart/midpoint"),
    Module(Slot::RayStart, 1, "Jittered", "raystart/jittered"),
    Module(Slot::Gradient, 0, "None", "gradient/none"),
    Module(Slot::Gradient, 1, "ForwardDifference", "gradient/forward_difference"),
    Module(Slot::Gradient, 2, "BackwardDifference", "gradient/backward_difference"),
    // Central differences are what the block grid's gradient ranges are built from.
    BoundedGradient(3, "CentralDifference", "gradient/central_difference"),
    Module(Slot::Gradient, 4, "Sobel", "gradient/sobel"),
    Module(Slot::Gradient, 5, "Precomputed", "gradient/precomputed", RS_NEEDS_GRADIENT_VOLUME),
    Classification(0, "Intensity", "classification/intensity", Rule::Intensity),
    Classification(1, "TransferFunction1D", "classification/transfer_function_1d", Rule::Table1D),
    Classification(2, "TransferFunction2D", "classification/transfer_function_2d", Rule::Table2D,
      RS_NEEDS_GRADIENT | RS_NEEDS_TRANSFER_FUNCTION_2D),
    EndingAtSamples(Classification(3, "PreIntegrated", "classification/pre_integrated",
      Rule::PreIntegrated, RS_NEEDS_PRE_INTEGRATION)),
    Components("DependentRGBA", "classification/dependent_rgba"),
    Components("LuminanceAlpha", "classification/luminance_alpha"),
    Components("IndependentComponents", "classification/independent_components"),
    Module(Slot::Shading, 0, "None", "shading/none"),
    Lit(1, "Lambert", "shading/lambert"),
    Lit(2, "Phong", "shading/phong"),
    Lit(3, "BlinnPhong", "shading/blinn_phong"),
    WithDepth(Compositing(0, "DVR", "compositing/dvr", true, true, true)),
    CombinedBy(Compositing(1, "MIP", "compositing/mip", false, false, false), vtkRaystagePieceCombine::MaximumValue),
    CombinedBy(Compositing(2, "MinIP", "compositing/minip", false, false, false), vtkRaystagePieceCombine::MinimumValue),
    CombinedBy(Compositing(3, "Average", "compositing/average", false, false, false), vtkRaystagePieceCombine::ValueSum),
    CombinedBy(Compositing(4, "Additive", "compositing/additive", false, true, false), vtkRaystagePieceCombine::Sum),
    EndingAtHit(WithDepth(WithUniforms(Compositing(5, "ISO", "compositing/iso", true, false, true,
      RS_NEEDS_ISO_VALUES), vtkRaystageModuleUniforms::SetIsosurfaces))),
    EndingAtHit(WithDepth(
      Compositing(6, "FirstHitPoint", "compositing/first_hit_point", false, true, false))),
    EndingAtHit(WithDepth(Compositing(7, "FirstHitNormal", "compositing/first_hit_normal", false,
      true, false, RS_NEEDS_GRADIENT))),
    CombinedBy(Compositing(8, "MIDA", "compositing/mida", true, false, true),
      vtkRaystagePieceCombine::Ordered),
    // MIDA continuing the pieces in front (the rounds of the Ordered combination).
    Compositing(-1, "MIDAResumed", "compositing/mida_resumed", true, false, true),
    Module(Slot::Output, 0, "Final", "output/final"),
    Module(Slot::Output, 1, "EntryPoints", "output/entry_points"),
    Module(Slot::Output, 2, "ExitPoints", "output/exit_points"),
    Module(Slot::Output, 3, "RayLength", "output/ray_length"),
    Module(Slot::Output, 4, "SampleCount", "output/sample_count", RS_NEEDS_SAMPLE_COUNTS),
    Module(Slot::Output, -1, "Statistics", "output/statistics", RS_NEEDS_SAMPLE_COUNTS),
    Module(Slot::Output, -1, "Partial", "output/partial"),
    Module(Slot::Output, -1, "Resolve", "output/resolve"),
    Module(Slot::Output, -1, "PieceOrder", "output/piece_order"),
    // The stage capture's (vtkRaystageMapper::CaptureStages); Depth only with parts/depth/write.
    Module(Slot::Output, -1, "SkippedFraction", "output/skipped_fraction"),
    Module(Slot::Output, -1, "Depth", "output/depth"),
    Module(Slot::Skipping, 0, "None", "skipping/none"),
    Module(Slot::Skipping, 1, "EmptyBlocks", "skipping/empty_blocks"),
    Module(Slot::Statistics, 0, "None", "statistics/none"),
    Module(Slot::Statistics, 1, "Count", "statistics/count"),
    Module(Slot::EntryExit, 0, "Textures", "entryexit/textures", RS_NEEDS_ENTRY_EXIT_TEXTURES),
    Module(Slot::EntryExit, 1, "Box", "entryexit/box"),
    Module(Slot::EntryExit, -1, "Everywhere", "entryexit/everywhere"),
  };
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

const vtkRaystageModule* vtkRaystageModules::Find(vtkRaystageSlot slot, int mode)
{
  for (const vtkRaystageModule& m : TheRegistry().Modules)
  {
    if (m.Slot == slot && m.Mode == mode)
    {
      return &m;
    }
  }
  return nullptr;
}

const vtkRaystageModule* vtkRaystageModules::FindByName(
  vtkRaystageSlot slot, const std::string& name)
{
  for (const vtkRaystageModule& m : TheRegistry().Modules)
  {
    if (m.Slot == slot && m.Name == name)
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
    if (other->Mode == module.Mode || other->Name == module.Name || other->File == module.File)
    {
      reason = std::string("the ") + SlotName(module.Slot) + " slot already has a module '" +
        other->Name + "' (mode " + std::to_string(other->Mode) + ", " + other->File + ")";
    }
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
