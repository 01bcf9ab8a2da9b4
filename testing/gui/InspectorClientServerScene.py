"""The scene of gui.TestRaystageInspectorClientServer, run by the paraview client
(--script) once it is connected to the pvserver: a
Wavelet shown as Raystage and the display's StageExportDirectory (a folder the
server writes at each capture, compared with the inspector's client-side export
afterwards). paraview takes no script arguments: they come in the environment."""
import os

from paraview.simple import *

# The plugin: on the client from --plugins, on the server from PV_PLUGIN_PATH (the
# test sets it for pvserver, which loads what it finds there at start-up).
wavelet = Wavelet()
display = Show(wavelet)
display.SetRepresentationType("Raystage")
ColorBy(display, ("POINTS", "RTData"))
display.StageExportDirectory = os.environ["RAYSTAGE_SERVER_EXPORT"]
view = GetActiveView()
view.OrientationAxesVisibility = 0
Render(view)
print("scene ready: %s shown as %s" % (wavelet.GetXMLLabel(), display.Representation))
