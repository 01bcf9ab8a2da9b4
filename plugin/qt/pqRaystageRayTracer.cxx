#include "pqRaystageRayTracer.h"

#include "pqRaystageDisplayUtilities.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqObjectBuilder.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqView.h"

#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMViewLayoutProxy.h"
#include "vtkSMViewProxy.h"

#include <QStringList>

#include <algorithm>

namespace
{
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

/// A Line Chart representation of the trace along the ray (T: entry 0, exit 1): the
/// value, its opacity and what has accumulated.
void ShowAlongTheRay(vtkSMProxy* chart)
{
  vtkSMPropertyHelper(chart, "UseIndexForXAxis").Set(0);
  vtkSMPropertyHelper(chart, "XArrayName").Set("T");
  vtkSMPropertyHelper visibility(chart, "SeriesVisibility");
  visibility.SetNumberOfElements(0);
  for (const char* series : { "Scalar", "ClassifiedA", "AccumulatedA" })
  {
    visibility.SetStatus(series, 1);
  }
  chart->UpdateVTKObjects();
}
} // namespace

pqRaystageRayTracer::pqRaystageRayTracer(QObject* parent)
  : Superclass(parent)
{
}

pqRaystageRayTracer::~pqRaystageRayTracer() = default;

void pqRaystageRayTracer::requestTrace(vtkSMProxy* raystage, int x, int y)
{
  // A new value requests a trace at the next render (see the TracePixel property).
  vtkSMPropertyHelper(raystage, "TracePixel").Set(0, -1);
  vtkSMPropertyHelper(raystage, "TracePixel").Set(1, -1);
  raystage->UpdateVTKObjects();
  vtkSMPropertyHelper(raystage, "TracePixel").Set(0, x);
  vtkSMPropertyHelper(raystage, "TracePixel").Set(1, y);
  raystage->UpdateVTKObjects();
}

bool pqRaystageRayTracer::copyTraceIntoSource(pqDataRepresentation* display, QString& message)
{
  vtkSMProxy* sub = pqRaystageDisplayUtilities::raystageSubProxy(display);
  if (!sub)
  {
    message = "No Raystage display to trace.";
    return false;
  }
  pqRaystageDisplayUtilities::pullRenderedInformation(sub, "LastRayTrace");
  const QString text = vtkSMPropertyHelper(sub, "LastRayTrace").GetAsString();
  if (!this->TraceSource)
  {
    // A new source becomes the active one: keep the traced display's source active, so
    // the inspector stays on it.
    pqActiveObjects& active = pqActiveObjects::instance();
    pqPipelineSource* traced = active.activeSource();
    pqObjectBuilder* builder = pqApplicationCore::instance()->getObjectBuilder();
    this->TraceSource = builder->createSource("sources", "RaystageRayTrace", display->getServer());
    active.setActiveSource(traced);
  }
  if (!this->TraceSource)
  {
    message = "Could not create the Raystage Ray Trace source.";
    return false;
  }
  vtkSMProxy* source = this->TraceSource->getProxy();
  vtkSMPropertyHelper(source, "TraceText").Set(text.toUtf8().constData());
  source->UpdateVTKObjects();
  this->TraceSource->updatePipeline();
  this->TraceSource->setModifiedState(pqProxy::UNMODIFIED);
  const int samples = std::max(0, static_cast<int>(text.count('\n')) - 1 -
      static_cast<int>(text.count("\n# ")));
  this->showTraceViews(display->getView());
  message = QString("Traced: %1 samples in \"%2\", shown in %3.")
              .arg(samples)
              .arg(this->TraceSource->getSMName())
              .arg(this->traceViewNames());
  return true;
}

void pqRaystageRayTracer::showTraceViews(pqView* renderView)
{
  if (!this->TraceSource || !renderView)
  {
    return;
  }
  if (!this->Table || !this->Chart)
  {
    // Making views changes the active view: keep the traced display's, so the
    // inspector stays on it.
    pqActiveObjects& active = pqActiveObjects::instance();
    QPointer<pqView> traced = renderView;
    QPointer<pqPipelineSource> source = active.activeSource();
    this->createTraceViews(renderView);
    active.setActiveView(traced);
    active.setActiveSource(source);
  }
  for (pqView* view : { this->Table.data(), this->Chart.data() })
  {
    if (view)
    {
      view->render();
    }
  }
}

void pqRaystageRayTracer::createTraceViews(pqView* renderView)
{
  vtkSMViewProxy* render = renderView->getViewProxy();
  vtkSMViewLayoutProxy* layout = vtkSMViewLayoutProxy::FindLayout(render);
  int table = -1;
  if (layout && !this->Table && !this->Chart)
  {
    // Beside the render view: its cell split, the table above the chart on the right.
    const int left = layout->SplitHorizontal(layout->GetViewLocation(render), 0.55);
    table = left >= 0 ? layout->SplitVertical(left + 1, 0.5) : -1;
  }
  if (!this->Table)
  {
    this->Table = ShowInNewView(this->TraceSource, "SpreadSheetView", layout, table);
  }
  if (!this->Chart)
  {
    this->Chart =
      ShowInNewView(this->TraceSource, "XYChartView", layout, table < 0 ? -1 : table + 1);
    pqDataRepresentation* chart =
      this->Chart ? this->TraceSource->getRepresentation(this->Chart) : nullptr;
    if (chart)
    {
      ShowAlongTheRay(chart->getProxy());
    }
  }
}

QString pqRaystageRayTracer::traceViewNames() const
{
  QStringList names;
  for (pqView* view : { this->Table.data(), this->Chart.data() })
  {
    // Named when it shows the trace and has a place in a layout (is on screen).
    pqDataRepresentation* shown = view ? this->TraceSource->getRepresentation(view) : nullptr;
    if (shown && shown->isVisible() && vtkSMViewLayoutProxy::FindLayout(view->getViewProxy()))
    {
      names << QString("\"%1\"").arg(view->getSMName());
    }
  }
  return names.isEmpty() ? QString("no view") : names.join(" and ");
}
