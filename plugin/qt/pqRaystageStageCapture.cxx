#include "pqRaystageStageCapture.h"

#include "pqRaystageDisplayUtilities.h"

#include "vtkPVRaystageStageInformation.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageStageFiles.h"

#include "pqDataRepresentation.h"
#include "pqServer.h"

#include "vtkLogger.h"
#include "vtkPVSession.h"
#include "vtkSMProxy.h"

#include <QByteArray>
#include <QElapsedTimer>

pqRaystageStageCapture::pqRaystageStageCapture()
  : Stages(vtkRaystageMapper::NUMBER_OF_STAGES)
{
}

pqRaystageStageCapture::~pqRaystageStageCapture() = default;

int pqRaystageStageCapture::stageCount()
{
  return vtkRaystageMapper::NUMBER_OF_STAGES;
}

bool pqRaystageStageCapture::request(pqDataRepresentation* display)
{
  vtkSMProxy* sub = pqRaystageDisplayUtilities::raystageSubProxy(display);
  if (!sub)
  {
    return false;
  }
  if (vtkRaystageMapper* mapper = pqRaystageDisplayUtilities::localMapper(display))
  {
    mapper->CaptureStages();
  }
  else if (sub->GetProperty("CaptureStages"))
  {
    sub->InvokeCommand("CaptureStages"); // on the server
  }
  return true;
}

bool pqRaystageStageCapture::read(pqDataRepresentation* display, QString& status, QString& transfer)
{
  status.clear();
  transfer.clear();
  return pqRaystageDisplayUtilities::isRemote(display)
    ? this->gather(display, status, transfer)
    : this->readLocal(display, status);
}

bool pqRaystageStageCapture::readLocal(pqDataRepresentation* display, QString& status)
{
  vtkRaystageMapper* mapper = pqRaystageDisplayUtilities::localMapper(display);
  if (!mapper)
  {
    return false;
  }
  int read = 0;
  for (int stage = 0; stage < stageCount(); ++stage)
  {
    read += this->Stages[stage].copy(
              mapper->GetStageImage(stage), vtkRaystageMapper::GetStageName(stage))
      ? 1
      : 0;
  }
  this->ShownCapture = mapper->GetStageCaptureCount();
  status = QString("Capture %1: %2 of %3 stage images.")
             .arg(this->ShownCapture)
             .arg(read)
             .arg(stageCount());
  return read > 0;
}

bool pqRaystageStageCapture::gather(
  pqDataRepresentation* display, QString& status, QString& transfer)
{
  // Capture and Auto refresh: only what the thumbnails and the enlarged image show
  // (issue 24); full floats when a stage is enlarged, read out, traced or exported
  // (ensureFull).
  auto request = vtkSmartPointer<vtkPVRaystageStageInformation>::New();
  request->SetAllStageRequests(this->ThumbnailSide);
  request->SetStageRequest(this->SelectedStage, this->SelectedSide);
  if (qgetenv("RAYSTAGE_INSPECTOR_GATHER") == "full")
  {
    request->SetAllStageRequests(vtkPVRaystageStageInformation::FullFloats); // as before, to measure
  }
  return this->gatherRequest(display, request, true, status, transfer);
}

bool pqRaystageStageCapture::ensureFull(pqDataRepresentation* display, int stage)
{
  if (!pqRaystageDisplayUtilities::isRemote(display) ||
    (stage >= 0 && !this->Stages[stage].isReduced()))
  {
    return true;
  }
  auto request = vtkSmartPointer<vtkPVRaystageStageInformation>::New();
  request->SetAllStageRequests(stage < 0 ? vtkPVRaystageStageInformation::FullFloats
                                         : vtkPVRaystageStageInformation::NotSent);
  request->SetStageRequest(stage, vtkPVRaystageStageInformation::FullFloats);
  QString status, transfer;
  if (!this->gatherRequest(display, request, false, status, transfer))
  {
    return false;
  }
  if (stage < 0)
  {
    this->Gathered = request; // what write writes
  }
  return true;
}

bool pqRaystageStageCapture::gatherRequest(pqDataRepresentation* display,
  vtkPVRaystageStageInformation* gathered, bool shown, QString& status, QString& transfer)
{
  vtkSMProxy* sub = pqRaystageDisplayUtilities::raystageSubProxy(display);
  if (!sub)
  {
    return false;
  }
  // Rank 0 of the server (RootOnly): the images of the frame this client shows.
  QElapsedTimer timer;
  timer.start();
  sub->GatherInformation(gathered, vtkPVSession::RENDER_SERVER);
  const double milliseconds = timer.nsecsElapsed() * 1e-6;
  int read = 0;
  bool reduced = false;
  for (int stage = 0; stage < stageCount(); ++stage)
  {
    if (gathered->GetStageRequest(stage) != vtkPVRaystageStageInformation::NotSent)
    {
      read += this->Stages[stage].copyGathered(gathered, stage) ? 1 : 0;
    }
    reduced = reduced || gathered->GetStageRequest(stage) > 0;
  }
  this->ShownCapture = gathered->GetCaptureCount();
  status = QString("Capture %1: %2 of %3 stage images, gathered from the server "
                   "(rank 0 of %4).")
             .arg(this->ShownCapture)
             .arg(read)
             .arg(stageCount())
             .arg(display->getServer()->getNumberOfPartitions());
  transfer = QString("Gathered %1 bytes (%2 bytes of float RGBA%3) in %4 ms.")
               .arg(gathered->GetStreamBytes())
               .arg(gathered->GetPixelBytes())
               .arg(reduced ? ", reduced to what the panel shows" : ", full floats")
               .arg(milliseconds, 0, 'f', 1);
  vtkLogF(INFO, "Raystage Inspector: capture %d, %d of %d stages (%s). %s", this->ShownCapture,
    read, stageCount(), shown ? "display" : "full", transfer.toUtf8().constData());
  return read > 0;
}

bool pqRaystageStageCapture::write(
  pqDataRepresentation* display, const std::string& folder, std::string& error) const
{
  const bool remote = pqRaystageDisplayUtilities::isRemote(display);
  if (remote && this->Gathered)
  {
    // Client/server: the images gathered from the server, written on this client.
    std::vector<vtkImageData*> stages;
    for (int stage = 0; stage < stageCount(); ++stage)
    {
      stages.push_back(this->Gathered->GetStageImage(stage));
    }
    return raystage_toolkit::WriteStageImages(stages, folder, error);
  }
  if (!remote)
  {
    return raystage_toolkit::WriteStages(
      pqRaystageDisplayUtilities::localMapper(display), folder, error);
  }
  error = "no stage images were gathered from the server";
  return false;
}

void pqRaystageStageCapture::setShownSizes(int thumbnailSide, int selected, int selectedSide)
{
  this->ThumbnailSide = thumbnailSide;
  this->SelectedStage = selected;
  this->SelectedSide = selectedSide;
}

void pqRaystageStageCapture::forgetGathered()
{
  this->Gathered = nullptr;
}
