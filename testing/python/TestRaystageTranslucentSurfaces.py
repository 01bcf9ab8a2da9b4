"""pvpython: translucent surfaces in a volume, the 'Raystage' representation against
ParaView's stock 'Volume' in one view: a sphere at opacity 0.4 through a Wavelet,
then three overlapping spheres at different depths and opacities, with the view's
Depth Peeling for Volumes on (ParaView's default: the volume is drawn between the
peeled translucent layers) and off. RMSE must stay within 2/255 in every case, and
peeling must change the stock image (the spheres lie in the volume). MIP under
peeling is one warning and the volume drawn whole. Prints RMSE and ms/frame."""
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())

SIZE = (300, 300)
wavelet = Wavelet(WholeExtent=[-31, 32, -31, 32, -31, 32])
view = rt.make_view(SIZE)
view.DepthPeeling = 1
display = Show(wavelet, view)
ColorBy(display, ("POINTS", "RTData"))
display.SetRepresentationType("Volume")
display.RescaleTransferFunctionToDataRange(True)
GetColorTransferFunction("RTData").ApplyPreset("Cool to Warm", True)
GetOpacityTransferFunction("RTData").Points = [37.35, 0.0, 0.5, 0.0, 150.0, 0.01, 0.5, 0.0,
                                              276.8, 0.15, 0.5, 0.0]
# (centre, radius, opacity, colour): the first alone, then all three.
SPHERES = [((0, 0, 0), 16, 0.4, (1, 0.9, 0.1)), ((10, 8, 12), 9, 0.3, (0.1, 1, 0.3)),
           ((-12, -6, -8), 11, 0.6, (0.8, 0.2, 1))]
spheres = []
for centre, radius, opacity, colour in SPHERES:
    sphere = Sphere(Center=list(centre), Radius=radius, ThetaResolution=48, PhiResolution=48)
    shown = Show(sphere, view)
    shown.ColorArrayName = ["POINTS", ""]
    shown.AmbientColor = list(colour)
    shown.DiffuseColor = list(colour)
    shown.Opacity = opacity
    spheres.append(shown)
rt.set_camera(view, [90, 60, 120], [0, 0, 0], angle=30)


def capture(representation, name):
    display.SetRepresentationType(representation)
    image = rt.screenshot(view, "%s/TranslucentSurfaces-%s-%s.png" % (args.temp, representation,
                                                                    name), size=SIZE)
    return image, rt.ms_per_frame(view, frames=3)


failed = []
for count in (1, 3):
    for index, shown in enumerate(spheres):
        shown.Visibility = 1 if index < count else 0
    stock = {}
    for peeling in (1, 0):
        view.DepthPeelingForVolumes = peeling
        name = "%d-%s" % (count, "peeled" if peeling else "unpeeled")
        raystage, raystage_ms = capture("Raystage", name)
        stock[peeling], stock_ms = capture("Volume", name)
        error = rt.rmse(raystage, stock[peeling])
        print("%d sphere(s), Depth Peeling for Volumes %s: RMSE Raystage vs Volume = %.3f/255; "
              "ms/frame Raystage %.1f, Volume %.1f" % (count, "on" if peeling else "off", error,
                                                       raystage_ms, stock_ms))
        if not error < 2.0:
            failed.append(name)
    change = rt.rmse(stock[1], stock[0])
    print("%d sphere(s): Volume peeled vs unpeeled %.2f/255" % (count, change))
    if not change > 2.0:
        failed.append("%d spheres: peeling changes nothing (the test tests nothing)" % count)

# MIP cannot be cut at the layers: one warning, the volume whole (behind them).
view.DepthPeelingForVolumes = 1
display.SetRepresentationType("Raystage")
display.CompositingMode = "MIP"
messages = rt.Messages()
messages.render(view, times=3)
warnings = messages.count("cannot be cut at the depths of translucent geometry")
print("MIP under peeling: %d warning(s)" % warnings)
if warnings != 1:
    failed.append("MIP under peeling: %d warnings, not 1" % warnings)
if failed:
    raise RuntimeError("Raystage differs from Volume with translucent surfaces: %s" % failed)
print("PASSED")
