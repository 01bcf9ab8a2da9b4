#include "vtkSMRaystageVolumeRepresentationProxy.h"

#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageModules.h"
#include "vtkPVSession.h"
#include "vtkSMArrayListDomain.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMStringVectorProperty.h"

#include <cstring>
#include <vector>

namespace
{
// Whether the classification module of a mode reads the 2D transfer function.
bool ReadsTransferFunction2D(int mode)
{
  const vtkRaystageModule* module =
    vtkRaystageModules::Find(vtkRaystageSlot::Classification, mode);
  return module && (module->Needs & RS_NEEDS_TRANSFER_FUNCTION_2D);
}

// The first classification module that reads the 2D function (wanted) or the
// plain 1D table (not wanted): what the colour map editor's checkbox switches to.
int ClassificationFor2D(bool wanted)
{
  for (const vtkRaystageModule* module :
    vtkRaystageModules::InSlot(vtkRaystageSlot::Classification))
  {
    const bool reads2D = (module->Needs & RS_NEEDS_TRANSFER_FUNCTION_2D) != 0;
    if (wanted ? reads2D : module->BlockRule == vtkRaystageBlockRule::Table1D)
    {
      return module->Mode;
    }
  }
  return vtkRaystageMapper::TRANSFER_FUNCTION_1D;
}

bool Is(const char* name, const char* what)
{
  return name && std::strcmp(name, what) == 0;
}

// The display's colour map (its LookupTable) when it has the 2D switch, else nullptr.
vtkSMProxy* SwitchingLookupTable(vtkSMProxy* display)
{
  vtkSMProperty* property = display ? display->GetProperty("LookupTable") : nullptr;
  if (!property || vtkSMPropertyHelper(property).GetNumberOfElements() == 0)
  {
    return nullptr;
  }
  vtkSMProxy* lut = vtkSMPropertyHelper(property).GetAsProxy();
  return lut && lut->GetProperty("Use2DTransferFunction") ? lut : nullptr;
}

// The volume representation's properties that Raystage reads and whose
// ParaView group is shown for Volume only: the Raystage group shows this
// sub-proxy's copies, which are written back to the display's.
bool IsTiedToVolume(const char* name)
{
  for (const char* tied :
    { "ScalarOpacityUnitDistance", "UseCropping", "CroppingOrigin", "CroppingScale",
      "UseSeparateOpacityArray", "OpacityArrayName", "OpacityComponent" })
  {
    if (Is(name, tied))
    {
      return true;
    }
  }
  return false;
}

// Restores a flag on every way out of a scope.
class FlagScope
{
public:
  explicit FlagScope(bool& flag)
    : Flag(flag)
  {
    this->Flag = true;
  }
  ~FlagScope() { this->Flag = false; }
  FlagScope(const FlagScope&) = delete;
  FlagScope& operator=(const FlagScope&) = delete;

private:
  bool& Flag;
};
}

vtkStandardNewMacro(vtkSMRaystageVolumeRepresentationProxy);

vtkSMRaystageVolumeRepresentationProxy::vtkSMRaystageVolumeRepresentationProxy() = default;

vtkSMRaystageVolumeRepresentationProxy::~vtkSMRaystageVolumeRepresentationProxy()
{
  if (this->ObservedView)
  {
    this->ObservedView->RemoveObserver(this->ViewObserver);
  }
  if (this->ObservedParent)
  {
    this->ObservedParent->RemoveObserver(this->ParentObserver);
  }
  if (this->ObservedLookupTable)
  {
    this->ObservedLookupTable->RemoveObserver(this->LookupTableObserver);
  }
}

void vtkSMRaystageVolumeRepresentationProxy::CreateVTKObjects()
{
  this->Superclass::CreateVTKObjects();
  vtkSMProxy* parent = this->GetParentProxy();
  if (parent && !this->ObservedParent)
  {
    this->ObservedParent = parent;
    this->ParentObserver = parent->AddObserver(vtkCommand::PropertyModifiedEvent, this,
      &vtkSMRaystageVolumeRepresentationProxy::ParentPropertyModified);
  }
  this->ObserveLookupTable();
}

