#include "pqRaystagePanelInterface.h"

#include "pqPropertyWidget.h"
#include "pqRaystageHiddenPropertyDecorator.h"

#include "vtkSMProperty.h"
#include "vtkSMProxy.h"

#include <cstring>

namespace
{
// Shared display properties that only the surface representation reads: the
// Styling group (ParaView hides it for Volume), the Lighting group but for the
// four coefficients Raystage's shading reads, edges, backfaces, surface-only
// miscellany and ray tracing.
const char* const IgnoredByRaystage[] = { "Opacity", "PointSize", "LineWidth",
  "RenderLinesAsTubes", "RenderPointsAsSpheres", "Interpolation", "SpecularColor", "Luminosity",
  "Roughness", "Metallic", "EdgeTint", "Anisotropy", "AnisotropyRotation", "BaseIOR",
  "CoatStrength", "CoatIOR", "CoatRoughness", "CoatColor", "SelectTCoordArray",
  "SelectNormalArray", "SelectTangentArray", "Texture", "RepeatTextures", "InterpolateTextures",
  "SeamlessU", "SeamlessV", "UseMipmapTextures", "ShowTexturesOnBackface", "BaseColorTexture",
  "NormalTexture", "NormalScale", "CoatNormalTexture", "CoatNormalScale", "MaterialTexture",
  "OcclusionStrength", "AnisotropyTexture", "EmissiveTexture", "EmissiveFactor", "FlipTextures",
  "EdgeColor", "BackfaceRepresentation", "BackfaceAmbientColor", "BackfaceDiffuseColor",
  "BackfaceOpacity", "InterpolateScalarsBeforeMapping", "Triangulate", "UseShaderReplacements",
  "ShaderReplacements", "NonlinearSubdivisionLevel", "BlockColorsDistinctValues",
  "OSPRayUseScaleArray", "OSPRayScaleArray", "OSPRayScaleFunction", "OSPRayMaterial" };

// Whether the proxy is a display that can be shown as Raystage: it exposes
// the Raystage group's properties.
bool OffersRaystage(vtkSMProxy* proxy)
{
  return proxy && proxy->GetProperty("Representation") &&
    proxy->GetProperty("RaystageScalarOpacityUnitDistance");
}
}

pqRaystagePanelInterface::pqRaystagePanelInterface(QObject* parent)
  : QObject(parent)
{
}

pqRaystagePanelInterface::~pqRaystagePanelInterface() = default;

bool pqRaystagePanelInterface::IsIgnoredByRaystage(const char* name)
{
  if (!name)
  {
    return false;
  }
  for (const char* ignored : IgnoredByRaystage)
  {
    if (std::strcmp(name, ignored) == 0)
    {
      return true;
    }
  }
  return false;
}

void pqRaystagePanelInterface::createDefaultWidgetDecorators(pqPropertyWidget* widget)
{
  vtkSMProxy* proxy = widget ? widget->proxy() : nullptr;
  if (!OffersRaystage(proxy) || !widget->property())
  {
    return;
  }
  if (IsIgnoredByRaystage(proxy->GetPropertyName(widget->property())))
  {
    new pqRaystageHiddenPropertyDecorator(widget);
  }
}
