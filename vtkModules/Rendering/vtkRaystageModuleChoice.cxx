// VTK-HeaderTest-Exclude: vtkRaystageModuleChoice.cxx
#include "vtkRaystageModuleChoice.h"

#include "vtkRaystageGradientOpacityTable.h"
#include "vtkRaystageResources.h"

#include "vtkContourValues.h"
#include "vtkVolumeProperty.h"

namespace
{
using Slot = vtkRaystageSlot;

const vtkRaystageModule* Chosen(const vtkRaystageModuleSettings& settings, Slot slot)
{
  return vtkRaystageModules::Find(slot, settings.Modes[static_cast<int>(slot)]);
}

const vtkRaystageModule* ChooseClassification(
  const vtkRaystageModuleSettings& settings, vtkVolumeProperty* property, std::string& note)
{
  const vtkRaystageModule* classification = Chosen(settings, Slot::Classification);
  if ((classification->Needs & RS_NEEDS_TRANSFER_FUNCTION_2D) &&
    !vtkRaystageTransferFunction2DTable::IsAvailable(property))
  {
    note += "Raystage: " + classification->Name + " classification needs an RGBA 2D transfer "
      "function (vtkVolumeProperty::SetTransferFunction2D); using the 1D transfer function. ";
    return vtkRaystageModules::Find(Slot::Classification, vtkRaystageModes::TRANSFER_FUNCTION_1D);
  }
  return classification;
}

// Several components drawn together: their own classification in place of the chosen one.
const vtkRaystageModule* ChooseComponentClassification(
  const vtkRaystageModuleSettings& settings, std::string& note)
{
  const vtkRaystageModule* components = vtkRaystageModules::Get(settings.IndependentComponents
      ? vtkRaystageModuleRole::IndependentComponents
      : (settings.Components == 4 ? vtkRaystageModuleRole::DependentRGBA
                                  : vtkRaystageModuleRole::LuminanceAlpha));
  const vtkRaystageModule* chosen = Chosen(settings, Slot::Classification);
  if (chosen && chosen->Mode != vtkRaystageModes::TRANSFER_FUNCTION_1D)
  {
    note += "Raystage: " + chosen->Name + " classification is for one component; " +
      std::to_string(settings.Components) + " components are drawn with " + components->Name + ". ";
  }
  return components;
}

// Shading only where the compositing shades. The volume property's Shade
// lights DVR and ISO (the stock mapper's composite and isosurface blends)
// with VTK's stock model unless ShadingMode names another model.
const vtkRaystageModule* ChooseShading(const vtkRaystageModuleSettings& settings,
  const vtkRaystageModule* compositing, vtkVolumeProperty* property, std::string& note)
{
  const vtkRaystageModule* none =
    vtkRaystageModules::Find(Slot::Shading, vtkRaystageModes::SHADING_NONE);
  if (!compositing->Shades)
  {
    return none;
  }
  const vtkRaystageModule* chosen = Chosen(settings, Slot::Shading);
  const bool shade = property && property->GetShade() && compositing->LitByPropertyShade;
  if (chosen->Mode == vtkRaystageModes::SHADING_NONE)
  {
    return shade ? vtkRaystageModules::Find(Slot::Shading, vtkRaystageModes::STOCK) : none;
  }
  if (shade && chosen->Mode != vtkRaystageModes::STOCK)
  {
    note += "Raystage: the volume property's Shade is ignored while ShadingMode is " +
      chosen->Name + ", which lights the volume with its own model; with ShadingMode None, "
      "Shade lights it as VTK's stock mapper does. ";
  }
  return chosen;
}

// Lighting that the stock model does per component, Raystage once for the mixed colour.
void NoteComponentLighting(const vtkRaystageModuleSettings& settings,
  const vtkRaystageModule* shading, std::string& note)
{
  if (settings.Components > 1 && settings.IndependentComponents &&
    shading->Mode != vtkRaystageModes::SHADING_NONE)
  {
    note += "Raystage: " + shading->Name + " shading lights independent components once, "
      "after they are mixed, with component 0's gradient, Ambient, Diffuse, Specular and "
      "SpecularPower (the stock mapper lights each component with its own). ";
  }
}

// A gradient is compiled in only when a module (or a user's text) reads one.
const vtkRaystageModule* ChooseGradient(const vtkRaystageModuleSettings& settings,
  const vtkRaystageShaderConfiguration& config, vtkImageData* image, std::string& note)
{
  bool needed = (config.Needs() & RS_NEEDS_GRADIENT) != 0;
  for (Slot slot : { Slot::Classification, Slot::Shading, Slot::Compositing })
  {
    needed = needed || config.Override(slot).find("rs_gradient") != std::string::npos;
  }
  if (!needed)
  {
    return vtkRaystageModules::Find(Slot::Gradient, vtkRaystageModes::GRADIENT_NONE);
  }
  const vtkRaystageModule* gradient = Chosen(settings, Slot::Gradient);
  if (gradient->Mode == vtkRaystageModes::GRADIENT_NONE)
  {
    note += "Raystage: GradientMode None, but the shading, classification or compositing needs "
            "a gradient; using central differences. ";
    gradient = vtkRaystageModules::Find(Slot::Gradient, vtkRaystageModes::CENTRAL_DIFFERENCE);
  }
  if (gradient->Reads(&vtkRaystageMakeResource<vtkRaystageGradientTexture>) &&
    !vtkRaystageGradientTexture::FindArray(image, settings.GradientArrayName))
  {
    note += "Raystage: GradientMode " + gradient->Name + " needs a 3-component point array '" +
      std::string(settings.GradientArrayName ? settings.GradientArrayName : "") +
      "' (apply RaystageGradient); using central differences. ";
    gradient = vtkRaystageModules::Find(Slot::Gradient, vtkRaystageModes::CENTRAL_DIFFERENCE);
  }
  return gradient;
}
} // namespace