void vtkSMRaystageVolumeRepresentationProxy::ViewUpdated(vtkSMProxy* view)
{
  this->Superclass::ViewUpdated(view);
  if (view == this->ObservedView)
  {
    return;
  }
  if (this->ObservedView)
  {
    this->ObservedView->RemoveObserver(this->ViewObserver);
  }
  this->ObservedView = view;
  // vtkSMViewProxy fires EndEvent after each still and interactive render.
  this->ViewObserver = view
    ? view->AddObserver(vtkCommand::EndEvent, this,
        &vtkSMRaystageVolumeRepresentationProxy::RefreshRenderInformation)
    : 0;
}

bool vtkSMRaystageVolumeRepresentationProxy::IsShown()
{
  vtkSMProxy* parent = this->GetParentProxy();
  if (!parent || !parent->GetProperty("Representation") || !parent->GetProperty("Visibility"))
  {
    return false;
  }
  const char* type = vtkSMPropertyHelper(parent, "Representation").GetAsString();
  return Is(type, "Raystage") && vtkSMPropertyHelper(parent, "Visibility").GetAsInt() != 0;
}

void vtkSMRaystageVolumeRepresentationProxy::RefreshRenderInformation()
{
  if (!this->ObjectsCreated || !this->IsShown())
  {
    return;
  }
  this->UpdateRenderedPropertyInformation("FrameStatistics");
  this->UpdateRenderedPropertyInformation("FragmentShaderSource");
  this->UpdateRenderedPropertyInformation("StageCaptureCount");
}

void vtkSMRaystageVolumeRepresentationProxy::UpdateRenderedPropertyInformation(const char* name)
{
  vtkSMProperty* property = this->ObjectsCreated && name ? this->GetProperty(name) : nullptr;
  if (!property)
  {
    return;
  }
  // The session pulls from the client whenever the proxy's location includes
  // it, but in client/server the client's representation never renders: pull
  // from the server that rendered (its root rank), which is the same object in
  // a builtin session.
  const vtkTypeUInt32 location = this->Location;
  if ((location & vtkPVSession::CLIENT) && (location & ~vtkPVSession::CLIENT))
  {
    this->Location = location & ~vtkPVSession::CLIENT;
  }
  this->UpdatePropertyInformation(property);
  this->Location = location;
}

void vtkSMRaystageVolumeRepresentationProxy::ParentPropertyModified(
  vtkObject*, unsigned long, void* name)
{
  if (!Is(static_cast<const char*>(name), "Representation") || this->Synchronizing ||
    !this->IsShown() || this->GetSessionProxyManager()->GetInLoadXMLState())
  {
    return;
  }
  if (!vtkSMPVRepresentationProxy::GetUsingScalarColoring(this->GetParentProxy()))
  {
    FlagScope scope(this->Synchronizing);
    this->ColorByFirstArray();
    // The new colour map's change arrived while Synchronizing.
    this->ObserveLookupTable();
    this->JoinLookupTable();
  }
}

void vtkSMRaystageVolumeRepresentationProxy::ColorByFirstArray()
{
  auto* parent = vtkSMPVRepresentationProxy::SafeDownCast(this->GetParentProxy());
  vtkSMProperty* colorArray = parent ? parent->GetProperty("ColorArrayName") : nullptr;
  auto* arrays = colorArray ? colorArray->FindDomain<vtkSMArrayListDomain>() : nullptr;
  if (!arrays || arrays->GetNumberOfStrings() == 0)
  {
    return; // nothing to colour by: the server's representation reports it
  }
  unsigned int index = 0;
  for (unsigned int i = 0; i < arrays->GetNumberOfStrings(); ++i)
  {
    if (arrays->GetFieldAssociation(i) == vtkDataObject::POINT)
    {
      index = i;
      break;
    }
  }
  if (parent->SetScalarColoring(arrays->GetString(index), arrays->GetFieldAssociation(index)))
  {
    // As if the user had picked the array: the colour map spans its range.
    parent->RescaleTransferFunctionToDataRange(true);
  }
}

