"""Raystage helpers for pvpython and pvbatch, shipped inside the Raystage plugin.

After ``LoadPlugin(".../Raystage.so", ns=globals())``::

    import raystage
    files = raystage.save_stages(display, "/tmp/stages")   # 9 EXR + 9 PNG
    trace = raystage.trace_pixel(display, 200, 150)         # a "Raystage Ray Trace" source
    Show(trace, CreateView("SpreadSheetView"))

Both wrap what the display itself offers (CaptureStages with
StageExportDirectory, TracePixel with LastRayTrace), so they work wherever the
display does: builtin, pvbatch on several ranks and client/server. Stage files
are written by the rendering processes: in client/server the folder is on the
server (rank r > 0 writes into ``<folder>/rank<r>``).

The same package, on disk in the build's lib/python3.11/site-packages, holds
``raystage.vtk``: Raystage's VTK classes for plain VTK Python (no proxies),
``from raystage.vtk import vtkRaystageMapper``. Importing ``raystage`` does not
import paraview; once the plugin is loaded, raystage.vtk is found through it.
"""
import os
import sys


def _simple():
    # Imported on use: `import raystage` (and raystage.vtk) must work in a plain
    # VTK Python, where paraview.simple would start a ParaView session.
    from paraview import simple
    return simple


def _servermanager():
    from paraview import servermanager
    return servermanager


def _plugin_package_folders():
    """The on-disk raystage package folders of the loaded Raystage plugins:
    <lib>/python<X.Y>/site-packages/raystage for a plugin in
    <lib>/paraview-plugins/Raystage/, where the build and the install put them."""
    try:
        from paraview.modules.vtkRemotingCore import vtkPVPluginTracker
    except ImportError:
        return []
    tracker = vtkPVPluginTracker.GetInstance()
    site = "python%d.%d/site-packages/raystage" % sys.version_info[:2]
    folders = []
    for index in range(tracker.GetNumberOfPlugins()):
        filename = tracker.GetPluginFileName(index) or ""
        if tracker.GetPluginName(index) == "Raystage" and tracker.GetPluginLoaded(index):
            lib = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(filename))))
            folder = os.path.join(lib, site)
            if os.path.isdir(folder) and folder not in folders:
                folders.append(folder)
    return folders


# Embedded in the plugin (LoadPlugin), this package has no folder of its own:
# raystage.vtk and its compiled modules are found in the plugin's site-packages.
if not any(os.path.isdir(folder) for folder in __path__):
    __path__.extend(_plugin_package_folders())

#: The stage images of one capture, in vtkRaystageMapper's order.
STAGE_NAMES = (
    "proxy_geometry",
    "entry_points",
    "exit_points",
    "ray_length",
    "sample_count",
    "skipped_fraction",
    "accumulated_opacity",
    "depth",
    "final_colour",
)


def _require_raystage(display):
    if display is None:
        raise ValueError("raystage: no display given (and none is active)")
    if display.GetProperty("CaptureStages") is None:
        raise ValueError("raystage: %s is not a Raystage display: set its "
                         "representation to 'Raystage' first" % display.GetXMLName())
    if display.Representation != "Raystage":
        raise ValueError("raystage: the display's representation is %r, not 'Raystage'"
                         % display.Representation)


def _view_of(display, view):
    if view is not None:
        return view
    view = _simple().GetActiveView()
    if view is None:
        raise ValueError("raystage: no view given and none is active")
    return view


def capture_count(display):
    """How many stage captures the display has made (its StageCaptureCount)."""
    display.UpdatePropertyInformation()
    return display.GetPropertyValue("StageCaptureCount")


def save_stages(display=None, folder="raystage-stages", view=None):
    """Renders `view` once with a stage capture and writes every stage of that
    frame into `folder` as <stage>.exr (float RGBA) and <stage>.png. Returns the
    paths of the 18 files (on the rendering server in client/server). Raises
    RuntimeError when the render made no capture."""
    display = display or _simple().GetDisplayProperties()
    _require_raystage(display)
    view = _view_of(display, view)
    folder = os.path.abspath(folder)
    before = capture_count(display)
    previous = display.StageExportDirectory
    display.StageExportDirectory = folder
    try:
        display.CaptureStages()
        _simple().Render(view)
    finally:
        display.StageExportDirectory = previous
    if capture_count(display) <= before:
        raise RuntimeError("raystage: the render made no stage capture (is the display "
                           "visible in this view?)")
    return [os.path.join(folder, name + ext) for name in STAGE_NAMES
            for ext in (".exr", ".png")]


def trace_pixel(display=None, x=0, y=0, view=None, registrationName=None):
    """Traces the ray of pixel (x, y) (render-window pixels, origin bottom left)
    in one render of `view` and returns a "Raystage Ray Trace" source holding
    it: a table with a row per sample (SpreadSheet and Line Chart views show
    it) and EndReason, FinalRGBA and the lattice as field data."""
    display = display or _simple().GetDisplayProperties()
    _require_raystage(display)
    view = _view_of(display, view)
    if x < 0 or y < 0:
        raise ValueError("raystage: pixel (%d, %d) is outside the view" % (x, y))
    display.TracePixel = [int(x), int(y)]
    try:
        _simple().Render(view)
        display.UpdatePropertyInformation()
        text = display.GetPropertyValue("LastRayTrace")
    finally:
        display.TracePixel = [-1, -1]
    if not text:
        raise RuntimeError("raystage: pixel (%d, %d) gave no trace" % (x, y))
    return _register_trace_source(text, registrationName)


def _register_trace_source(text, registrationName):
    # As paraview.simple's constructors do, for a module that cannot rely on
    # LoadPlugin having added RaystageRayTrace to paraview.simple itself.
    source = _servermanager().sources.RaystageRayTrace()
    controller = _servermanager().ParaViewPipelineController()
    controller.PreInitializeProxy(source)
    source.TraceText = text
    controller.PostInitializeProxy(source)
    controller.RegisterPipelineProxy(source, registrationName)
    _simple().SetActiveSource(source)
    return source