vtkRaystageShaderConfiguration vtkRaystageModuleChoice::Choose(
  const vtkRaystageModuleSettings& settings, vtkImageData* image, vtkVolumeProperty* property,
  std::string& note)
{
  vtkRaystageShaderConfiguration config;
  config.Set(Slot::RayStart, Chosen(settings, Slot::RayStart));
  config.Set(Slot::Output, Chosen(settings, Slot::Output));
  const vtkRaystageModule* compositing = Chosen(settings, Slot::Compositing);
  config.Set(Slot::Compositing, compositing);
  if (compositing->Reads(&vtkRaystageMakeResource<vtkRaystageIsoValueTable>) && property &&
    property->GetIsoSurfaceValues()->GetNumberOfContours() == 0)
  {
    note += "Raystage: " + compositing->Name + " compositing has no isosurface values "
      "(vtkVolumeProperty::GetIsoSurfaceValues); nothing is drawn. ";
  }
  config.Set(Slot::Classification, settings.Components > 1
      ? ChooseComponentClassification(settings, note)
      : ChooseClassification(settings, property, note));
  // Shading (and the user's shading text) only where the compositing shades.
  const bool shades = compositing->Shades;
  config.Set(Slot::Shading, ChooseShading(settings, compositing, property, note));
  NoteComponentLighting(settings, config.Get(Slot::Shading), note);
  config.Overrides = settings.Overrides;
  if (!shades)
  {
    config.Overrides[static_cast<int>(Slot::Shading)].clear();
  }
  config.Set(Slot::Gradient, ChooseGradient(settings, config, image, note));
  // The 2D classification holds its own gradient axis (stock reads no gradient opacity with it).
  config.GradientOpacity = !(config.Get(Slot::Classification)->Needs & RS_NEEDS_TRANSFER_FUNCTION_2D) &&
    vtkRaystageGradientOpacityTable::IsUsed(property, settings.Components);
  const bool counts = (config.Get(Slot::Output)->Needs & RS_NEEDS_SAMPLE_COUNTS) != 0;
  config.Set(Slot::Statistics, vtkRaystageModules::Get(
    counts ? vtkRaystageModuleRole::Counting : vtkRaystageModuleRole::NoCounting));
  config.Set(Slot::Skipping, vtkRaystageModules::Get(vtkRaystageModuleRole::NoSkipping));
  return config;
}

bool vtkRaystageModuleChoice::ReadsAllComponents(
  int components, vtkVolumeProperty* property, int vectorMode)
{
  if (!property || components < 2 || components > 4)
  {
    return false;
  }
  if (!property->GetIndependentComponents())
  {
    return components == 2 || components == 4;
  }
  return vectorMode == vtkRaystageModes::NO_VECTOR_MODE;
}

bool vtkRaystageModuleChoice::IsExactWithoutInvisibleBlocks(
  const vtkRaystageShaderConfiguration& config)
{
  const vtkRaystageModule* classification = config.Get(Slot::Classification);
  const bool rule = classification->BlockRule != vtkRaystageBlockRule::NotSkippable &&
    (classification->BlockRule != vtkRaystageBlockRule::Table2D ||
      config.Get(Slot::Gradient)->BoundedByBlockGradients);
  // A label map gives masked samples functions of their own: the block grid does not hold them.
  const bool labels = config.Mask == 2;
  return rule && !labels && config.Get(Slot::Compositing)->ExactWithoutInvisibleSamples &&
    config.Override(Slot::Classification).empty() && config.Override(Slot::Compositing).empty();
}
