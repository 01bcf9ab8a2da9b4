#include "pqRaystageInspector.h"

#include "pqRaystageDisplayUtilities.h"
#include "pqRaystageRayTracer.h"
#include "pqRaystageShaderView.h"
#include "pqRaystageStageCapture.h"
#include "pqRaystageStageGrid.h"
#include "pqRaystageStageView.h"

#include "vtkRaystageMapper.h"

#include "pqActiveObjects.h"
#include "pqDataRepresentation.h"
#include "pqView.h"

#include "vtkLogger.h"
#include "vtkSMProxy.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QGridLayout>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPointer>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QTabWidget>
#include <QVBoxLayout>

#include <utility>

namespace
{
/**
 * A widget of type T made with `args` (its parent last, as Qt's constructors
 * take it), with the object name the GUI tests find it by.
 */
template <typename T, typename... Args>
T* NewNamed(const QString& name, Args&&... args)
{
  T* widget = new T(std::forward<Args>(args)...);
  widget->setObjectName(name);
  return widget;
}
} // namespace

struct pqRaystageInspector::pqInternals
{
  QPointer<pqDataRepresentation> Display;
  QPointer<pqView> View;
  bool Rendering = false;         // a render of the inspector's own: no auto refresh
  bool Available = false;         // the display is a Raystage one
  bool AvailabilityKnown = false; // Available is up to date for this display
  int Selected = vtkRaystageMapper::STAGE_FINAL_COLOUR;
  pqRaystageStageCapture Stages;
  pqRaystageRayTracer* Tracer = nullptr;

  QLabel* Status = nullptr;
  QPushButton* Capture = nullptr;
  QCheckBox* AutoRefresh = nullptr;
  QComboBox* Channel = nullptr;
  QPushButton* Trace = nullptr;
  QPushButton* Export = nullptr;
  QLineEdit* ExportFolder = nullptr;
  QLineEdit* PanelImagePath = nullptr;
  QScrollArea* Images = nullptr;
  pqRaystageStageGrid* Thumbnails = nullptr;
  pqRaystageStageView* StageView = nullptr;
  QLabel* TraceStatus = nullptr;
  pqRaystageShaderView* ShaderView = nullptr;
};

pqRaystageInspector::pqRaystageInspector(QWidget* parent)
  : Superclass("Raystage Inspector", parent)
  , Internals(new pqInternals())
{
  this->toggleViewAction()->setObjectName("actionRaystageInspector");
  this->Internals->Tracer = new pqRaystageRayTracer(this);
  this->buildPanel();
  this->hide();
  pqActiveObjects& active = pqActiveObjects::instance();
  QObject::connect(&active, QOverload<pqDataRepresentation*>::of(
                              &pqActiveObjects::representationChanged),
    this, &pqRaystageInspector::setRepresentation);
  this->setRepresentation(active.activeRepresentation());
}

pqRaystageInspector::~pqRaystageInspector()
{
  this->disconnectDisplay();
}

void pqRaystageInspector::buildPanel()
{
  QWidget* panel = NewNamed<QWidget>("Panel", this);
  QVBoxLayout* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(this->buildControls());
  QTabWidget* tabs = NewNamed<QTabWidget>("Tabs", panel);
  tabs->addTab(this->buildImagesTab(), "Images");
  this->Internals->ShaderView = NewNamed<pqRaystageShaderView>("ShaderTab", this);
  tabs->addTab(this->Internals->ShaderView, "Shader");
  layout->addWidget(tabs, 1);
  this->Internals->Status = NewNamed<QLabel>("Status", panel);
  this->Internals->Status->setWordWrap(true);
  layout->addWidget(this->Internals->Status);
  this->setWidget(panel);
}

