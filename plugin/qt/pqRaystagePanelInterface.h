/**
 * @class   pqRaystagePanelInterface
 * @brief   The Raystage plugin's hook into ParaView's property panel.
 *
 * ParaView calls createDefaultWidgetDecorators() for every property widget it
 * builds. For the properties of an image display that the Raystage
 * representation does not read (the surface representation's styling,
 * texture, material and backface settings, which ParaView shows for every
 * representation but Volume), it adds a pqRaystageHiddenPropertyDecorator,
 * which hides the widget while the display's Representation is Raystage.
 * Raystage's own settings, and the shared ones it reads (the unit distance,
 * cropping, Ambient / Diffuse / Specular / Specular Power), are in the
 * Raystage group of xml/RaystageRepresentation.xml.
 */
#ifndef pqRaystagePanelInterface_h
#define pqRaystagePanelInterface_h

#include "pqPropertyWidgetInterface.h"

#include <QObject>

class pqRaystagePanelInterface
  : public QObject
  , public pqPropertyWidgetInterface
{
  Q_OBJECT
  Q_INTERFACES(pqPropertyWidgetInterface)

public:
  explicit pqRaystagePanelInterface(QObject* parent = nullptr);
  ~pqRaystagePanelInterface() override;

  /// Adds the hiding decorator to the widgets of properties Raystage ignores.
  void createDefaultWidgetDecorators(pqPropertyWidget* widget) override;

  /// Whether a display property (by its name on the display) is one Raystage ignores.
  static bool IsIgnoredByRaystage(const char* name);

private:
  Q_DISABLE_COPY(pqRaystagePanelInterface)
};

#endif
