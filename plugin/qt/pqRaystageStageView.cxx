#include "pqRaystageStageView.h"

#include "pqRaystageStageGrid.h"
#include "pqRaystageStageImage.h"

#include "vtkRaystageMapper.h"

#include <QImage>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPixmap>
#include <QVBoxLayout>

#include <algorithm>

namespace
{
/// The least side of the enlarged image; below it the inspector's images scroll.
constexpr int MinimumEnlargedSize = 2 * pqRaystageStageGrid::ThumbnailSize;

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

/**
 * The enlarged image: as large as the widget allows with its aspect ratio (nearest
 * pixel, so the stage's pixels show), centred, in a 1-pixel frame. It takes the space
 * its layout has to give and asks for no more than MinimumEnlargedSize (issue 24:
 * a fixed size made the dock, and so ParaView's main window, taller than the screen).
 */
class EnlargedImage : public QWidget
{
public:
  explicit EnlargedImage(QWidget* parent)
    : QWidget(parent)
  {
    this->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    this->setMouseTracking(true);
  }

  void setImage(const QImage& image)
  {
    this->Image = image;
    this->update();
  }

  bool hasImage() const { return !this->Image.isNull(); }

  /// Where the image is drawn (a square where there is none).
  QRect imageRect() const
  {
    const QSize aspect = this->Image.isNull() ? QSize(1, 1) : this->Image.size();
    const QSize fitted =
      aspect.scaled(this->width() - 2, this->height() - 2, Qt::KeepAspectRatio);
    return QRect(QPoint((this->width() - fitted.width()) / 2,
                   (this->height() - fitted.height()) / 2),
      fitted);
  }

  // Preferred and least size alike: in a scroll area (widgetResizable) a word-wrapped
  // label makes the preferred height of the images the least one.
  QSize sizeHint() const override { return this->minimumSizeHint(); }
  QSize minimumSizeHint() const override
  {
    return QSize(MinimumEnlargedSize, MinimumEnlargedSize);
  }

protected:
  void paintEvent(QPaintEvent*) override
  {
    QPainter painter(this);
    const QRect rect = this->imageRect();
    painter.setPen(this->palette().color(QPalette::WindowText));
    painter.drawRect(rect.adjusted(-1, -1, 0, 0));
    if (!this->Image.isNull())
    {
      painter.drawImage(rect, this->Image); // no smooth transform: nearest pixel
    }
  }

private:
  QImage Image;
};
} // namespace

struct pqRaystageStageView::pqInternals
{
  const pqRaystageStageImage* Image = nullptr;
  int Stage = 0;
  QLabel* EnlargedName = nullptr;
  EnlargedImage* Enlarged = nullptr;
  QLabel* Legend = nullptr;
  QLabel* LegendRange = nullptr;
  QLabel* Readout = nullptr;
};

pqRaystageStageView::pqRaystageStageView(QWidget* parent)
  : Superclass(parent)
  , Internals(new pqInternals())
{
  pqInternals& d = *this->Internals;
  QVBoxLayout* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  d.EnlargedName = new QLabel(this);
  d.EnlargedName->setObjectName("EnlargedName");
  d.EnlargedName->setMinimumHeight(d.EnlargedName->fontMetrics().lineSpacing());
  layout->addWidget(d.EnlargedName);
  d.Enlarged = new EnlargedImage(this);
  d.Enlarged->setObjectName("Enlarged");
  d.Enlarged->installEventFilter(this);
  layout->addWidget(d.Enlarged, 1);
  d.Legend = new QLabel(this);
  d.Legend->setObjectName("Legend");
  d.Legend->setPixmap(QPixmap::fromImage(RampImage()));
  // Hidden for RGB, its room kept: the enlarged image keeps its size from stage to stage.
  QSizePolicy legendPolicy = d.Legend->sizePolicy();
  legendPolicy.setRetainSizeWhenHidden(true);
  d.Legend->setSizePolicy(legendPolicy);
  d.LegendRange = new QLabel(this);
  d.LegendRange->setObjectName("LegendRange");
  layout->addWidget(d.Legend, 0, Qt::AlignHCenter);
  layout->addWidget(d.LegendRange, 0, Qt::AlignHCenter);
  d.Readout = new QLabel("Move over an image for its float RGBA.", this);
  d.Readout->setObjectName("Readout");
  // Two lines, wrapped: a long readout neither widens the dock nor moves the image.
  d.Readout->setWordWrap(true);
  d.Readout->setMinimumHeight(2 * d.Readout->fontMetrics().lineSpacing());
  d.Readout->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  layout->addWidget(d.Readout);
}

