/**
 * @class   pqRaystageStageView
 * @brief   The Raystage Inspector's enlarged stage: the selected stage image in
 *          the inspector's channel, the ramp's legend and range for scalar
 *          channels, and the float RGBA under the cursor.
 *
 * The image is as large as the view's room allows (at least twice a thumbnail),
 * nearest pixel, aspect ratio kept. A click in it reports the stage image's
 * pixel (pixelClicked, row 0 at the bottom), which the inspector traces when
 * Trace pixel is on.
 *
 * In client/server the image may be a reduced one (issue 24): the caption says
 * the captured size, a click and the readout are in the captured image's
 * pixels, and before a readout or a click the view asks for the stage's full
 * floats (fullImageNeeded), which the inspector gathers and shows.
 */
#ifndef pqRaystageStageView_h
#define pqRaystageStageView_h

#include "StageView.h"

#include <QWidget>

#include <memory>

struct pqRaystageStageImage;

class pqRaystageStageView : public QWidget
{
  Q_OBJECT
  typedef QWidget Superclass;

public:
  explicit pqRaystageStageView(QWidget* parent = nullptr);
  ~pqRaystageStageView() override;

  /**
   * Shows stage `stage` (vtkRaystageMapper::StageType), whose image is `image`,
   * in `channel`. The view reads `image` until the next call: it must live as long.
   */
  void setStage(int stage, const pqRaystageStageImage* image, raystage::StageChannel channel);

  /// The longer side in pixels the enlarged image is shown at (what a reduced stage needs).
  int enlargedSide() const;

Q_SIGNALS:
  /// Before a readout or a click: the shown stage's full floats are needed (while reduced).
  void fullImageNeeded(int stage);

  /// A click in the enlarged image at the stage image's pixel (x, y), row 0 at the bottom.
  void pixelClicked(int x, int y);

protected:
  bool eventFilter(QObject* object, QEvent* event) override;

private:
  Q_DISABLE_COPY(pqRaystageStageView)

  void updateLegend(raystage::StageChannel channel);
  /// The stage image pixel under a point of the enlarged image; false outside it.
  bool enlargedPixel(const QPoint& point, int& x, int& y) const;
  void showReadout(const QPoint& point);
  /// Asks for the full floats of a reduced stage (fullImageNeeded); whether it has them now.
  bool requestFullImage();

  struct pqInternals;
  std::unique_ptr<pqInternals> Internals;
};

#endif
