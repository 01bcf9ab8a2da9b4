#include "pqRaystageStageView.h"

#include "pqRaystageStageImage.h"

#include "vtkRaystageMapper.h"

#include <QImage>
#include <QLabel>
#include <QMouseEvent>
#include <QPixmap>
#include <QVBoxLayout>

namespace
{
constexpr int EnlargedSize = 288;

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

struct pqRaystageStageView::pqInternals
{
  const pqRaystageStageImage* Image = nullptr;
  QLabel* EnlargedName = nullptr;
  QLabel* Enlarged = nullptr;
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
  layout->addWidget(d.EnlargedName);
  d.Enlarged = new QLabel(this);
  d.Enlarged->setObjectName("Enlarged");
  d.Enlarged->setFixedSize(EnlargedSize, EnlargedSize);
  d.Enlarged->setAlignment(Qt::AlignCenter);
  d.Enlarged->setFrameShape(QFrame::Box);
  d.Enlarged->setMouseTracking(true);
  d.Enlarged->installEventFilter(this);
  layout->addWidget(d.Enlarged, 0, Qt::AlignHCenter);
  d.Legend = new QLabel(this);
  d.Legend->setObjectName("Legend");
  d.Legend->setPixmap(QPixmap::fromImage(RampImage()));
  d.LegendRange = new QLabel(this);
  d.LegendRange->setObjectName("LegendRange");
  layout->addWidget(d.Legend, 0, Qt::AlignHCenter);
  layout->addWidget(d.LegendRange, 0, Qt::AlignHCenter);
  d.Readout = new QLabel("Move over an image for its float RGBA.", this);
  d.Readout->setObjectName("Readout");
  layout->addWidget(d.Readout);
}

pqRaystageStageView::~pqRaystageStageView() = default;

void pqRaystageStageView::setStage(
  int stage, const pqRaystageStageImage* image, raystage::StageChannel channel)
{
  pqInternals& d = *this->Internals;
  d.Image = image;
  const QImage shown = image ? image->toQImage(channel) : QImage();
  d.Enlarged->setPixmap(shown.isNull()
      ? QPixmap()
      : QPixmap::fromImage(shown.scaled(
          EnlargedSize - 2, EnlargedSize - 2, Qt::KeepAspectRatio, Qt::FastTransformation)));
  d.EnlargedName->setText(
    QString("Enlarged: %1 (%2 x %3)")
      .arg(QString(vtkRaystageMapper::GetStageName(stage)).replace('_', ' '))
      .arg(image ? image->Width : 0)
      .arg(image ? image->Height : 0));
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
    Q_EMIT this->pixelClicked(x, y);
  }
  return this->Superclass::eventFilter(object, event);
}

bool pqRaystageStageView::enlargedPixel(const QPoint& point, int& x, int& y) const
{
  const pqInternals& d = *this->Internals;
  const QPixmap pixmap = d.Enlarged->pixmap(Qt::ReturnByValue);
  if (!d.Image || pixmap.isNull() || d.Image->Width <= 0)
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
  x = p.x() * d.Image->Width / pixmap.width();
  y = d.Image->Height - 1 - p.y() * d.Image->Height / pixmap.height(); // row 0 at the bottom
  return true;
}

void pqRaystageStageView::showReadout(const QPoint& point)
{
  pqInternals& d = *this->Internals;
  int x = 0, y = 0;
  if (!this->enlargedPixel(point, x, y))
  {
    return;
  }
  const float* p = d.Image->pixel(x, y);
  d.Readout->setText(QString("%1 (%2, %3): R %4  G %5  B %6  A %7")
                       .arg(QString::fromStdString(d.Image->Name))
                       .arg(x)
                       .arg(y)
                       .arg(p[0], 0, 'g', 6)
                       .arg(p[1], 0, 'g', 6)
                       .arg(p[2], 0, 'g', 6)
                       .arg(p[3], 0, 'g', 6));
}
