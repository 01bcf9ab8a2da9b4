/**
 * @class   pqRaystageInspector
 * @brief   The Raystage Inspector: a dock panel showing every intermediate image
 *          of the last frame of the active Raystage display (issue 12).
 *
 * It follows pqActiveObjects' active representation. When that is a display
 * whose Representation is Raystage, "Capture" (and, with "Auto refresh" on,
 * every render of its view while the dock is visible) asks the display's
 * mapper for CaptureStages (in client/server: the display's CaptureStages
 * command property), renders the view once more and reads the stage images
 * (vtkRaystageMapper::GetStageImage) from the client-side representation: a
 * grid of thumbnails (click one to enlarge it), a channel selector (Auto, RGB,
 * R, G, B, A, Depth) with a pseudo-colour ramp and its legend for scalar
 * channels (raystage::StageToDisplay), and a readout of the float RGBA under
 * the cursor. In a client/server session each capture gathers the images of
 * the server's rank 0 (vtkPVRaystageStageInformation through
 * vtkSMProxy::GatherInformation on the Raystage sub-proxy; only when capturing,
 * never at a normal render) into the same slots, so every view of the panel
 * works on the client; the status says where the images came from, its tool
 * tip how many bytes the gather carried and how long it took.
 *
 * Export captures once and writes <name>.exr (float RGBA) and <name>.png of
 * every stage into the chosen folder (raystage_toolkit::WriteStages); in
 * client/server the folder is on the client and the gathered images are
 * written (raystage_toolkit::WriteStageImages; the display's
 * StageExportDirectory still writes on the server). "Trace pixel": a click in the enlarged
 * image sets the display's TracePixel, renders, and copies its LastRayTrace
 * into a "Raystage Ray Trace" source (vtkRaystageRayTraceTable; created once,
 * then updated), shown in a SpreadSheet view and a Line Chart view (T against
 * Scalar, ClassifiedA, AccumulatedA) beside the render view, made at the
 * first trace (and again if closed). In client/server Capture and Auto
 * refresh gather stages reduced to the thumbnails' size (the enlarged one to
 * its shown size), full floats only for a stage enlarged, read out or traced,
 * and for all on Export (issue 24). The "Shader" tab
 * shows the assembled fragment shader (FragmentShaderSource; the lines
 * "//RAYSTAGE::<Slot>: <file>" and "//RAYSTAGE::ResumeSkeleton" that bound
 * each module highlighted) and the last compile error the mapper reported.
 *
 * The parts: pqRaystageStageCapture (capture, read, gather, write),
 * pqRaystageStageGrid (the thumbnails), pqRaystageStageView (the enlarged stage,
 * its legend and readout), pqRaystageRayTracer (Trace pixel) and
 * pqRaystageShaderView (the Shader tab); this dock follows the active display,
 * holds the controls and the status line and connects the parts.
 *
 * The images (thumbnails, enlarged stage, trace status) scroll where the dock is
 * shorter than they are: the dock asks for little height, so it fits a small
 * screen and never makes ParaView's main window grow (issue 24); the enlarged
 * image takes the room there is.
 *
 * Hidden at start (View menu, "Raystage Inspector"), so ParaView's layout is
 * unchanged until the user opens it.
 */
#ifndef pqRaystageInspector_h
#define pqRaystageInspector_h

#include "StageView.h"

#include <QDockWidget>

#include <memory>

class pqDataRepresentation;

class pqRaystageInspector : public QDockWidget
{
  Q_OBJECT
  typedef QDockWidget Superclass;

public:
  explicit pqRaystageInspector(QWidget* parent = nullptr);
  ~pqRaystageInspector() override;

public Q_SLOTS:
  /// Captures every stage of the active Raystage display and shows them.
  void capture();
  /// Writes every stage as EXR and PNG into the export folder (see the class comment).
  void exportStages();
  /// Saves a picture of the panel as PNG (the path field, else a file dialog).
  void savePanelImage();

private Q_SLOTS:
  void setRepresentation(pqDataRepresentation* display);
  void onEndRender();
  void browseExportFolder();
  void updateImages();
  void selectStage(int stage);
  /// A click in the enlarged image: traces that pixel when Trace pixel is on.
  void tracePixel(int x, int y);
  /// Client/server: gathers a reduced stage's full floats (read out, clicked) and shows them.
  void showFullStage(int stage);

private:
  Q_DISABLE_COPY(pqRaystageInspector)

  void buildPanel();
  QWidget* buildImagesTab();
  QWidget* buildControls();
  void connectDisplay();
  void disconnectDisplay();
  /// Enables the actions and says what the panel can do when the display is (no longer) Raystage.
  void updateAvailability();
  /// Renders the view for the inspector (a render of its own: no auto refresh).
  void renderView();
  /// Where the images scroll: scrolls them so that `widget` shows.
  void scrollToShow(QWidget* widget);
  /// The channel chosen in the Channel box.
  raystage::StageChannel channel() const;
  void setStatus(const QString& text);

  struct pqInternals;
  std::unique_ptr<pqInternals> Internals;
};

#endif
