#include "pqRaystageInspector.h"

#include "StageView.h"
#include "vtkPVRaystageStageInformation.h"
#include "vtkRaystageMapper.h"
#include "vtkRaystageStageFiles.h"
#include "vtkRaystageVolumeRepresentation.h"
#include "vtkSMRaystageVolumeRepresentationProxy.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqObjectBuilder.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqView.h"

#include "vtkCommand.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLogger.h"
#include "vtkOutputWindow.h"
#include "vtkPVSession.h"
#include "vtkPointData.h"
#include "vtkSMProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMViewLayoutProxy.h"
#include "vtkSMViewProxy.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QPointer>
#include <QPushButton>
#include <QRegularExpression>
#include <QStringList>
#include <QSyntaxHighlighter>
#include <QTabWidget>
#include <QTextCharFormat>
#include <QVBoxLayout>

#include <algorithm>

#include <vector>

namespace
{
constexpr int StageCount = vtkRaystageMapper::NUMBER_OF_STAGES;
constexpr int ThumbnailSize = 96;
constexpr int EnlargedSize = 288;

/// One captured stage image: float RGBA, row 0 at the bottom.
struct StageImage
{
  std::string Name;
  int Width = 0;
  int Height = 0;
  std::vector<float> RGBA;
  /// The captured size: larger than Width x Height when a reduced image was gathered.
  int FullWidth = 0;
  int FullHeight = 0;
};

/// Bold, tinted lines where the composer put a module in or resumed the skeleton.
class ModuleBoundaryHighlighter : public QSyntaxHighlighter
{
public:
  explicit ModuleBoundaryHighlighter(QTextDocument* document)
    : QSyntaxHighlighter(document)
  {
    this->Boundary.setFontWeight(QFont::Bold);
    this->Boundary.setForeground(QColor(20, 90, 200));
    this->Boundary.setBackground(QColor(225, 235, 250));
  }

protected:
  void highlightBlock(const QString& text) override
  {
    if (text.startsWith("//RAYSTAGE::"))
    {
      this->setFormat(0, text.size(), this->Boundary);
    }
  }

private:
  QTextCharFormat Boundary;
};

/// The Raystage sub-proxy of a display whose Representation is Raystage, else nullptr.
vtkSMProxy* RaystageSubProxy(pqDataRepresentation* display)
{
  vtkSMProxy* proxy = display ? display->getProxy() : nullptr;
  if (!proxy || !proxy->GetProperty("Representation") ||
    QString(vtkSMPropertyHelper(proxy, "Representation").GetAsString()) != "Raystage")
  {
    return nullptr;
  }
  // The Raystage sub-proxy owns the properties the display exposes from it.
  vtkSMProperty* owned = proxy->GetProperty("FragmentShaderSource");
  return owned ? owned->GetParent() : nullptr;
}

/// The mapper of a Raystage display in a builtin session (the client-side object), else nullptr.
vtkRaystageMapper* LocalMapper(pqDataRepresentation* display)
{
  vtkSMProxy* sub = RaystageSubProxy(display);
  if (!sub || (display->getServer() && display->getServer()->isRemote()))
  {
    return nullptr;
  }
  auto* local = vtkRaystageVolumeRepresentation::SafeDownCast(sub->GetClientSideObject());
  return local ? local->GetRaystageMapper() : nullptr;
}

/**
 * Pulls an information property of the Raystage sub-proxy from the representation
 * that renders (the server's in client/server, where a plain
 * UpdatePropertyInformation would read the client's, which never renders).
 */
void PullRenderedInformation(vtkSMProxy* sub, const char* name)
{
  if (auto* raystage = vtkSMRaystageVolumeRepresentationProxy::SafeDownCast(sub))
  {
    raystage->UpdateRenderedPropertyInformation(name);
  }
  else if (sub->GetProperty(name))
  {
    sub->UpdatePropertyInformation(sub->GetProperty(name));
  }
}

/// Whether the display's session is a client connected to a remote server.
bool IsRemote(pqDataRepresentation* display)
{
  return display && display->getServer() && display->getServer()->isRemote();
}

/**
 * Copies a stage image (point array "RGBA", 4 floats per pixel) into `target`;
 * false (and `target` empty but named) when there is none or it is malformed.
 */
bool CopyStageImage(vtkImageData* image, const char* name, StageImage& target)
{
  target = StageImage();
  target.Name = name ? name : "";
  vtkFloatArray* rgba =
    image ? vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("RGBA")) : nullptr;
  int dims[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dims);
  }
  if (!rgba || rgba->GetNumberOfComponents() != 4 ||
    rgba->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    return false;
  }
  target.Width = target.FullWidth = dims[0];
  target.Height = target.FullHeight = dims[1];
  target.RGBA.assign(rgba->GetPointer(0), rgba->GetPointer(0) + 4 * rgba->GetNumberOfTuples());
  return true;
}

