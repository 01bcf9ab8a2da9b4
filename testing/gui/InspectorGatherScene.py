"""The scene of gui.TestRaystageInspectorClientServerGather (issue 24): the view of
the report, 1292 x 577 (the layout's preview size), a Wavelet shown as Raystage and
StageExportDirectory set (compared with the client's export afterwards)."""
import os

from paraview.simple import *

wavelet = Wavelet()
display = Show(wavelet)
display.SetRepresentationType("Raystage")
ColorBy(display, ("POINTS", "RTData"))
display.StageExportDirectory = os.environ["RAYSTAGE_SERVER_EXPORT"]
view = GetActiveView()
view.OrientationAxesVisibility = 0
GetLayout().PreviewMode = [1292, 577]
Render(view)
print("scene ready: %s shown as %s in %s" % (wavelet.GetXMLLabel(), display.Representation,
                                            list(view.ViewSize)))
