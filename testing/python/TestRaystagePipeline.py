"""pvpython: load the plugin, run RaystageProxyGeometry with a clip plane, show
the volume with the 'Raystage' representation using that proxy from the
pipeline, and compare to a baseline. The cut must show: the clipped image
differs from the unclipped one, and matches the baseline."""
from paraview.simple import *
from vtkmodules.vtkCommonDataModel import vtkPolyData

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())

wavelet = Wavelet(WholeExtent=[-20, 20, -20, 20, -20, 20])
proxy = RaystageProxyGeometry(Input=wavelet)
proxy.UseClipPlane = 1
proxy.ClipPlane.Origin = [0, 0, 0]
proxy.ClipPlane.Normal = [-1, -0.4, -0.7]
proxy.UpdatePipeline()

# The filter's output: a closed mesh with texture coordinates.
info = proxy.GetDataInformation()
assert info.GetNumberOfPoints() > 0, "the proxy geometry is empty"
assert proxy.PointData["TextureCoordinates"] is not None, "no TextureCoordinates array"
assert proxy.PointData["TextureCoordinates"].GetNumberOfComponents() == 3

view = rt.make_view((400, 400))
display = Show(wavelet, view)
display.SetRepresentationType("Raystage")
ColorBy(display, ("POINTS", "RTData"))
display.RescaleTransferFunctionToDataRange(True)
lut = GetColorTransferFunction("RTData")
lut.ApplyPreset("Cool to Warm", True)
pwf = GetOpacityTransferFunction("RTData")
pwf.Points = [37.35, 0.0, 0.5, 0.0, 150.0, 0.05, 0.5, 0.0, 276.8, 0.8, 0.5, 0.0]
rt.set_camera(view, [60, 45, 80], angle=30)

whole = rt.screenshot(view, args.temp + "/RaystagePipeline-whole.png", (400, 400))
display.ProxyGeometry = proxy  # the proxy, connected from the pipeline
cut_path = args.temp + "/TestRaystagePipeline.png"
cut = rt.screenshot(view, cut_path, (400, 400))
difference = rt.rmse(whole, cut)
print("clipped vs unclipped: RMSE %.2f/255" % difference)
assert difference > 5.0, "the clip plane does not show in the image"
rt.compare_to_baseline(cut_path, args, "TestRaystagePipeline")

# The entry-point debug view of the same proxy is not the final image.
display.DebugOutput = "EntryPoints"
entry = rt.screenshot(view, args.temp + "/RaystagePipeline-entry.png", (400, 400))
assert rt.rmse(entry, cut) > 5.0, "DebugOutput did not change the image"
print("PASSED")