/// Client/server: a gathered stage (maybe reduced) with its captured size.
bool CopyGatheredStage(vtkPVRaystageStageInformation* gathered, int stage, StageImage& target)
{
  const bool copied =
    CopyStageImage(gathered->GetStageImage(stage), gathered->GetStageName(stage), target);
  int full[2];
  gathered->GetStageFullSize(stage, full);
  target.FullWidth = copied ? std::max(full[0], target.Width) : 0;
  target.FullHeight = copied ? std::max(full[1], target.Height) : 0;
  return copied;
}

/// The stage as an 8-bit image of the channel (row 0 at the top).
QImage ToQImage(const StageImage& stage, raystage::StageChannel channel)
{
  if (stage.Width <= 0 || stage.Height <= 0)
  {
    return QImage();
  }
  const raystage::StageChannel resolved = raystage::ResolveChannel(stage.Name, channel);
  const size_t pixels = static_cast<size_t>(stage.Width) * stage.Height;
  const raystage::ChannelRange range =
    raystage::DisplayRange(stage.RGBA.data(), pixels, resolved);
  QImage image(stage.Width, stage.Height, QImage::Format_RGBA8888);
  raystage::StageToDisplay(
    stage.RGBA.data(), stage.Width, stage.Height, resolved, range, image.bits());
  return image;
}

/**
 * A new view of `type` showing the source's first output, in cell `location`
 * of `layout` (any free cell with a location < 0), or nullptr.
 */
pqView* ShowInNewView(
  pqPipelineSource* source, const char* type, vtkSMViewLayoutProxy* layout, int location)
{
  pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
  pqView* view = builder->createView(type, source->getServer());
  if (!view)
  {
    return nullptr;
  }
  if (layout && !(location >= 0 && layout->AssignView(location, view->getViewProxy())))
  {
    layout->AssignViewToAnyCell(view->getViewProxy(), 0);
  }
  builder->createDataRepresentation(source->getOutputPort(0), view);
  return view;
}

/// The ramp as a bar 256 x 12.
QImage RampImage()
{
  QImage ramp(256, 12, QImage::Format_RGB888);
  for (int x = 0; x < 256; ++x)
  {
    unsigned char rgb[3];
    raystage::PseudoColour(x / 255.0, rgb);
    for (int y = 0; y < 12; ++y)
    {
      ramp.setPixelColor(x, y, QColor(rgb[0], rgb[1], rgb[2]));
    }
  }
  return ramp;
}
} // namespace

struct pqRaystageInspector::pqInternals
{
  QPointer<pqDataRepresentation> Display;
  QPointer<pqView> View;
  vtkWeakPointer<vtkRaystageMapper> ObservedMapper;
  unsigned long ErrorObserver = 0;
  bool Rendering = false; // a render of the inspector's own: no auto refresh
  bool Available = false;         // the display is a Raystage one
  bool AvailabilityKnown = false; // Available is up to date for this display
  int ShownCapture = -1;
  int Selected = vtkRaystageMapper::STAGE_FINAL_COLOUR;
  StageImage Stages[StageCount];
  /// Client/server: the stages of the last capture as gathered from the server (rank 0).
  vtkSmartPointer<vtkPVRaystageStageInformation> Gathered;
  QString LastCompileError;
  /// Trace pixel: the Raystage Ray Trace source and the views that show it.
  struct TraceOutput
  {
    QPointer<pqPipelineSource> Source;
    QPointer<pqView> Table; // its SpreadSheet view
    QPointer<pqView> Chart; // and its Line Chart view
  } Traced;

  QLabel* Status = nullptr;
  QPushButton* Capture = nullptr;
  QCheckBox* AutoRefresh = nullptr;
  QComboBox* Channel = nullptr;
  QLabel* Thumbnails[StageCount] = {};
  QLabel* Enlarged = nullptr;
  QLabel* EnlargedName = nullptr;
  QLabel* Legend = nullptr;
  QLabel* LegendRange = nullptr;
  QLabel* Readout = nullptr;
  QPushButton* Trace = nullptr;
  QPushButton* Export = nullptr;
  QLabel* TraceStatus = nullptr;
  QLineEdit* ExportFolder = nullptr;
  QLineEdit* PanelImagePath = nullptr;
  QPlainTextEdit* ShaderSource = nullptr;
  QPlainTextEdit* CompileLog = nullptr;
};