QWidget* pqRaystageInspector::buildControls()
{
  pqInternals& d = *this->Internals;
  QWidget* controls = NewNamed<QWidget>("Controls", this);
  QGridLayout* grid = new QGridLayout(controls);
  grid->setContentsMargins(0, 0, 0, 0);
  d.Capture = NewNamed<QPushButton>("Capture", "Capture", controls);
  d.AutoRefresh = NewNamed<QCheckBox>("AutoRefresh", "Auto refresh", controls);
  d.AutoRefresh->setChecked(true);
  d.Channel = NewNamed<QComboBox>("Channel", controls);
  d.Channel->addItems({ "Auto", "RGB", "R", "G", "B", "A", "Depth" });
  d.Trace = NewNamed<QPushButton>("TracePixel", "Trace pixel", controls);
  d.Trace->setCheckable(true);
  d.Trace->setToolTip("Click a pixel of the enlarged image to trace its ray");
  d.ExportFolder = NewNamed<QLineEdit>("ExportFolder", controls);
  d.ExportFolder->setPlaceholderText("export folder");
  QPushButton* browse = NewNamed<QPushButton>("BrowseExportFolder", "...", controls);
  d.Export = NewNamed<QPushButton>("Export", "Export", controls);
  d.PanelImagePath = NewNamed<QLineEdit>("PanelImagePath", controls);
  d.PanelImagePath->setPlaceholderText("panel picture (.png)");
  QPushButton* savePanel = NewNamed<QPushButton>("SavePanelImage", "Save panel", controls);
  savePanel->setToolTip("Save a picture of this panel (for a bug report)");
  grid->addWidget(d.Capture, 0, 0);
  grid->addWidget(d.AutoRefresh, 0, 1);
  grid->addWidget(new QLabel("Channel", controls), 0, 2);
  grid->addWidget(d.Channel, 0, 3);
  grid->addWidget(d.Trace, 0, 4);
  grid->addWidget(d.ExportFolder, 1, 0, 1, 3);
  grid->addWidget(browse, 1, 3);
  grid->addWidget(d.Export, 1, 4);
  grid->addWidget(d.PanelImagePath, 2, 0, 1, 4);
  grid->addWidget(savePanel, 2, 4);
  QObject::connect(savePanel, &QPushButton::clicked, this, &pqRaystageInspector::savePanelImage);
  QObject::connect(d.Capture, &QPushButton::clicked, this, &pqRaystageInspector::capture);
  QObject::connect(d.Channel, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
    &pqRaystageInspector::updateImages);
  QObject::connect(browse, &QPushButton::clicked, this, &pqRaystageInspector::browseExportFolder);
  QObject::connect(d.Export, &QPushButton::clicked, this, &pqRaystageInspector::exportStages);
  return controls;
}

QWidget* pqRaystageInspector::buildImagesTab()
{
  pqInternals& d = *this->Internals;
  // The images scroll where the dock is shorter than they are (issue 24): the dock asks
  // for little height, so opening it, capturing, enlarging or tracing never makes
  // ParaView's main window taller; the enlarged image takes the height there is.
  d.Images = NewNamed<QScrollArea>("ImagesTab", this);
  d.Images->setWidgetResizable(true);
  d.Images->setFrameShape(QFrame::NoFrame);
  QWidget* images = NewNamed<QWidget>("Images", d.Images);
  QVBoxLayout* layout = new QVBoxLayout(images);
  d.Thumbnails = NewNamed<pqRaystageStageGrid>("Thumbnails", images);
  layout->addWidget(d.Thumbnails);
  d.StageView = NewNamed<pqRaystageStageView>("StageView", images);
  layout->addWidget(d.StageView, 1);
  d.TraceStatus = NewNamed<QLabel>("TraceStatus", images);
  d.TraceStatus->setWordWrap(true);
  // Room for two lines from the start: a trace does not move the images.
  d.TraceStatus->setMinimumHeight(2 * d.TraceStatus->fontMetrics().lineSpacing());
  d.TraceStatus->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  layout->addWidget(d.TraceStatus);
  d.Images->setWidget(images);
  // As wide as the images with the vertical scroll bar shown: it never hides a column.
  d.Images->setMinimumWidth(images->minimumSizeHint().width() +
    d.Images->verticalScrollBar()->sizeHint().width());
  QObject::connect(d.Thumbnails, &pqRaystageStageGrid::stageSelected, this,
    [this](int stage)
    {
      this->Internals->Stages.ensureFull(this->Internals->Display, stage); // enlarged: full floats
      this->selectStage(stage);
      this->scrollToShow(this->Internals->StageView);
    });
  QObject::connect(
    d.StageView, &pqRaystageStageView::pixelClicked, this, &pqRaystageInspector::tracePixel);
  QObject::connect(d.StageView, &pqRaystageStageView::fullImageNeeded, this,
    &pqRaystageInspector::showFullStage);
  return d.Images;
}

