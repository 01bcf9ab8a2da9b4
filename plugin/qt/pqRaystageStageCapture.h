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
   * mapper's (raystage_toolkit::WriteStages) or, in client/server, the images
   * gathered by the last read (raystage_toolkit::WriteStageImages). False, with
   * `error` saying why, when nothing could be written.
   */
  bool write(pqDataRepresentation* display, const std::string& folder, std::string& error) const;

  /// Forgets the gathered images, so that a write uses only those of a later read.
  void forgetGathered();

  /// Stage `stage` (vtkRaystageMapper::StageType) of the last read; empty before any.
  const pqRaystageStageImage& stage(int stage) const { return this->Stages[stage]; }

private:
  bool readLocal(pqDataRepresentation* display, QString& status);
  bool gather(pqDataRepresentation* display, QString& status, QString& transfer);

  std::vector<pqRaystageStageImage> Stages;
  /// Client/server: the stages of the last read as gathered from the server (rank 0).
  vtkSmartPointer<vtkPVRaystageStageInformation> Gathered;
};

#endif
