#include "pqRaystageRayTracer.h"

#include "pqRaystageDisplayUtilities.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqObjectBuilder.h"
#include "pqPipelineSource.h"

#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <algorithm>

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
  message = QString("Traced: %1 samples in \"%2\" (open it in a SpreadSheet or "
                    "Line Chart view).")
              .arg(samples)
              .arg(this->TraceSource->getSMName());
  return true;
}
