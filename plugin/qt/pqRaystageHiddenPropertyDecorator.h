/**
 * @class   pqRaystageHiddenPropertyDecorator
 * @brief   Hides a display property's widget while the display is shown as
 *          Raystage (a property Raystage does not read).
 *
 * Added by pqRaystagePanelInterface; listens to the display's Representation
 * (checked and unchecked changes) and asks the panel to re-evaluate
 * visibility when it changes.
 */
#ifndef pqRaystageHiddenPropertyDecorator_h
#define pqRaystageHiddenPropertyDecorator_h

#include "pqPropertyWidgetDecorator.h"
#include "vtkWeakPointer.h" // for vtkWeakPointer

class vtkSMProperty;

class pqRaystageHiddenPropertyDecorator : public pqPropertyWidgetDecorator
{
  Q_OBJECT
  typedef pqPropertyWidgetDecorator Superclass;

public:
  explicit pqRaystageHiddenPropertyDecorator(pqPropertyWidget* parent);
  ~pqRaystageHiddenPropertyDecorator() override;

  /// False while the display's Representation (unchecked value) is Raystage.
  bool canShowWidget(bool show_advanced) const override;

private:
  Q_DISABLE_COPY(pqRaystageHiddenPropertyDecorator)

  void RepresentationChanged();

  vtkWeakPointer<vtkSMProperty> Representation; // the display's
  unsigned long Observers[2] = { 0, 0 };
};

#endif
