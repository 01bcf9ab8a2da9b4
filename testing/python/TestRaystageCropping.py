"""pvpython: ParaView's UseCropping (CroppingOrigin, CroppingScale), shared by the
Volume and Raystage representations, crops Raystage as it crops stock Volume: on a
Wavelet cropped to half its x extent, Raystage equals Volume within RMSE 3/255 and
differs clearly from the uncropped image."""
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())

OPACITY = [37.35, 0, 0.5, 0, 150, 0.05, 0.5, 0, 276.8, 0.8, 0.5, 0]
images = {}
for representation in ["Volume", "Raystage"]:
    view = rt.make_view((256, 256))
    wavelet = Wavelet(WholeExtent=[-31, 32, -31, 32, -31, 32])
    display = Show(wavelet, view)
    display.SetRepresentationType(representation)
    ColorBy(display, ("POINTS", "RTData"))
    GetOpacityTransferFunction("RTData").Points = OPACITY
    rt.set_camera(view, [90, 60, 120])
    ResetCamera(view)
    whole = rt.screenshot(view, "%s/Cropping-%s-whole.png" % (args.temp, representation), (256, 256))
    display.UseCropping = 1
    display.CroppingOrigin = [-31, -31, -31]
    display.CroppingScale = [0.5, 1, 1]
    cropped = rt.screenshot(view, "%s/Cropping-%s.png" % (args.temp, representation), (256, 256))
    images[representation] = (whole, cropped)
    Delete(view)

error = rt.rmse(images["Raystage"][1], images["Volume"][1])
change = rt.rmse(images["Raystage"][1], images["Raystage"][0])
print("UseCropping: Raystage vs Volume %.3f/255; Raystage cropped vs uncropped %.3f/255"
      % (error, change))
if error >= 3.0 or change < 5.0:
    raise RuntimeError("Raystage does not crop as Volume does")
print("PASSED")
