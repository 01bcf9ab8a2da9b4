"""pvpython: a RaystageProxyGeometry whose points are moved draws the volume
moved (the seed's deformed proxies). In one view of one process, a Wavelet shown
as Raystage with its proxy translated, scaled or both by a filter (ParaView's
Transform, or a Calculator with coordinate results) against a second Wavelet
shown as stock Volume with the same Position / Scale: RMSE within 1/255, and the
moved stock image far from the unmoved one. The Transform filter leaves the
proxy's TextureCoordinates as they are (the proxy marks them as TCoords)."""
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())

EXTENT = [-20, 20, -20, 20, -20, 20]
OPACITY = [37.35, 0.0, 0.5, 0.0, 150.0, 0.05, 0.5, 0.0, 276.8, 0.8, 0.5, 0.0]
SIZE = (300, 300)
view = rt.make_view(SIZE)
moved_wavelet = Wavelet(WholeExtent=EXTENT)
stock_wavelet = Wavelet(WholeExtent=EXTENT)
proxy = RaystageProxyGeometry(Input=moved_wavelet)

raystage = Show(moved_wavelet, view)
raystage.SetRepresentationType("Raystage")
ColorBy(raystage, ("POINTS", "RTData"))
GetColorTransferFunction("RTData").ApplyPreset("Cool to Warm", True)
GetOpacityTransferFunction("RTData").Points = OPACITY
raystage.Jittering = 0  # stock Volume is not jittered
raystage.SamplingRate = 4
stock = Show(stock_wavelet, view)
stock.SetRepresentationType("Volume")
ColorBy(stock, ("POINTS", "RTData"))

translate = Transform(Input=proxy)
translate.Transform.Translate = [9.0, -6.0, 4.0]
scale = Calculator(Input=proxy)
scale.CoordinateResults = 1
scale.Function = "coordsX*1.4*iHat + coordsY*0.7*jHat + coordsZ*1.2*kHat"
both = Calculator(Input=proxy)
both.CoordinateResults = 1
both.Function = "(coordsX*1.2+5)*iHat + (coordsY*0.8-4)*jHat + (coordsZ*1.1+2)*kHat"
cases = [
    ("unmoved", proxy, [0, 0, 0], [1, 1, 1]),
    ("translated (Transform)", translate, [9.0, -6.0, 4.0], [1, 1, 1]),
    ("scaled (Calculator)", scale, [0, 0, 0], [1.4, 0.7, 1.2]),
    ("scaled and translated (Calculator)", both, [5, -4, 2], [1.2, 0.8, 1.1]),
]

translate.UpdatePipeline()
before = proxy.PointData["TextureCoordinates"].GetRange(0)
after = translate.PointData["TextureCoordinates"].GetRange(0)
print("TextureCoordinates x range: proxy %s, after Transform %s" % (before, after))
assert before == after, "the Transform filter moved the TextureCoordinates"

rt.set_camera(view, [70, 50, 95], [4, -3, 2], angle=30)
Hide(moved_wavelet, view)
unmoved = rt.screenshot(view, "%s/MovedProxy-stock-unmoved.png" % args.temp, SIZE)
failed = []
for index, (name, moved, position, scale_factors) in enumerate(cases):
    raystage.ProxyGeometry = moved
    stock.Position = position
    stock.Scale = scale_factors
    expected = rt.screenshot(view, "%s/MovedProxy-stock-%d.png" % (args.temp, index), SIZE)
    Hide(stock_wavelet, view)
    Show(moved_wavelet, view)
    image = rt.screenshot(view, "%s/MovedProxy-raystage-%d.png" % (args.temp, index), SIZE)
    Hide(moved_wavelet, view)
    Show(stock_wavelet, view)
    error = rt.rmse(image, expected)
    distance = rt.rmse(expected, unmoved)
    print("%s: RMSE Raystage (moved proxy) vs Volume (Position %s, Scale %s) = %.3f/255; "
          "Volume moved vs unmoved %.3f/255" % (name, position, scale_factors, error, distance))
    if error >= 1.0 or (name != "unmoved" and distance < 5.0):
        failed.append(name)
if failed:
    raise RuntimeError("the moved proxy does not draw the moved volume: %s" % failed)
print("PASSED")