void pqRaystageInspector::setRepresentation(pqDataRepresentation* display)
{
  this->disconnectDisplay();
  this->Internals->Display = display;
  this->Internals->View = display ? display->getView() : nullptr;
  this->connectDisplay();
  this->Internals->AvailabilityKnown = false;
  this->updateAvailability();
}

void pqRaystageInspector::updateAvailability()
{
  pqInternals& d = *this->Internals;
  const bool raystage = pqRaystageDisplayUtilities::raystageSubProxy(d.Display) != nullptr;
  if (d.AvailabilityKnown && raystage == d.Available)
  {
    return;
  }
  d.AvailabilityKnown = true;
  d.Available = raystage;
  d.ShaderView->observeMapper(
    raystage ? pqRaystageDisplayUtilities::localMapper(d.Display) : nullptr);
  d.Capture->setEnabled(raystage);
  d.Trace->setEnabled(raystage);
  d.Export->setEnabled(raystage);
  if (!raystage)
  {
    this->setStatus("The active display is not a Raystage display.");
  }
  else if (pqRaystageDisplayUtilities::isRemote(d.Display))
  {
    this->setStatus("Client/server: Capture gathers the stage images from the server (rank 0) "
                    "to this client; Export writes them into a folder on this client.");
  }
  else
  {
    this->setStatus("Raystage display: Capture, or render with Auto refresh on.");
  }
}

void pqRaystageInspector::connectDisplay()
{
  pqInternals& d = *this->Internals;
  if (d.View)
  {
    QObject::connect(d.View, &pqView::endRender, this, &pqRaystageInspector::onEndRender);
  }
}

void pqRaystageInspector::disconnectDisplay()
{
  pqInternals& d = *this->Internals;
  if (d.View)
  {
    QObject::disconnect(d.View, &pqView::endRender, this, &pqRaystageInspector::onEndRender);
  }
  d.ShaderView->observeMapper(nullptr);
}

void pqRaystageInspector::onEndRender()
{
  pqInternals& d = *this->Internals;
  this->updateAvailability(); // the display may have become Raystage, or stopped being
  if (d.Rendering || !this->isVisible() || !d.AutoRefresh->isChecked() ||
    !pqRaystageDisplayUtilities::raystageSubProxy(d.Display))
  {
    return;
  }
  // After the view's own render: capture in a render of our own, later.
  QMetaObject::invokeMethod(this, "capture", Qt::QueuedConnection);
}

void pqRaystageInspector::renderView()
{
  pqInternals& d = *this->Internals;
  d.Rendering = true;
  d.View->forceRender();
  d.Rendering = false;
}

void pqRaystageInspector::capture()
{
  pqInternals& d = *this->Internals;
  vtkSMProxy* sub = pqRaystageDisplayUtilities::raystageSubProxy(d.Display);
  if (!sub || !d.View || d.Rendering)
  {
    this->setStatus(sub ? "No view to render." : "The active display is not a Raystage display.");
    return;
  }
  pqRaystageStageCapture::request(d.Display);
  QElapsedTimer timer;
  timer.start();
  this->renderView();
  const double renderMilliseconds = timer.nsecsElapsed() * 1e-6;
  d.ShaderView->refresh(sub);
  // Client/server: the stages as large as they are shown (issue 24).
  d.Stages.setShownSizes(
    pqRaystageStageGrid::ThumbnailSize - 2, d.Selected, d.StageView->enlargedSide());
  QString status, transfer;
  const bool read = d.Stages.read(d.Display, status, transfer);
  if (!status.isEmpty())
  {
    this->setStatus(status);
  }
  if (!transfer.isEmpty())
  {
    d.Status->setToolTip(transfer);
  }
  if (read)
  {
    this->updateImages();
  }
  vtkLogF(INFO, "Raystage Inspector: capture %d shown in %.1f ms (its render %.1f ms).",
    d.Stages.captureCount(), timer.nsecsElapsed() * 1e-6, renderMilliseconds);
}