void vtkSMRaystageVolumeRepresentationProxy::SetPropertyModifiedFlag(const char* name, int flag)
{
  this->Superclass::SetPropertyModifiedFlag(name, flag);
  // Only the Raystage sub-proxy of a display has a partner to keep in step;
  // changes made while propagating come back here and are ignored.
  if (!flag || this->Synchronizing || !this->GetParentProxy())
  {
    return;
  }
  FlagScope scope(this->Synchronizing);
  vtkSMProxy* parent = this->GetParentProxy();
  if (Is(name, "ClassificationMode"))
  {
    this->ClassificationModeChanged();
  }
  else if (Is(name, "UseTransfer2D"))
  {
    this->UseTransfer2DChanged();
    this->PushToLookupTable();
  }
  else if (Is(name, "LookupTable"))
  {
    this->ObserveLookupTable();
    this->JoinLookupTable();
  }
  else if (Is(name, "RaystageIsosurfaceValues"))
  {
    // The panel's or a script's edit: into the display's IsosurfaceValues (the
    // volume representation's property), which the link copies back here.
    if (CopyIfDifferent(this->GetProperty(name), parent->GetProperty("IsosurfaceValues")))
    {
      parent->UpdateProperty("IsosurfaceValues");
      this->UpdateProperty("IsosurfaceValues");
    }
  }
  else if (Is(name, "IsosurfaceValues"))
  {
    // Shared from the volume representation: show the same values.
    CopyIfDifferent(this->GetProperty(name), this->GetProperty("RaystageIsosurfaceValues"));
  }
  else if (IsTiedToVolume(name))
  {
    this->TiedPropertyChanged(name);
  }
}

void vtkSMRaystageVolumeRepresentationProxy::TiedPropertyChanged(const char* name)
{
  // A change shared from the volume representation arrives equal (no-op); an
  // edit of the Raystage group's copy differs and goes to the display's.
  vtkSMProxy* parent = this->GetParentProxy();
  if (CopyIfDifferent(this->GetProperty(name), parent->GetProperty(name)))
  {
    parent->UpdateProperty(name);
    this->UpdateProperty(name);
  }
}

void vtkSMRaystageVolumeRepresentationProxy::ClassificationModeChanged()
{
  vtkSMProxy* parent = this->GetParentProxy();
  vtkSMProperty* use2D = parent->GetProperty("UseTransfer2D");
  if (!use2D)
  {
    return;
  }
  const int wanted =
    ReadsTransferFunction2D(vtkSMPropertyHelper(this, "ClassificationMode").GetAsInt()) ? 1 : 0;
  if (vtkSMPropertyHelper(use2D).GetAsInt() != wanted)
  {
    vtkSMPropertyHelper(use2D).Set(wanted);
    parent->UpdateProperty("UseTransfer2D");
    this->UpdateProperty("UseTransfer2D");
  }
  this->PushToLookupTable();
}

void vtkSMRaystageVolumeRepresentationProxy::ObserveLookupTable()
{
  vtkSMProxy* lut = SwitchingLookupTable(this);
  if (lut == this->ObservedLookupTable)
  {
    return;
  }
  if (this->ObservedLookupTable)
  {
    this->ObservedLookupTable->RemoveObserver(this->LookupTableObserver);
  }
  this->ObservedLookupTable = lut;
  this->LookupTableObserver = lut
    ? lut->AddObserver(vtkCommand::PropertyModifiedEvent, this,
        &vtkSMRaystageVolumeRepresentationProxy::LookupTablePropertyModified)
    : 0;
}

void vtkSMRaystageVolumeRepresentationProxy::LookupTablePropertyModified(
  vtkObject*, unsigned long, void* name)
{
  // Another display (or the colour map editor, or a script) turned the colour
  // map's switch; changes this proxy makes itself arrive while Synchronizing.
  if (!Is(static_cast<const char*>(name), "Use2DTransferFunction") || this->Synchronizing ||
    !this->GetParentProxy() || this->GetSessionProxyManager()->GetInLoadXMLState())
  {
    return;
  }
  FlagScope scope(this->Synchronizing);
  this->FollowLookupTable();
}