pqRaystageInspector::pqRaystageInspector(QWidget* parent)
  : Superclass("Raystage Inspector", parent)
  , Internals(new pqInternals())
{
  this->toggleViewAction()->setObjectName("actionRaystageInspector");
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
  QWidget* panel = new QWidget(this);
  panel->setObjectName("Panel");
  QVBoxLayout* layout = new QVBoxLayout(panel);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(this->buildControls());
  QTabWidget* tabs = new QTabWidget(panel);
  tabs->setObjectName("Tabs");
  tabs->addTab(this->buildImagesTab(), "Images");
  tabs->addTab(this->buildShaderTab(), "Shader");
  layout->addWidget(tabs, 1);
  this->Internals->Status = new QLabel(panel);
  this->Internals->Status->setObjectName("Status");
  this->Internals->Status->setWordWrap(true);
  layout->addWidget(this->Internals->Status);
  this->setWidget(panel);
}

QWidget* pqRaystageInspector::buildControls()
{
  pqInternals& d = *this->Internals;
  QWidget* controls = new QWidget(this);
  controls->setObjectName("Controls");
  QGridLayout* grid = new QGridLayout(controls);
  grid->setContentsMargins(0, 0, 0, 0);
  d.Capture = new QPushButton("Capture", controls);
  d.Capture->setObjectName("Capture");
  d.AutoRefresh = new QCheckBox("Auto refresh", controls);
  d.AutoRefresh->setObjectName("AutoRefresh");
  d.AutoRefresh->setChecked(true);
  d.Channel = new QComboBox(controls);
  d.Channel->setObjectName("Channel");
  d.Channel->addItems({ "Auto", "RGB", "R", "G", "B", "A", "Depth" });
  d.Trace = new QPushButton("Trace pixel", controls);
  d.Trace->setObjectName("TracePixel");
  d.Trace->setCheckable(true);
  d.Trace->setToolTip("Click a pixel of the enlarged image to trace its ray");
  d.ExportFolder = new QLineEdit(controls);
  d.ExportFolder->setObjectName("ExportFolder");
  d.ExportFolder->setPlaceholderText("export folder");
  QPushButton* browse = new QPushButton("...", controls);
  browse->setObjectName("BrowseExportFolder");
  QPushButton* exportButton = new QPushButton("Export", controls);
  exportButton->setObjectName("Export");
  d.Export = exportButton;
  grid->addWidget(d.Capture, 0, 0);
  grid->addWidget(d.AutoRefresh, 0, 1);
  grid->addWidget(new QLabel("Channel", controls), 0, 2);
  grid->addWidget(d.Channel, 0, 3);
  grid->addWidget(d.Trace, 0, 4);
  grid->addWidget(d.ExportFolder, 1, 0, 1, 3);
  grid->addWidget(browse, 1, 3);
  grid->addWidget(exportButton, 1, 4);
  d.PanelImagePath = new QLineEdit(controls);
  d.PanelImagePath->setObjectName("PanelImagePath");
  d.PanelImagePath->setPlaceholderText("panel picture (.png)");
  QPushButton* savePanel = new QPushButton("Save panel", controls);
  savePanel->setObjectName("SavePanelImage");
  savePanel->setToolTip("Save a picture of this panel (for a bug report)");
  grid->addWidget(d.PanelImagePath, 2, 0, 1, 4);
  grid->addWidget(savePanel, 2, 4);
  QObject::connect(savePanel, &QPushButton::clicked, this, &pqRaystageInspector::savePanelImage);
  QObject::connect(d.Capture, &QPushButton::clicked, this, &pqRaystageInspector::capture);
  QObject::connect(d.Channel, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
    &pqRaystageInspector::updateImages);
  QObject::connect(browse, &QPushButton::clicked, this, &pqRaystageInspector::browseExportFolder);
  QObject::connect(exportButton, &QPushButton::clicked, this, &pqRaystageInspector::exportStages);
  return controls;
}

