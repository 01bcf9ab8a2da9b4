"""pvpython: the 'Raystage' representation against ParaView's stock 'Volume'
representation on the same scene, camera and transfer function at 512x512,
from outside and with the camera inside the volume. RMSE must stay within
8/255; prints RMSE and ms/frame of both."""
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())

wavelet = Wavelet(WholeExtent=[-31, 32, -31, 32, -31, 32])
view = rt.make_view((512, 512))
display = Show(wavelet, view)
ColorBy(display, ("POINTS", "RTData"))
display.SetRepresentationType("Volume")
display.RescaleTransferFunctionToDataRange(True)
GetColorTransferFunction("RTData").ApplyPreset("Cool to Warm", True)
GetOpacityTransferFunction("RTData").Points = [37.35, 0.0, 0.5, 0.0, 150.0, 0.02, 0.5, 0.0,
                                              276.8, 0.25, 0.5, 0.0]

cameras = {
    "outside": ([90, 60, 120], [0, 0, 0], 30),
    "inside": ([12, -8, 20], [-10, 4, -30], 70),
}
failed = []
for name, (position, focal, angle) in cameras.items():
    rt.set_camera(view, position, focal, angle=angle)
    images, times = {}, {}
    for representation in ("Raystage", "Volume"):
        display.SetRepresentationType(representation)
        images[representation] = rt.screenshot(
            view, "%s/VsStock-%s-%s.png" % (args.temp, representation, name))
        times[representation] = rt.ms_per_frame(view)
    error = rt.rmse(images["Raystage"], images["Volume"])
    content = float(abs(images["Volume"] - [25.5, 25.5, 38.25]).mean())
    print("%s: RMSE Raystage vs Volume = %.3f/255 (image content %.1f/255); "
          "ms/frame Raystage %.1f, Volume %.1f (ratio %.2f)"
          % (name, error, content, times["Raystage"], times["Volume"],
             times["Raystage"] / times["Volume"]))
    if error >= 8.0 or content < 5.0:
        failed.append(name)
if failed:
    raise RuntimeError("Raystage differs from the stock Volume representation: %s" % failed)
print("PASSED")
