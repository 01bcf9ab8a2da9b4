/**
 * @class   vtkSMRaystageVolumeRepresentationProxy
 * @brief   Client-side proxy of the "Raystage" representation: keeps the
 *          properties that Raystage shares with ParaView's volume
 *          representation as one setting each.
 *
 * The Raystage sub-proxy of an image display shares the volume
 * representation's properties one way (volume -> Raystage, a vtkSMProxyLink).
 * Two of them have a Raystage face that the panel shows for Raystage, so this
 * proxy ties them together both ways:
 *
 * - `UseTransfer2D` (the colour map editor's "Use 2D transfer function", shown
 *   for every representation) and `ClassificationMode` TransferFunction2D are
 *   one switch: turning UseTransfer2D on selects TransferFunction2D, turning
 *   it off leaves TransferFunction2D for TransferFunction1D, and choosing a
 *   ClassificationMode sets UseTransfer2D to (mode == TransferFunction2D).
 * - `RaystageIsosurfaceValues` (the Raystage panel's "Isosurfaces", no command
 *   of its own) is the display's `IsosurfaceValues` (hidden for Raystage
 *   together with the rest of ParaView's "Volume Rendering" group): a change
 *   of either is copied to the other, and the mapper reads IsosurfaceValues.
 *
 * Changes are pushed to the server at once, so the values agree in scripts,
 * the GUI and state files alike.
 */
#ifndef vtkSMRaystageVolumeRepresentationProxy_h
#define vtkSMRaystageVolumeRepresentationProxy_h

#include "RaystageParaViewModule.h" // for export macro
#include "vtkSMRepresentationProxy.h"

class RAYSTAGEPARAVIEW_EXPORT vtkSMRaystageVolumeRepresentationProxy
  : public vtkSMRepresentationProxy
{
public:
  static vtkSMRaystageVolumeRepresentationProxy* New();
  vtkTypeMacro(vtkSMRaystageVolumeRepresentationProxy, vtkSMRepresentationProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkSMRaystageVolumeRepresentationProxy();
  ~vtkSMRaystageVolumeRepresentationProxy() override;

  /// Called for every property change: propagates the tied ones.
  void SetPropertyModifiedFlag(const char* name, int flag) override;

  /// ClassificationMode changed: UseTransfer2D = (mode == TransferFunction2D).
  void ClassificationModeChanged();
  /// UseTransfer2D changed (from the volume representation): follow it.
  void UseTransfer2DChanged();
  /// Copies the isosurface values from one property to another if they differ.
  static bool CopyIfDifferent(vtkSMProperty* from, vtkSMProperty* to);

  bool Synchronizing = false;

private:
  vtkSMRaystageVolumeRepresentationProxy(const vtkSMRaystageVolumeRepresentationProxy&) = delete;
  void operator=(const vtkSMRaystageVolumeRepresentationProxy&) = delete;
};

#endif