QWidget* pqRaystageInspector::buildImagesTab()
{
  pqInternals& d = *this->Internals;
  QWidget* tab = new QWidget(this);
  tab->setObjectName("ImagesTab");
  QVBoxLayout* layout = new QVBoxLayout(tab);
  QGridLayout* grid = new QGridLayout();
  for (int stage = 0; stage < StageCount; ++stage)
  {
    QLabel* thumbnail = new QLabel(tab);
    thumbnail->setObjectName(QString("Stage_") + vtkRaystageMapper::GetStageName(stage));
    thumbnail->setFixedSize(ThumbnailSize, ThumbnailSize);
    thumbnail->setAlignment(Qt::AlignCenter);
    thumbnail->setFrameShape(QFrame::Box);
    thumbnail->setToolTip(vtkRaystageMapper::GetStageName(stage));
    thumbnail->installEventFilter(this);
    thumbnail->setMouseTracking(true);
    d.Thumbnails[stage] = thumbnail;
    QLabel* caption = new QLabel(QString(vtkRaystageMapper::GetStageName(stage)).replace('_', ' '), tab);
    caption->setAlignment(Qt::AlignCenter);
    grid->addWidget(thumbnail, 2 * (stage / 3), stage % 3, Qt::AlignCenter);
    grid->addWidget(caption, 2 * (stage / 3) + 1, stage % 3, Qt::AlignCenter);
  }
  layout->addLayout(grid);
  d.EnlargedName = new QLabel(tab);
  d.EnlargedName->setObjectName("EnlargedName");
  layout->addWidget(d.EnlargedName);
  d.Enlarged = new QLabel(tab);
  d.Enlarged->setObjectName("Enlarged");
  d.Enlarged->setFixedSize(EnlargedSize, EnlargedSize);
  d.Enlarged->setAlignment(Qt::AlignCenter);
  d.Enlarged->setFrameShape(QFrame::Box);
  d.Enlarged->setMouseTracking(true);
  d.Enlarged->installEventFilter(this);
  layout->addWidget(d.Enlarged, 0, Qt::AlignHCenter);
  d.Legend = new QLabel(tab);
  d.Legend->setObjectName("Legend");
  d.Legend->setPixmap(QPixmap::fromImage(RampImage()));
  d.LegendRange = new QLabel(tab);
  d.LegendRange->setObjectName("LegendRange");
  layout->addWidget(d.Legend, 0, Qt::AlignHCenter);
  layout->addWidget(d.LegendRange, 0, Qt::AlignHCenter);
  d.Readout = new QLabel("Move over an image for its float RGBA.", tab);
  d.Readout->setObjectName("Readout");
  layout->addWidget(d.Readout);
  d.TraceStatus = new QLabel(tab);
  d.TraceStatus->setObjectName("TraceStatus");
  d.TraceStatus->setWordWrap(true);
  layout->addWidget(d.TraceStatus);
  layout->addStretch(1);
  return tab;
}

QWidget* pqRaystageInspector::buildShaderTab()
{
  pqInternals& d = *this->Internals;
  QWidget* tab = new QWidget(this);
  tab->setObjectName("ShaderTab");
  QVBoxLayout* layout = new QVBoxLayout(tab);
  layout->addWidget(new QLabel("Assembled fragment shader (module boundaries highlighted)", tab));
  d.ShaderSource = new QPlainTextEdit(tab);
  d.ShaderSource->setObjectName("ShaderSource");
  d.ShaderSource->setReadOnly(true);
  d.ShaderSource->setLineWrapMode(QPlainTextEdit::NoWrap);
  d.ShaderSource->setFont(QFont("Monospace", 8));
  new ModuleBoundaryHighlighter(d.ShaderSource->document());
  layout->addWidget(d.ShaderSource, 3);
  layout->addWidget(new QLabel("Last compile error", tab));
  d.CompileLog = new QPlainTextEdit(tab);
  d.CompileLog->setObjectName("CompileLog");
  d.CompileLog->setReadOnly(true);
  d.CompileLog->setPlainText("(none)");
  layout->addWidget(d.CompileLog, 1);
  return tab;
}

void pqRaystageInspector::setRepresentation(pqDataRepresentation* display)
{
  this->disconnectDisplay();
  this->Internals->Display = display;
  this->Internals->View = display ? display->getView() : nullptr;
  this->Internals->ShownCapture = -1;
  this->connectDisplay();
  this->Internals->AvailabilityKnown = false;
  this->updateAvailability();
}

void pqRaystageInspector::updateAvailability()
{
  pqInternals& d = *this->Internals;
  const bool raystage = RaystageSubProxy(d.Display) != nullptr;
  if (d.AvailabilityKnown && raystage == d.Available)
  {
    return;
  }
  d.AvailabilityKnown = true;
  d.Available = raystage;
  this->observeMapper(raystage ? LocalMapper(d.Display) : nullptr);
  d.Capture->setEnabled(raystage);
  d.Trace->setEnabled(raystage);
  d.Export->setEnabled(raystage);
  if (!raystage)
  {
    this->setStatus("The active display is not a Raystage display.");
  }
  else if (d.Display->getServer() && d.Display->getServer()->isRemote())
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
  this->observeMapper(nullptr);
}

void pqRaystageInspector::observeMapper(vtkRaystageMapper* mapper)
{
  pqInternals& d = *this->Internals;
  if (d.ObservedMapper && d.ErrorObserver)
  {
    d.ObservedMapper->RemoveObserver(d.ErrorObserver);
  }
  d.ObservedMapper = mapper;
  d.ErrorObserver = mapper
    ? mapper->AddObserver(vtkCommand::ErrorEvent, this, &pqRaystageInspector::onMapperError)
    : 0;
}

void pqRaystageInspector::onMapperError(vtkObject*, unsigned long, void* data)
{
  const char* message = static_cast<const char*>(data);
  // Observing ErrorEvent keeps the message from the output window: pass it on.
  vtkOutputWindowDisplayErrorText(message ? message : "");
  if (message && QString(message).contains("compile"))
  {
    this->Internals->LastCompileError = message;
  }
}

