"""A short pvpython/pvbatch script to copy: a clipped proxy geometry feeding the
'Raystage' volume representation.

    pvpython examples/raystage_pvpython.py build/lib/paraview-plugins/Raystage/Raystage.so
"""
import sys

from paraview.simple import *

LoadPlugin(sys.argv[1] if len(sys.argv) > 1 else "Raystage", ns=globals())

volume = Wavelet(WholeExtent=[-31, 32, -31, 32, -31, 32])

# Stage 1: proxy geometry, the box of the volume cut by a plane (and capped).
proxy = RaystageProxyGeometry(Input=volume)
proxy.UseClipPlane = 1
proxy.ClipPlane.Origin = [0, 0, 0]
proxy.ClipPlane.Normal = [-1, -0.4, -0.7]

view = CreateView("RenderView")
view.ViewSize = [512, 512]
display = Show(volume, view)
display.SetRepresentationType("Raystage")      # beside 'Volume' and 'Slice'
ColorBy(display, ("POINTS", "RTData"))         # ParaView's own transfer-function editor drives it
display.RescaleTransferFunctionToDataRange(True)
display.ProxyGeometry = proxy                  # stages 2 and 3 use the proxy from the pipeline
display.SamplingRate = 2.0                     # samples per voxel along each ray
display.EarlyRayTermination = 0.99             # 1 disables early termination
display.Jittering = 1                         # default: noise instead of wood-grain rings
ResetCamera(view)
SaveScreenshot("raystage.png", view)

display.DebugOutput = "EntryPoints"            # or ExitPoints, RayLength, Final
SaveScreenshot("raystage-entry-points.png", view)
print("wrote raystage.png and raystage-entry-points.png")
