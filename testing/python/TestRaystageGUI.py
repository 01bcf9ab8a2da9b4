"""The ParaView GUI (paraview --script ... --exit) loads the plugin, builds the
Raystage display panel and renders ISO compositing with Phong shading and a
tight proxy from the Raystage Proxy Geometry filter: the image must show the
isosurfaces (not the background alone) and the tight proxy must not change it.
FrameStatistics and FragmentShaderSource, which the panel shows, must describe
each render without an explicit UpdatePropertyInformation (the display pulls
them after every render of its view)."""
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
display.CollectStatistics = 1
box = rt.screenshot(view, temp + "/GUI-iso.png", (300, 300))


def shown_information():
    rays = 0
    for line in display.GetPropertyValue("FrameStatistics").splitlines():
        if line.startswith("RaysCast="):
            rays = int(float(line.split("=")[1]))
    return rays, display.GetPropertyValue("FragmentShaderSource")


rays, source = shown_information()
proxy = RaystageProxyGeometry(Input=wavelet)
proxy.Tight = 1
proxy.OpacityFunction = GetOpacityTransferFunction("RTData")
display.ProxyGeometry = proxy
tight = rt.screenshot(view, temp + "/GUI-iso-tight.png", (300, 300))
content = float(abs(box - [25.5, 25.5, 38.25]).mean())
change = rt.rmse(box, tight)
print("GUI: image content %.1f/255, tight proxy changes it by %.3f/255" % (content, change))
print("GUI: after a render RaysCast=%d, FragmentShaderSource %d characters" % (rays, len(source)))
display.CompositingMode = "MIP"
Render(view)
mip_rays, mip_source = shown_information()
refreshed = rays > 0 and "ISO" in source.upper() and mip_source != source
print("GUI: after the MIP render the source %s" % ("changed" if mip_source != source else "did not change"))
if content > 5.0 and change < 0.5 and refreshed:
    print("GUI PASSED")
else:
    print("GUI FAILED")