void pqRaystageInspector::onEndRender()
{
  pqInternals& d = *this->Internals;
  this->updateAvailability(); // the display may have become Raystage, or stopped being
  if (d.Rendering || !this->isVisible() || !d.AutoRefresh->isChecked() ||
    !RaystageSubProxy(d.Display))
  {
    return;
  }
  // After the view's own render: capture in a render of our own, later.
  QMetaObject::invokeMethod(this, "capture", Qt::QueuedConnection);
}

void pqRaystageInspector::capture()
{
  pqInternals& d = *this->Internals;
  vtkSMProxy* sub = RaystageSubProxy(d.Display);
  if (!sub || !d.View || d.Rendering)
  {
    this->setStatus(sub ? "No view to render." : "The active display is not a Raystage display.");
    return;
  }
  vtkRaystageMapper* mapper = LocalMapper(d.Display);
  if (mapper)
  {
    mapper->CaptureStages();
  }
  else if (sub->GetProperty("CaptureStages"))
  {
    sub->InvokeCommand("CaptureStages"); // on the server
  }
  QElapsedTimer timer;
  timer.start();
  d.Rendering = true;
  d.View->forceRender();
  d.Rendering = false;
  const double renderMilliseconds = timer.nsecsElapsed() * 1e-6;
  this->updateShaderTab();
  if (this->readStages())
  {
    this->updateImages();
  }
  vtkLogF(INFO, "Raystage Inspector: capture %d shown in %.1f ms (its render %.1f ms).",
    d.ShownCapture, timer.nsecsElapsed() * 1e-6, renderMilliseconds);
}

bool pqRaystageInspector::readStages()
{
  pqInternals& d = *this->Internals;
  if (IsRemote(d.Display))
  {
    return this->gatherStages();
  }
  vtkRaystageMapper* mapper = LocalMapper(d.Display);
  if (!mapper)
  {
    return false;
  }
  int read = 0;
  for (int stage = 0; stage < StageCount; ++stage)
  {
    read += CopyStageImage(mapper->GetStageImage(stage), vtkRaystageMapper::GetStageName(stage),
              d.Stages[stage])
      ? 1
      : 0;
  }
  d.ShownCapture = mapper->GetStageCaptureCount();
  this->setStatus(QString("Capture %1: %2 of %3 stage images.")
                    .arg(d.ShownCapture)
                    .arg(read)
                    .arg(StageCount));
  return read > 0;
}

bool pqRaystageInspector::gatherStages()
{
  // Capture and Auto refresh: only what the thumbnails and the enlarged image
  // show (issue 24); full floats when a stage is enlarged, read out, traced or
  // exported (gatherFullStages).
  auto request = vtkSmartPointer<vtkPVRaystageStageInformation>::New();
  request->SetAllStageRequests(ThumbnailSize - 2);
  request->SetStageRequest(this->Internals->Selected, EnlargedSize - 2);
  if (qgetenv("RAYSTAGE_INSPECTOR_GATHER") == "full")
  {
    request->SetAllStageRequests(vtkPVRaystageStageInformation::FullFloats); // as before, to measure
  }
  return this->gatherRequest(request, true);
}

bool pqRaystageInspector::gatherFullStages(int stage)
{
  auto request = vtkSmartPointer<vtkPVRaystageStageInformation>::New();
  request->SetAllStageRequests(stage < 0 ? vtkPVRaystageStageInformation::FullFloats
                                         : vtkPVRaystageStageInformation::NotSent);
  request->SetStageRequest(stage, vtkPVRaystageStageInformation::FullFloats);
  if (!this->gatherRequest(request, false))
  {
    return false;
  }
  if (stage < 0)
  {
    this->Internals->Gathered = request; // what Export writes
  }
  return true;
}

bool pqRaystageInspector::ensureFullStage(int stage)
{
  const StageImage& image = this->Internals->Stages[stage];
  return !IsRemote(this->Internals->Display) || image.Width == image.FullWidth ||
    this->gatherFullStages(stage);
}

