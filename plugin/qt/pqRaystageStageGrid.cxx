#include "pqRaystageStageGrid.h"

#include "pqRaystageStageCapture.h"

#include "vtkRaystageMapper.h"

#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QPixmap>

pqRaystageStageGrid::pqRaystageStageGrid(QWidget* parent)
  : Superclass(parent)
{
  QGridLayout* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  for (int stage = 0; stage < pqRaystageStageCapture::stageCount(); ++stage)
  {
    const QString name = vtkRaystageMapper::GetStageName(stage);
    QLabel* thumbnail = new QLabel(this);
    thumbnail->setObjectName("Stage_" + name);
    thumbnail->setFixedSize(ThumbnailSize, ThumbnailSize);
    thumbnail->setAlignment(Qt::AlignCenter);
    thumbnail->setFrameShape(QFrame::Box);
    thumbnail->setToolTip(name);
    thumbnail->installEventFilter(this);
    thumbnail->setMouseTracking(true);
    this->Thumbnails.push_back(thumbnail);
    QLabel* caption = new QLabel(QString(name).replace('_', ' '), this);
    caption->setAlignment(Qt::AlignCenter);
    grid->addWidget(thumbnail, 2 * (stage / 3), stage % 3, Qt::AlignCenter);
    grid->addWidget(caption, 2 * (stage / 3) + 1, stage % 3, Qt::AlignCenter);
  }
}

pqRaystageStageGrid::~pqRaystageStageGrid() = default;

void pqRaystageStageGrid::setImages(
  const pqRaystageStageCapture& capture, raystage::StageChannel channel)
{
  for (size_t stage = 0; stage < this->Thumbnails.size(); ++stage)
  {
    const QImage image = capture.stage(static_cast<int>(stage)).toQImage(channel);
    this->Thumbnails[stage]->setPixmap(image.isNull()
        ? QPixmap()
        : QPixmap::fromImage(image.scaled(ThumbnailSize - 2, ThumbnailSize - 2,
            Qt::KeepAspectRatio, Qt::FastTransformation)));
  }
}

bool pqRaystageStageGrid::eventFilter(QObject* object, QEvent* event)
{
  if (event->type() == QEvent::MouseButtonPress)
  {
    for (size_t stage = 0; stage < this->Thumbnails.size(); ++stage)
    {
      if (object == this->Thumbnails[stage])
      {
        Q_EMIT this->stageSelected(static_cast<int>(stage));
        return true;
      }
    }
  }
  return this->Superclass::eventFilter(object, event);
}
