#include "pqRaystageHiddenPropertyDecorator.h"

#include "pqPropertyWidget.h"

#include "vtkCommand.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <cstring>

pqRaystageHiddenPropertyDecorator::pqRaystageHiddenPropertyDecorator(pqPropertyWidget* parent)
  : Superclass(nullptr, parent)
{
  vtkSMProxy* proxy = parent->proxy();
  this->Representation = proxy ? proxy->GetProperty("Representation") : nullptr;
  if (this->Representation)
  {
    this->Observers[0] = this->Representation->AddObserver(vtkCommand::ModifiedEvent, this,
      &pqRaystageHiddenPropertyDecorator::RepresentationChanged);
    this->Observers[1] =
      this->Representation->AddObserver(vtkCommand::UncheckedPropertyModifiedEvent, this,
        &pqRaystageHiddenPropertyDecorator::RepresentationChanged);
  }
}

pqRaystageHiddenPropertyDecorator::~pqRaystageHiddenPropertyDecorator()
{
  if (this->Representation)
  {
    this->Representation->RemoveObserver(this->Observers[0]);
    this->Representation->RemoveObserver(this->Observers[1]);
  }
}

void pqRaystageHiddenPropertyDecorator::RepresentationChanged()
{
  Q_EMIT this->visibilityChanged();
}

bool pqRaystageHiddenPropertyDecorator::canShowWidget(bool show_advanced) const
{
  Q_UNUSED(show_advanced);
  if (!this->Representation)
  {
    return true;
  }
  vtkSMPropertyHelper helper(this->Representation);
  helper.SetUseUnchecked(true);
  const char* type = helper.GetAsString();
  return !(type && std::strcmp(type, "Raystage") == 0);
}
