#include "vtkSMRaystageVolumeRepresentationProxy.h"

#include "vtkObjectFactory.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageModules.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"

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

vtkSMRaystageVolumeRepresentationProxy::~vtkSMRaystageVolumeRepresentationProxy() = default;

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
  const std::vector<double> source = vtkSMPropertyHelper(from).GetDoubleArray();
  if (source == vtkSMPropertyHelper(to).GetDoubleArray())
  {
    return false;
  }
  vtkSMPropertyHelper(to).Set(source.data(), static_cast<unsigned int>(source.size()));
  return true;
}

void vtkSMRaystageVolumeRepresentationProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