raystage::StageChannel pqRaystageInspector::channel() const
{
  raystage::StageChannel channel = raystage::StageChannel::Auto;
  raystage::StageChannelFromName(this->Internals->Channel->currentText().toStdString(), channel);
  return channel;
}

void pqRaystageInspector::updateImages()
{
  pqInternals& d = *this->Internals;
  d.Thumbnails->setImages(d.Stages, this->channel());
  this->selectStage(d.Selected);
}

void pqRaystageInspector::selectStage(int stage)
{
  pqInternals& d = *this->Internals;
  d.Selected = stage;
  d.StageView->setStage(stage, &d.Stages.stage(stage), this->channel());
}

void pqRaystageInspector::showFullStage(int stage)
{
  pqInternals& d = *this->Internals;
  if (d.Stages.ensureFull(d.Display, stage) && stage == d.Selected)
  {
    this->selectStage(stage); // the full floats shown
  }
}

void pqRaystageInspector::scrollToShow(QWidget* widget)
{
  this->Internals->Images->ensureWidgetVisible(widget, 0, 0);
}

void pqRaystageInspector::tracePixel(int x, int y)
{
  pqInternals& d = *this->Internals;
  vtkSMProxy* sub = pqRaystageDisplayUtilities::raystageSubProxy(d.Display);
  if (!d.Trace->isChecked() || !sub || !d.View)
  {
    return;
  }
  pqRaystageRayTracer::requestTrace(sub, x, y);
  this->renderView();
  QString message;
  if (d.Tracer->copyTraceIntoSource(d.Display, message))
  {
    d.TraceStatus->setText(message);
    this->scrollToShow(d.TraceStatus);
  }
  else
  {
    this->setStatus(message);
  }
}

void pqRaystageInspector::exportStages()
{
  pqInternals& d = *this->Internals;
  vtkSMProxy* sub = pqRaystageDisplayUtilities::raystageSubProxy(d.Display);
  const QString folder = d.ExportFolder->text().trimmed();
  if (!sub || folder.isEmpty() || !d.View)
  {
    this->setStatus(sub ? "Choose an export folder first." : "No Raystage display to export.");
    return;
  }
  // The images of a capture of the export's own (gathered anew in client/server).
  d.Stages.forgetGathered();
  this->capture();
  d.Stages.ensureFull(d.Display, -1); // client/server: every stage's full floats
  std::string error;
  if (!d.Stages.write(d.Display, folder.toStdString(), error))
  {
    this->setStatus(QString("Export failed: %1").arg(QString::fromStdString(error)));
    return;
  }
  const int files = QDir(folder).entryList({ "*.exr", "*.png" }, QDir::Files).size();
  this->setStatus(QString("Exported: %1 files in %2%3.")
                    .arg(files)
                    .arg(QDir(folder).dirName())
                    .arg(pqRaystageDisplayUtilities::isRemote(d.Display)
                        ? " (on this client, gathered from the server)"
                        : ""));
  d.Status->setToolTip(QDir(folder).absolutePath());
}

void pqRaystageInspector::browseExportFolder()
{
  const QString folder = QFileDialog::getExistingDirectory(
    this, "Export the stage images to", this->Internals->ExportFolder->text());
  if (!folder.isEmpty())
  {
    this->Internals->ExportFolder->setText(folder);
  }
}

void pqRaystageInspector::savePanelImage()
{
  QString path = this->Internals->PanelImagePath->text().trimmed();
  if (path.isEmpty())
  {
    path = QFileDialog::getSaveFileName(this, "Save a picture of the panel", QString(), "PNG (*.png)");
  }
  if (path.isEmpty())
  {
    return;
  }
  // RGB without alpha: what image comparisons (vtkTesting) expect of a baseline.
  const bool saved =
    this->grab().toImage().convertToFormat(QImage::Format_RGB888).save(path, "PNG");
  this->setStatus(saved ? QString("Panel saved to %1.").arg(path)
                        : QString("Could not write %1.").arg(path));
}

void pqRaystageInspector::setStatus(const QString& text)
{
  this->Internals->Status->setText(text);
}