bool pqRaystageInspector::gatherRequest(vtkPVRaystageStageInformation* gathered, bool status)
{
  pqInternals& d = *this->Internals;
  vtkSMProxy* sub = RaystageSubProxy(d.Display);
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
  for (int stage = 0; stage < StageCount; ++stage)
  {
    if (gathered->GetStageRequest(stage) != vtkPVRaystageStageInformation::NotSent)
    {
      read += CopyGatheredStage(gathered, stage, d.Stages[stage]) ? 1 : 0;
    }
  }
  d.ShownCapture = gathered->GetCaptureCount();
  const int ranks = d.Display->getServer()->getNumberOfPartitions();
  bool reduced = false;
  for (int stage = 0; stage < StageCount; ++stage)
  {
    reduced = reduced || gathered->GetStageRequest(stage) > 0;
  }
  const QString transfer = QString("Gathered %1 bytes (%2 bytes of float RGBA%3) in %4 ms.")
                             .arg(gathered->GetStreamBytes())
                             .arg(gathered->GetPixelBytes())
                             .arg(reduced ? ", reduced to what the panel shows" : ", full floats")
                             .arg(milliseconds, 0, 'f', 1);
  if (status)
  {
    this->setStatus(QString("Capture %1: %2 of %3 stage images, gathered from the server "
                            "(rank 0 of %4).")
                      .arg(d.ShownCapture)
                      .arg(read)
                      .arg(StageCount)
                      .arg(ranks));
    d.Status->setToolTip(transfer);
  }
  vtkLogF(INFO, "Raystage Inspector: capture %d, %d of %d stages (%s). %s", d.ShownCapture, read,
    StageCount, status ? "display" : "full", transfer.toUtf8().constData());
  return read > 0;
}

void pqRaystageInspector::updateImages()
{
  pqInternals& d = *this->Internals;
  raystage::StageChannel channel = raystage::StageChannel::Auto;
  raystage::StageChannelFromName(d.Channel->currentText().toStdString(), channel);
  for (int stage = 0; stage < StageCount; ++stage)
  {
    const QImage image = ToQImage(d.Stages[stage], channel);
    d.Thumbnails[stage]->setPixmap(image.isNull()
        ? QPixmap()
        : QPixmap::fromImage(image.scaled(ThumbnailSize - 2, ThumbnailSize - 2,
            Qt::KeepAspectRatio, Qt::FastTransformation)));
  }
  this->selectStage(d.Selected);
}

void pqRaystageInspector::selectStage(int stage)
{
  pqInternals& d = *this->Internals;
  d.Selected = stage;
  raystage::StageChannel channel = raystage::StageChannel::Auto;
  raystage::StageChannelFromName(d.Channel->currentText().toStdString(), channel);
  const QImage image = ToQImage(d.Stages[stage], channel);
  d.Enlarged->setPixmap(image.isNull()
      ? QPixmap()
      : QPixmap::fromImage(image.scaled(
          EnlargedSize - 2, EnlargedSize - 2, Qt::KeepAspectRatio, Qt::FastTransformation)));
  d.EnlargedName->setText(
    QString("Enlarged: %1 (%2 x %3)")
      .arg(QString(vtkRaystageMapper::GetStageName(stage)).replace('_', ' '))
      .arg(d.Stages[stage].FullWidth)
      .arg(d.Stages[stage].FullHeight));
  this->updateLegend(stage);
}

void pqRaystageInspector::updateLegend(int stage)
{
  pqInternals& d = *this->Internals;
  const StageImage& image = d.Stages[stage];
  raystage::StageChannel channel = raystage::StageChannel::Auto;
  raystage::StageChannelFromName(d.Channel->currentText().toStdString(), channel);
  const raystage::StageChannel resolved = raystage::ResolveChannel(image.Name, channel);
  const raystage::ChannelRange range = raystage::DisplayRange(
    image.RGBA.data(), static_cast<size_t>(image.Width) * image.Height, resolved);
  const bool ramp = resolved != raystage::StageChannel::RGB;
  d.Legend->setVisible(ramp);
  d.LegendRange->setText(!ramp ? QString("RGB clamped to [0, 1]; unwritten pixels grey")
      : range.Valid ? QString("%1  ...  %2").arg(range.Min, 0, 'g', 5).arg(range.Max, 0, 'g', 5)
                    : QString("no finite values"));
}

void pqRaystageInspector::updateShaderTab()
{
  pqInternals& d = *this->Internals;
  vtkSMProxy* sub = RaystageSubProxy(d.Display);
  if (sub && sub->GetProperty("FragmentShaderSource"))
  {
    PullRenderedInformation(sub, "FragmentShaderSource");
    const QString source = vtkSMPropertyHelper(sub, "FragmentShaderSource").GetAsString();
    if (source != d.ShaderSource->toPlainText())
    {
      d.ShaderSource->setPlainText(source);
    }
  }
  d.CompileLog->setPlainText(d.LastCompileError.isEmpty() ? "(none)" : d.LastCompileError);
}

bool pqRaystageInspector::eventFilter(QObject* object, QEvent* event)
{
  pqInternals& d = *this->Internals;
  for (int stage = 0; stage < StageCount; ++stage)
  {
    if (object == d.Thumbnails[stage] && event->type() == QEvent::MouseButtonPress)
    {
      this->ensureFullStage(stage);
      this->selectStage(stage);
      return true;
    }
  }
  if (object == d.Enlarged && event->type() == QEvent::MouseMove)
  {
    this->showReadout(static_cast<QMouseEvent*>(event)->pos());
  }
  int x = 0, y = 0;
  if (object == d.Enlarged && event->type() == QEvent::MouseButtonPress && d.Trace->isChecked() &&
    this->enlargedPixel(static_cast<QMouseEvent*>(event)->pos(), x, y))
  {
    this->tracePixel(x, y);
    return true;
  }
  return this->Superclass::eventFilter(object, event);
}

