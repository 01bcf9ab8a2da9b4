#include "pqRaystageDisplayUtilities.h"

#include "vtkRaystageVolumeRepresentation.h"
#include "vtkSMRaystageVolumeRepresentationProxy.h"

#include "pqDataRepresentation.h"
#include "pqServer.h"

#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QString>

vtkSMProxy* pqRaystageDisplayUtilities::raystageSubProxy(pqDataRepresentation* display)
{
  vtkSMProxy* proxy = display ? display->getProxy() : nullptr;
  if (!proxy || !proxy->GetProperty("Representation") ||
    QString(vtkSMPropertyHelper(proxy, "Representation").GetAsString()) != "Raystage")
  {
    return nullptr;
  }
  // The Raystage sub-proxy owns the properties the display exposes from it.
  vtkSMProperty* owned = proxy->GetProperty("FragmentShaderSource");
  return owned ? owned->GetParent() : nullptr;
}

vtkRaystageMapper* pqRaystageDisplayUtilities::localMapper(pqDataRepresentation* display)
{
  vtkSMProxy* sub = pqRaystageDisplayUtilities::raystageSubProxy(display);
  if (!sub || pqRaystageDisplayUtilities::isRemote(display))
  {
    return nullptr;
  }
  auto* local = vtkRaystageVolumeRepresentation::SafeDownCast(sub->GetClientSideObject());
  return local ? local->GetRaystageMapper() : nullptr;
}

bool pqRaystageDisplayUtilities::isRemote(pqDataRepresentation* display)
{
  return display && display->getServer() && display->getServer()->isRemote();
}

void pqRaystageDisplayUtilities::pullRenderedInformation(vtkSMProxy* raystage, const char* name)
{
  if (auto* proxy = vtkSMRaystageVolumeRepresentationProxy::SafeDownCast(raystage))
  {
    proxy->UpdateRenderedPropertyInformation(name);
  }
  else if (raystage->GetProperty(name))
  {
    raystage->UpdatePropertyInformation(raystage->GetProperty(name));
  }
}
