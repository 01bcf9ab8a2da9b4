/**
 * @class   pqRaystageRayTracer
 * @brief   The Raystage Inspector's "Trace pixel": asks a Raystage display to trace
 *          one pixel's ray and puts the trace into a "Raystage Ray Trace" source.
 *
 * requestTrace sets the display's TracePixel, so that its next render traces
 * the ray (vtkRaystageMapper::TracePixel); after that render copyTraceIntoSource
 * copies the display's LastRayTrace into the source's TraceText
 * (vtkRaystageRayTraceTable), creating the source on the display's server the
 * first time, then updating it, and shows it in a SpreadSheet view and a Line
 * Chart view (T against Scalar, ClassifiedA, AccumulatedA) beside the render
 * view: the render view's cell split, the table above the chart on the right;
 * made at the first trace (and again if closed), rendered after each trace.
 * The active view and source stay the traced display's, so the inspector stays
 * on it.
 */
#ifndef pqRaystageRayTracer_h
#define pqRaystageRayTracer_h

#include <QObject>
#include <QPointer>
#include <QString>

class pqDataRepresentation;
class pqPipelineSource;
class pqView;
class vtkSMProxy;

class pqRaystageRayTracer : public QObject
{
  Q_OBJECT
  typedef QObject Superclass;

public:
  explicit pqRaystageRayTracer(QObject* parent = nullptr);
  ~pqRaystageRayTracer() override;

  /**
   * Sets TracePixel of a Raystage sub-proxy to (x, y) (render-window pixel,
   * origin bottom left): its next render traces that pixel's ray.
   */
  static void requestTrace(vtkSMProxy* raystage, int x, int y);

  /**
   * After the render that traced: the display's LastRayTrace into the Raystage
   * Ray Trace source. True with `message` saying how many samples went where;
   * false with `message` saying why not.
   */
  bool copyTraceIntoSource(pqDataRepresentation* display, QString& message);

private:
  Q_DISABLE_COPY(pqRaystageRayTracer)

  /// The trace source in its SpreadSheet and Line Chart views beside `renderView`
  /// (made once, again if closed), rendered after each trace.
  void showTraceViews(pqView* renderView);
  void createTraceViews(pqView* renderView);
  /// The views that show the trace ("SpreadSheetView1" and "LineChartView1"), for the status.
  QString traceViewNames() const;

  QPointer<pqPipelineSource> TraceSource;
  QPointer<pqView> Table; // its SpreadSheet view
  QPointer<pqView> Chart; // and its Line Chart view
};

#endif