pqRaystageStageView::~pqRaystageStageView() = default;

void pqRaystageStageView::setStage(
  int stage, const pqRaystageStageImage* image, raystage::StageChannel channel)
{
  pqInternals& d = *this->Internals;
  d.Image = image;
  d.Stage = stage;
  d.Enlarged->setImage(image ? image->toQImage(channel) : QImage());
  d.EnlargedName->setText(
    QString("Enlarged: %1 (%2 x %3)")
      .arg(QString(vtkRaystageMapper::GetStageName(stage)).replace('_', ' '))
      .arg(image ? image->FullWidth : 0)
      .arg(image ? image->FullHeight : 0)); // the captured size, also while reduced
  this->updateLegend(channel);
}

void pqRaystageStageView::updateLegend(raystage::StageChannel channel)
{
  pqInternals& d = *this->Internals;
  const pqRaystageStageImage empty;
  const pqRaystageStageImage& image = d.Image ? *d.Image : empty;
  const raystage::StageChannel resolved = image.resolve(channel);
  const raystage::ChannelRange range = image.displayRange(resolved);
  const bool ramp = resolved != raystage::StageChannel::RGB;
  d.Legend->setVisible(ramp);
  d.LegendRange->setText(!ramp ? QString("RGB clamped to [0, 1]; unwritten pixels grey")
      : range.Valid ? QString("%1  ...  %2").arg(range.Min, 0, 'g', 5).arg(range.Max, 0, 'g', 5)
                    : QString("no finite values"));
}

bool pqRaystageStageView::eventFilter(QObject* object, QEvent* event)
{
  pqInternals& d = *this->Internals;
  int x = 0, y = 0;
  if (object == d.Enlarged && event->type() == QEvent::MouseMove)
  {
    this->showReadout(static_cast<QMouseEvent*>(event)->pos());
  }
  else if (object == d.Enlarged && event->type() == QEvent::MouseButtonPress &&
    this->enlargedPixel(static_cast<QMouseEvent*>(event)->pos(), x, y))
  {
    this->requestFullImage(); // the traced stage as floats; (x, y) is the captured pixel either way
    Q_EMIT this->pixelClicked(x, y);
  }
  return this->Superclass::eventFilter(object, event);
}

bool pqRaystageStageView::enlargedPixel(const QPoint& point, int& x, int& y) const
{
  const pqInternals& d = *this->Internals;
  const QRect shown = d.Enlarged->imageRect();
  if (!d.Image || !d.Enlarged->hasImage() || d.Image->Width <= 0 || !shown.contains(point))
  {
    return false;
  }
  // In the captured (full) image, also while a reduced one is shown.
  const QPoint p = point - shown.topLeft();
  x = p.x() * d.Image->FullWidth / shown.width();
  y = d.Image->FullHeight - 1 - p.y() * d.Image->FullHeight / shown.height(); // row 0 at the bottom
  return true;
}

bool pqRaystageStageView::requestFullImage()
{
  pqInternals& d = *this->Internals;
  if (d.Image && d.Image->isReduced())
  {
    Q_EMIT this->fullImageNeeded(d.Stage); // the inspector gathers it and shows it again
  }
  return d.Image && !d.Image->isReduced();
}

int pqRaystageStageView::enlargedSide() const
{
  const EnlargedImage* enlarged = this->Internals->Enlarged;
  return std::max(MinimumEnlargedSize, std::max(enlarged->width(), enlarged->height())) - 2;
}

void pqRaystageStageView::showReadout(const QPoint& point)
{
  pqInternals& d = *this->Internals;
  int x = 0, y = 0;
  if (!this->enlargedPixel(point, x, y) || !this->requestFullImage())
  {
    return;
  }
  const float* p = d.Image->fullPixel(x, y);
  d.Readout->setText(QString("%1 (%2, %3): R %4  G %5  B %6  A %7")
                       .arg(QString::fromStdString(d.Image->Name))
                       .arg(x)
                       .arg(y)
                       .arg(p[0], 0, 'g', 6)
                       .arg(p[1], 0, 'g', 6)
                       .arg(p[2], 0, 'g', 6)
                       .arg(p[3], 0, 'g', 6));
}
