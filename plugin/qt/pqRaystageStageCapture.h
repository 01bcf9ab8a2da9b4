/**
 * @class   pqRaystageStageCapture
 * @brief   The Raystage Inspector's stage images of the last capture: asking a
 *          Raystage display to capture, reading what it captured and writing it.
 *
 * In a builtin session the images are read from the display's client-side
 * mapper (vtkRaystageMapper::GetStageImage). In client/server they are gathered
 * from the server's rank 0 (vtkPVRaystageStageInformation through
 * vtkSMProxy::GatherInformation on the Raystage sub-proxy), only when read after
 * a capture, never at a normal render. Either way every stage has its slot, so
 * the inspector's views do not depend on where the images came from.
 *
 * A read in client/server gathers only what the inspector shows (issue 24):
 * every stage reduced to the thumbnails' size and the selected one to the size
 * it is shown at (setShownSizes; the captured image's nearest pixels, with its
 * full size carried). ensureFull gathers a stage's full floats when it is
 * enlarged, read out or traced, and every stage's for a write (Export).
 * RAYSTAGE_INSPECTOR_GATHER=full makes every read gather full floats, as before
 * (to measure).
 */
#ifndef pqRaystageStageCapture_h
#define pqRaystageStageCapture_h

#include "pqRaystageStageImage.h"

#include "vtkSmartPointer.h"

#include <QString>

#include <string>
#include <vector>

class pqDataRepresentation;
class vtkPVRaystageStageInformation;

class pqRaystageStageCapture
{
public:
  pqRaystageStageCapture();
  ~pqRaystageStageCapture();

  /// The number of stages (vtkRaystageMapper::NUMBER_OF_STAGES).
  static int stageCount();

  /**
   * Asks a Raystage display to capture every stage at its next render: its
   * mapper's CaptureStages in a builtin session, else the display's CaptureStages
   * command (on the server). False when the display is not a Raystage one.
   */
  static bool request(pqDataRepresentation* display);

  /**
   * After the render that captured: reads the images (the local mapper's, or
   * gathered from the server's rank 0 in client/server) into the stage slots.
   * `status` says how many were read (empty when there was nothing to read
   * from); `transfer` how many bytes a gather carried and how long it took
   * (empty in a builtin session). False when no stage image was read.
   */
  bool read(pqDataRepresentation* display, QString& status, QString& transfer);

  /**
   * Writes every stage as <name>.exr and <name>.png into `folder`: the local
   * mapper's (raystage_toolkit::WriteStages) or, in client/server, the full
   * floats gathered by the last ensureFull(-1) (raystage_toolkit::WriteStageImages). False, with
   * `error` saying why, when nothing could be written.
   */
  bool write(pqDataRepresentation* display, const std::string& folder, std::string& error) const;

  /**
   * Client/server: what a read gathers: every stage reduced to at most
   * `thumbnailSide` pixels along its longer side, stage `selected` to `selectedSide`.
   */
  void setShownSizes(int thumbnailSide, int selected, int selectedSide);

  /**
   * Client/server: gathers the full floats of stage `stage` unless it has them, or
   * of every stage with -1 (kept for write). True when the stage has its full
   * floats (always in a builtin session).
   */
  bool ensureFull(pqDataRepresentation* display, int stage);

  /// The capture count of the last read (0 before any).
  int captureCount() const { return this->ShownCapture; }

  /// Forgets the gathered images, so that a write uses only those of a later read.
  void forgetGathered();

  /// Stage `stage` (vtkRaystageMapper::StageType) of the last read; empty before any.
  const pqRaystageStageImage& stage(int stage) const { return this->Stages[stage]; }

private:
  bool readLocal(pqDataRepresentation* display, QString& status);
  bool gather(pqDataRepresentation* display, QString& status, QString& transfer);
  /// Gathers what `request` asks for into the stages it carries; false when none was read.
  bool gatherRequest(pqDataRepresentation* display, vtkPVRaystageStageInformation* request,
    bool shown, QString& status, QString& transfer);

  std::vector<pqRaystageStageImage> Stages;
  /// Client/server: every stage's full floats as last gathered for a write (Export).
  vtkSmartPointer<vtkPVRaystageStageInformation> Gathered;
  int ShownCapture = 0;
  int ThumbnailSide = 94;
  int SelectedStage = -1;
  int SelectedSide = 286;
};

#endif