void vtkSMRaystageVolumeRepresentationProxy::FollowLookupTable()
{
  vtkSMProxy* parent = this->GetParentProxy();
  vtkSMProperty* use2D = parent ? parent->GetProperty("UseTransfer2D") : nullptr;
  vtkSMProxy* lut = this->ObservedLookupTable;
  if (!use2D || !lut)
  {
    return;
  }
  const int wanted = vtkSMPropertyHelper(lut, "Use2DTransferFunction").GetAsInt() != 0 ? 1 : 0;
  if (vtkSMPropertyHelper(use2D).GetAsInt() != wanted)
  {
    vtkSMPropertyHelper(use2D).Set(wanted);
    parent->UpdateProperty("UseTransfer2D");
  }
  // The link does not copy it here while it is copying another property (the
  // LookupTable of JoinLookupTable), and what it copies arrives while
  // Synchronizing: copy it and follow it by hand.
  if (CopyIfDifferent(use2D, this->GetProperty("UseTransfer2D")))
  {
    this->UpdateProperty("UseTransfer2D");
  }
  this->UseTransfer2DChanged();
}

void vtkSMRaystageVolumeRepresentationProxy::PushToLookupTable()
{
  vtkSMProxy* lut = this->ObservedLookupTable;
  if (!lut || !this->GetProperty("UseTransfer2D") ||
    this->GetSessionProxyManager()->GetInLoadXMLState())
  {
    return;
  }
  // Every other display of this colour map follows it (LookupTablePropertyModified).
  const int use2D = vtkSMPropertyHelper(this, "UseTransfer2D").GetAsInt() != 0 ? 1 : 0;
  if (vtkSMPropertyHelper(lut, "Use2DTransferFunction").GetAsInt() != use2D)
  {
    vtkSMPropertyHelper(lut, "Use2DTransferFunction").Set(use2D);
    lut->UpdateVTKObjects();
  }
}

void vtkSMRaystageVolumeRepresentationProxy::JoinLookupTable()
{
  vtkSMProxy* lut = this->ObservedLookupTable;
  if (!lut || !this->GetProperty("UseTransfer2D") ||
    this->GetSessionProxyManager()->GetInLoadXMLState())
  {
    return;
  }
  const bool display2D = vtkSMPropertyHelper(this, "UseTransfer2D").GetAsInt() != 0;
  const bool map2D = vtkSMPropertyHelper(lut, "Use2DTransferFunction").GetAsInt() != 0;
  if (display2D && !map2D)
  {
    this->PushToLookupTable();
  }
  else if (map2D && !display2D)
  {
    this->FollowLookupTable();
  }
}

void vtkSMRaystageVolumeRepresentationProxy::UseTransfer2DChanged()
{
  const bool use2D = vtkSMPropertyHelper(this, "UseTransfer2D").GetAsInt() != 0;
  vtkSMPropertyHelper mode(this, "ClassificationMode");
  const int current = mode.GetAsInt();
  int wanted = current;
  if (use2D != ReadsTransferFunction2D(current))
  {
    wanted = ClassificationFor2D(use2D);
  }
  if (wanted != current)
  {
    mode.Set(wanted);
    this->UpdateProperty("ClassificationMode");
  }
}

bool vtkSMRaystageVolumeRepresentationProxy::CopyIfDifferent(vtkSMProperty* from, vtkSMProperty* to)
{
  if (!from || !to)
  {
    return false;
  }
  auto* fromStrings = vtkSMStringVectorProperty::SafeDownCast(from);
  auto* toStrings = vtkSMStringVectorProperty::SafeDownCast(to);
  if (fromStrings || toStrings)
  {
    // A string list (OpacityArrayName: association and name) is compared as strings.
    if (fromStrings && toStrings && fromStrings->GetElements() == toStrings->GetElements())
    {
      return false;
    }
  }
  else if (vtkSMPropertyHelper(from).GetDoubleArray() == vtkSMPropertyHelper(to).GetDoubleArray())
  {
    return false;
  }
  // Both are the same kind of vector property (one XML definition, or two
  // double lists): Copy keeps the type (the helper cannot set ints from doubles).
  to->Copy(from);
  return true;
}

void vtkSMRaystageVolumeRepresentationProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
