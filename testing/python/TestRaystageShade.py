"""pvpython: ParaView's Shade on the 'Raystage' representation (issue 21).

With Shade ticked (and Raystage's ShadingMode None), Raystage lights the volume
with VTK's stock model, as ParaView's stock 'Volume' does in the same view
(ParaView's light kit): RMSE Raystage vs Volume <= 2/255 on a blob field with
ParaView's default material (Specular 0) and with Specular 0.5, Diffuse 0.6,
Ambient 0.2 (which changes Raystage's image: the material is read).
Shade so honoured is not reported; Shade with ShadingMode Phong (Raystage's
own model in its place) still is, once. Prints the figures."""
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())
SIZE = (400, 400)

producer = rt.programmable_volume(64, """
blobs = sum(numpy.exp(-((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) / w)
            for cx, cy, cz, w in ((-0.3, -0.1, 0.0, 0.35), (0.4, 0.3, 0.15, 0.12),
                                  (0.1, -0.5, -0.25, 0.08), (-0.25, 0.5, -0.2, 0.05)))
add("blobs", [blobs])
""")
view = rt.make_view(SIZE)
display = Show(producer, view)
ColorBy(display, ("POINTS", "blobs"))
display.SetRepresentationType("Volume")
display.RescaleTransferFunctionToDataRange(True)
GetColorTransferFunction("blobs").ApplyPreset("Cool to Warm", True)
GetOpacityTransferFunction("blobs").Points = [0.0, 0.0, 0.5, 0.0, 0.3, 0.0, 0.5, 0.0,
                                              0.45, 0.7, 0.5, 0.0, 1.3, 0.9, 0.5, 0.0]
display.ScalarOpacityUnitDistance = 2.0 / 63
rt.set_camera(view, [2.2, 1.6, 3.6], [0, 0, 0], angle=30)
failed = []




def compare(name):
    images = {}
    for representation in ("Raystage", "Volume"):
        display.SetRepresentationType(representation)
        images[representation] = rt.screenshot(
            view, "%s/Shade-%s-%s.png" % (args.temp, representation, name), SIZE)
    error = rt.rmse(images["Raystage"], images["Volume"])
    content = float(abs(images["Volume"] - [25.5, 25.5, 38.25]).mean())
    print("%s: RMSE Raystage vs Volume = %.3f/255 (image content %.1f/255)"
          % (name, error, content))
    if error > 2.0 or content < 5.0:
        failed.append(name)
    return images


display.Shade = 1
print("lights: ParaView's light kit (UseLight %s)" % view.UseLight)
default = compare("shade-default-material")
display.Specular = 0.5
display.SpecularPower = 30.0
display.Ambient = 0.2  # times the lights' ambient colours: the light kit's are black
display.Diffuse = 0.6
lit = compare("shade-specular")
material = rt.rmse(lit["Raystage"], default["Raystage"])
print("Raystage Specular 0.5, Diffuse 0.6 vs the default material: RMSE %.3f/255" % material)
if material < 2.0:
    failed.append("the material changes nothing")
display.Shade = 0
unlit = compare("no-shade")["Raystage"]
change = rt.rmse(lit["Raystage"], unlit)
print("Raystage lit vs unlit: RMSE %.3f/255" % change)
if change < 5.0:
    failed.append("Shade changes nothing")

display.SetRepresentationType("Raystage")
display.Shade = 1
messages = rt.Messages()
messages.render(view)
honoured = messages.count("Shade is ignored")
print("Shade with ShadingMode None: 'Shade is ignored' reported %d times" % honoured)
if honoured != 0:
    failed.append("Shade is reported as ignored although it lights the volume")
display.ShadingMode = "Phong"
messages.render(view)
overridden = messages.count("Shade is ignored")
print("Shade with ShadingMode Phong: 'Shade is ignored' reported %d times" % overridden)
if overridden != 1:
    failed.append("Shade under ShadingMode Phong is not reported once")
print("messages:\n" + messages.window.GetOutput())
if failed:
    raise RuntimeError("Raystage's Shade differs from the stock Volume: %s" % failed)
print("PASSED")
