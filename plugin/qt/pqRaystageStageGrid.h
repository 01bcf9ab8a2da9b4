/**
 * @class   pqRaystageStageGrid
 * @brief   The Raystage Inspector's thumbnails: every stage of the last capture,
 *          three to a row with its name below; a click on one selects that stage.
 *
 * Each thumbnail is a QLabel named Stage_<name> (vtkRaystageMapper::GetStageName)
 * showing the stage in the inspector's channel, scaled into ThumbnailSize pixels.
 */
#ifndef pqRaystageStageGrid_h
#define pqRaystageStageGrid_h

#include "StageView.h"

#include <QWidget>

#include <vector>

class QLabel;
class pqRaystageStageCapture;

class pqRaystageStageGrid : public QWidget
{
  Q_OBJECT
  typedef QWidget Superclass;

public:
  /// The side of a thumbnail in pixels.
  static constexpr int ThumbnailSize = 96;

  explicit pqRaystageStageGrid(QWidget* parent = nullptr);
  ~pqRaystageStageGrid() override;

  /// Shows every stage of `capture` in `channel` (empty stages: no picture).
  void setImages(const pqRaystageStageCapture& capture, raystage::StageChannel channel);

Q_SIGNALS:
  /// A thumbnail was clicked.
  void stageSelected(int stage);

protected:
  bool eventFilter(QObject* object, QEvent* event) override;

private:
  Q_DISABLE_COPY(pqRaystageStageGrid)

  std::vector<QLabel*> Thumbnails;
};

#endif