bool pqRaystageInspector::enlargedPixel(const QPoint& point, int& x, int& y) const
{
  const pqInternals& d = *this->Internals;
  const StageImage& image = d.Stages[d.Selected];
  const QPixmap pixmap = d.Enlarged->pixmap(Qt::ReturnByValue);
  if (pixmap.isNull() || image.Width <= 0)
  {
    return false;
  }
  // The pixmap is centred in the label.
  const QPoint corner((d.Enlarged->width() - pixmap.width()) / 2,
    (d.Enlarged->height() - pixmap.height()) / 2);
  const QPoint p = point - corner;
  if (p.x() < 0 || p.y() < 0 || p.x() >= pixmap.width() || p.y() >= pixmap.height())
  {
    return false;
  }
  // In the captured (full) image, also while a reduced one is shown.
  x = p.x() * image.FullWidth / pixmap.width();
  y = image.FullHeight - 1 - p.y() * image.FullHeight / pixmap.height(); // row 0 at the bottom
  return true;
}

void pqRaystageInspector::showReadout(const QPoint& point)
{
  pqInternals& d = *this->Internals;
  int x = 0, y = 0;
  if (!this->enlargedPixel(point, x, y) || !this->ensureFullStage(d.Selected))
  {
    return;
  }
  const StageImage& image = d.Stages[d.Selected];
  const size_t column = static_cast<size_t>(x) * image.Width / image.FullWidth;
  const size_t row = static_cast<size_t>(y) * image.Height / image.FullHeight;
  const float* p = image.RGBA.data() + 4 * (row * image.Width + column);
  d.Readout->setText(QString("%1 (%2, %3): R %4  G %5  B %6  A %7")
                       .arg(QString::fromStdString(image.Name))
                       .arg(x)
                       .arg(y)
                       .arg(p[0], 0, 'g', 6)
                       .arg(p[1], 0, 'g', 6)
                       .arg(p[2], 0, 'g', 6)
                       .arg(p[3], 0, 'g', 6));
}

void pqRaystageInspector::tracePixel(int x, int y)
{
  pqInternals& d = *this->Internals;
  vtkSMProxy* sub = RaystageSubProxy(d.Display);
  if (!sub || !d.View)
  {
    return;
  }
  // A new value requests a trace at the next render (see the TracePixel property).
  vtkSMPropertyHelper(sub, "TracePixel").Set(0, -1);
  vtkSMPropertyHelper(sub, "TracePixel").Set(1, -1);
  sub->UpdateVTKObjects();
  vtkSMPropertyHelper(sub, "TracePixel").Set(0, x);
  vtkSMPropertyHelper(sub, "TracePixel").Set(1, y);
  sub->UpdateVTKObjects();
  d.Rendering = true;
  d.View->forceRender();
  d.Rendering = false;
  PullRenderedInformation(sub, "LastRayTrace");
  this->copyTraceIntoSource(vtkSMPropertyHelper(sub, "LastRayTrace").GetAsString());
}

void pqRaystageInspector::copyTraceIntoSource(const QString& text)
{
  pqInternals& d = *this->Internals;
  if (!d.Traced.Source)
  {
    // A new source becomes the active one: keep the traced display's source active, so
    // the inspector stays on it.
    pqActiveObjects& active = pqActiveObjects::instance();
    pqPipelineSource* traced = active.activeSource();
    pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
    d.Traced.Source = builder->createSource("sources", "RaystageRayTrace", d.Display->getServer());
    active.setActiveSource(traced);
  }
  if (!d.Traced.Source)
  {
    this->setStatus("Could not create the Raystage Ray Trace source.");
    return;
  }
  vtkSMProxy* source = d.Traced.Source->getProxy();
  vtkSMPropertyHelper(source, "TraceText").Set(text.toUtf8().constData());
  source->UpdateVTKObjects();
  d.Traced.Source->updatePipeline();
  d.Traced.Source->setModifiedState(pqProxy::UNMODIFIED);
  const int samples = std::max(0, static_cast<int>(text.count('\n')) - 1 -
      static_cast<int>(text.count("\n# ")));
  this->showTraceViews();
  d.TraceStatus->setText(QString("Traced: %1 samples in \"%2\", shown in %3.")
                           .arg(samples)
                           .arg(d.Traced.Source->getSMName())
                           .arg(this->traceViewNames()));
}

