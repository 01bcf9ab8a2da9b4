/**
 * @class   pqRaystageRayTracer
 * @brief   The Raystage Inspector's "Trace pixel": asks a Raystage display to trace
 *          one pixel's ray and puts the trace into a "Raystage Ray Trace" source.
 *
 * requestTrace sets the display's TracePixel, so that its next render traces
 * the ray (vtkRaystageMapper::TracePixel); after that render copyTraceIntoSource
 * copies the display's LastRayTrace into the source's TraceText
 * (vtkRaystageRayTraceTable), creating the source on the display's server the
 * first time, then updating it, for the SpreadSheet and Line Chart views.
 */
#ifndef pqRaystageRayTracer_h
#define pqRaystageRayTracer_h

#include <QObject>
#include <QPointer>
#include <QString>

class pqDataRepresentation;
class pqPipelineSource;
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

  QPointer<pqPipelineSource> TraceSource;
};

#endif
