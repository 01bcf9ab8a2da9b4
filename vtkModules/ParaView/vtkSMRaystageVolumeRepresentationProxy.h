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
 *   The switch belongs to the colour map: the editor's checkbox sets the
 *   lookup table's `Use2DTransferFunction` and only the active display's
 *   UseTransfer2D, so with one colour map shown by several displays (in one
 *   view or several) the others came apart. Every image display has this
 *   sub-proxy (whichever representation it shows), so each one keeps its
 *   display's UseTransfer2D equal to its lookup table's
 *   Use2DTransferFunction: a change of either is copied to the other, and
 *   through the lookup table to every display that shares it (Raystage and
 *   Volume alike). A display that is coloured by a colour map whose switch is
 *   on turns 2D; one whose UseTransfer2D is on turns the colour map's on.
 * - `RaystageIsosurfaceValues` (the Raystage panel's "Isosurfaces", no command
 *   of its own) is the display's `IsosurfaceValues` (hidden for Raystage
 *   together with the rest of ParaView's "Volume Rendering" group): a change
 *   of either is copied to the other, and the mapper reads IsosurfaceValues.
 *
 * - `ScalarOpacityUnitDistance`, `UseCropping`, `CroppingOrigin`,
 *   `CroppingScale` and the separate opacity array (`UseSeparateOpacityArray`,
 *   `OpacityArrayName`, `OpacityComponent`) are read by Raystage as by Volume;
 *   ParaView shows them in groups visible for Volume only, so the Raystage
 *   group exposes this sub-proxy's own copies
 *   (`RaystageScalarOpacityUnitDistance`, `RaystageUseSeparateOpacityArray`,
 *   ...). An edit of a copy is written back to the volume representation's
 *   property.
 *
 * Changes are pushed to the server at once, so the values agree in scripts,
 * the GUI and state files alike.
 *
 * Two more duties, for the panel and scripts:
 *
 * - After each render of a view that shows this representation as Raystage,
 *   the information properties (`FrameStatistics`, `FragmentShaderSource`) are
 *   pulled from the representation that rendered (the server's in
 *   client/server), so they always describe the last frame; any other one
 *   (LastRayTrace after a TracePixel) through UpdateRenderedPropertyInformation.
 * - Switching a display that is coloured by Solid Color to Raystage colours it
 *   by its first point array (as ParaView does for Volume), since Raystage
 *   needs scalars; without any array the server's representation says so.
 */
#ifndef vtkSMRaystageVolumeRepresentationProxy_h
#define vtkSMRaystageVolumeRepresentationProxy_h

#include "RaystageParaViewModule.h" // for export macro
#include "vtkSMRepresentationProxy.h"
#include "vtkWeakPointer.h" // for vtkWeakPointer

class RAYSTAGEPARAVIEW_EXPORT vtkSMRaystageVolumeRepresentationProxy
  : public vtkSMRepresentationProxy
{
public:
  static vtkSMRaystageVolumeRepresentationProxy* New();
  vtkTypeMacro(vtkSMRaystageVolumeRepresentationProxy, vtkSMRepresentationProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Also starts listening to the view's renders (see RefreshRenderInformation).
  void ViewUpdated(vtkSMProxy* view) override;

  /**
   * Pulls FrameStatistics and FragmentShaderSource from the rendering
   * representation when this is the display's active, visible
   * representation. Called after each render of the view.
   */
  void RefreshRenderInformation();

  /**
   * Pulls the information property `name` (LastRayTrace, FragmentShaderSource,
   * ...) from the representation that renders: the server's root rank in
   * client/server, where a plain UpdatePropertyInformation reads the client's
   * representation, which never renders (the same object in a builtin session).
   */
  void UpdateRenderedPropertyInformation(const char* name);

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
  /// A copy the Raystage group shows changed: write it to the display's property.
  void TiedPropertyChanged(const char* name);

  /// Also starts listening to the display's Representation.
  void CreateVTKObjects() override;
  /// The display's Representation became Raystage while it is coloured by Solid Color.
  void ParentPropertyModified(vtkObject* caller, unsigned long event, void* name);
  /// Colours the display by its first point array (any array if none), as stock Volume does.
  void ColorByFirstArray();
  /// Whether the display shows this sub-proxy (Representation Raystage, visible).
  bool IsShown();

  /// Observes the display's current lookup table (its Use2DTransferFunction).
  void ObserveLookupTable();
  /// The observed lookup table's Use2DTransferFunction changed: the display follows it.
  void LookupTablePropertyModified(vtkObject* caller, unsigned long event, void* name);
  /// Sets the display's UseTransfer2D to the lookup table's switch (and the mode with it).
  void FollowLookupTable();
  /// Sets the lookup table's Use2DTransferFunction to the display's UseTransfer2D.
  void PushToLookupTable();
  /// A new lookup table: a switch that is on in either turns on the other.
  void JoinLookupTable();

  bool Synchronizing = false;
  vtkWeakPointer<vtkSMProxy> ObservedView;
  unsigned long ViewObserver = 0;
  vtkWeakPointer<vtkSMProxy> ObservedParent;
  unsigned long ParentObserver = 0;
  vtkWeakPointer<vtkSMProxy> ObservedLookupTable;
  unsigned long LookupTableObserver = 0;

private:
  vtkSMRaystageVolumeRepresentationProxy(const vtkSMRaystageVolumeRepresentationProxy&) = delete;
  void operator=(const vtkSMRaystageVolumeRepresentationProxy&) = delete;
};

#endif