void pqRaystageInspector::showTraceViews()
{
  pqInternals& d = *this->Internals;
  if (!d.Traced.Source || !d.View)
  {
    return;
  }
  if (!d.Traced.Table || !d.Traced.Chart)
  {
    // Making views changes the active view: keep the traced display's, so the
    // inspector stays on it.
    pqActiveObjects& active = pqActiveObjects::instance();
    QPointer<pqView> traced = d.View;
    QPointer<pqPipelineSource> source = active.activeSource();
    this->createTraceViews();
    active.setActiveView(traced);
    active.setActiveSource(source);
  }
  for (pqView* view : { d.Traced.Table.data(), d.Traced.Chart.data() })
  {
    if (view)
    {
      view->render();
    }
  }
}

void pqRaystageInspector::createTraceViews()
{
  pqInternals& d = *this->Internals;
  vtkSMViewProxy* renderView = d.View->getViewProxy();
  vtkSMViewLayoutProxy* layout = vtkSMViewLayoutProxy::FindLayout(renderView);
  int table = -1;
  if (layout && !d.Traced.Table && !d.Traced.Chart)
  {
    // Beside the render view: its cell split, the table above the chart on the right.
    const int left = layout->SplitHorizontal(layout->GetViewLocation(renderView), 0.55);
    table = left >= 0 ? layout->SplitVertical(left + 1, 0.5) : -1;
  }
  if (!d.Traced.Table)
  {
    d.Traced.Table = ShowInNewView(d.Traced.Source, "SpreadSheetView", layout, table);
  }
  if (!d.Traced.Chart)
  {
    d.Traced.Chart = ShowInNewView(d.Traced.Source, "XYChartView", layout, table < 0 ? -1 : table + 1);
    pqDataRepresentation* chart =
      d.Traced.Chart ? d.Traced.Source->getRepresentation(d.Traced.Chart) : nullptr;
    if (chart)
    {
      // Along the ray (T: entry 0, exit 1): the value, its opacity and what has accumulated.
      vtkSMProxy* proxy = chart->getProxy();
      vtkSMPropertyHelper(proxy, "UseIndexForXAxis").Set(0);
      vtkSMPropertyHelper(proxy, "XArrayName").Set("T");
      vtkSMPropertyHelper visibility(proxy, "SeriesVisibility");
      visibility.SetNumberOfElements(0);
      for (const char* series : { "Scalar", "ClassifiedA", "AccumulatedA" })
      {
        visibility.SetStatus(series, 1);
      }
      proxy->UpdateVTKObjects();
    }
  }
}

QString pqRaystageInspector::traceViewNames() const
{
  const pqInternals& d = *this->Internals;
  QStringList names;
  for (pqView* view : { d.Traced.Table.data(), d.Traced.Chart.data() })
  {
    // Named when it shows the trace and has a place in a layout (is on screen).
    pqDataRepresentation* shown = view ? d.Traced.Source->getRepresentation(view) : nullptr;
    if (shown && shown->isVisible() && vtkSMViewLayoutProxy::FindLayout(view->getViewProxy()))
    {
      names << QString("\"%1\"").arg(view->getSMName());
    }
  }
  return names.isEmpty() ? QString("no view") : names.join(" and ");
}

void pqRaystageInspector::exportStages()
{
  pqInternals& d = *this->Internals;
  vtkSMProxy* sub = RaystageSubProxy(d.Display);
  const QString folder = d.ExportFolder->text().trimmed();
  if (!sub || folder.isEmpty() || !d.View)
  {
    this->setStatus(sub ? "Choose an export folder first." : "No Raystage display to export.");
    return;
  }
  const bool remote = IsRemote(d.Display);
  d.Gathered = nullptr;
  this->capture();
  if (remote)
  {
    this->gatherFullStages(-1); // every stage's full floats, into d.Gathered
  }
  vtkRaystageMapper* mapper = LocalMapper(d.Display);
  std::string error;
  bool written = false;
  if (remote && d.Gathered)
  {
    // Client/server: the images gathered from the server, written on this client.
    std::vector<vtkImageData*> stages;
    for (int stage = 0; stage < StageCount; ++stage)
    {
      stages.push_back(d.Gathered->GetStageImage(stage));
    }
    written = raystage_toolkit::WriteStageImages(stages, folder.toStdString(), error);
  }
  else if (!remote)
  {
    written = raystage_toolkit::WriteStages(mapper, folder.toStdString(), error);
  }
  else
  {
    error = "no stage images were gathered from the server";
  }
  if (!written)
  {
    this->setStatus(QString("Export failed: %1").arg(QString::fromStdString(error)));
    return;
  }
  const int files = QDir(folder).entryList({ "*.exr", "*.png" }, QDir::Files).size();
  this->setStatus(QString("Exported: %1 files in %2%3.")
                    .arg(files)
                    .arg(QDir(folder).dirName())
                    .arg(remote ? " (on this client, gathered from the server)" : ""));
  this->Internals->Status->setToolTip(QDir(folder).absolutePath());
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
