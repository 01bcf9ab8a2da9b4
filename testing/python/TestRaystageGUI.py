"""The ParaView GUI (paraview --script ... --exit) loads the plugin, builds the
Raystage display panel and renders ISO compositing with Phong shading and a
tight proxy from the Raystage Proxy Geometry filter: the image must show the
isosurfaces (not the background alone) and the tight proxy must not change it."""
import os

from paraview.simple import *

import raystage_testing as rt

# paraview takes no script arguments: the test passes them in the environment.
plugin = os.environ["RAYSTAGE_PLUGIN"]
temp = os.environ["RAYSTAGE_TEMP"]
LoadPlugin(plugin, remote=False, ns=globals())
wavelet = Wavelet()
display = Show(wavelet)
display.SetRepresentationType("Raystage")
ColorBy(display, ("POINTS", "RTData"))
display.CompositingMode = "ISO"
display.ShadingMode = "Phong"
display.RaystageIsosurfaceValues = [150.0, 220.0]
view = GetActiveView()
view.OrientationAxesVisibility = 0
view.Background = [0.1, 0.1, 0.15]
view.UseColorPaletteForBackground = 0
box = rt.screenshot(view, temp + "/GUI-iso.png", (300, 300))
proxy = RaystageProxyGeometry(Input=wavelet)
proxy.Tight = 1
proxy.OpacityFunction = GetOpacityTransferFunction("RTData")
display.ProxyGeometry = proxy
tight = rt.screenshot(view, temp + "/GUI-iso-tight.png", (300, 300))
content = float(abs(box - [25.5, 25.5, 38.25]).mean())
change = rt.rmse(box, tight)
print("GUI: image content %.1f/255, tight proxy changes it by %.3f/255" % (content, change))
if content > 5.0 and change < 0.5:
    print("GUI PASSED")
else:
    print("GUI FAILED")
