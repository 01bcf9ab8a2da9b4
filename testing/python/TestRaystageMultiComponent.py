"""pvpython: multi-component arrays in the 'Raystage' representation against
ParaView's stock 'Volume' on the same view, camera and colour map (issue 9):

- a 4-component unsigned char array with Map Scalars off: direct RGBA
  (colour = components 0-2, opacity = the opacity function of component 3);
- a 2-component float array with Map Scalars off, and with Map Scalars on and
  Multi Components Mapping on: luminance-alpha (colour map of component 0,
  opacity function of component 1);
- a 3-component array with Map Scalars on, coloured by its component 1:
  independent components (ParaView gives the selected component the colour
  map and opacity function, weight 1, and the others weight 0). Stock reads
  that component's opacity with the property's unit distance of component 1,
  which ParaView leaves at 1 (the display's ScalarOpacityUnitDistance is
  component 0's): compared at unit distance 1, and stock's image at the
  default unit distance checked to be the same (Raystage uses the display's);
- Map Scalars on (magnitude) still draws the magnitude, as before.

Each must be within 2/255 RMSE of stock."""
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())

N = 40
producer = rt.programmable_volume(N, """
fields = [0.5 + 0.5 * x, 0.5 + 0.5 * numpy.sin(2 * y + z), 0.5 + 0.5 * numpy.cos(3 * x * z),
          numpy.maximum(0, 1 - r) * (0.75 + 0.25 * numpy.cos(6 * x))]
add("rgba", [numpy.round(250 * f) for f in fields], numpy.uint8)
add("la", [3 * fields[0] + 100, 3 * fields[3] + 100], numpy.float32)
add("vec", [10 * fields[0] + 2, 10 * fields[3] + 2, 10 * fields[2] + 2], numpy.float32)
""")
view = rt.make_view((300, 300))
rt.set_camera(view, [2.6, 2.0, 4.2], [0, 0, 0], angle=20)
display = Show(producer, view)
default_unit_distance = display.ScalarOpacityUnitDistance


def configure(array, map_scalars, multi_mapping, component=None, unit_distance=None):
    lut = rt.color_by(display, array, component)
    display.RescaleTransferFunctionToDataRange(False, True)
    lut.ApplyPreset("Cool to Warm", True)
    lo, hi = lut.RGBPoints[0], lut.RGBPoints[-4]
    info = producer.PointData[array]
    if not map_scalars or multi_mapping:
        # Dependent components: the opacity function is read with the last component.
        lo, hi = info.GetRange(info.GetNumberOfComponents() - 1)
    start, top = (lo, 1.0) if not map_scalars or multi_mapping else (lo + 0.25 * (hi - lo), 0.7)
    GetOpacityTransferFunction(array).Points = [lo, 0.0, 0.5, 0.0, start, 0.0, 0.5, 0.0,
                                                hi, top, 0.5, 0.0]
    display.MapScalars = map_scalars
    display.MultiComponentsMapping = multi_mapping
    display.ScalarOpacityUnitDistance = unit_distance or default_unit_distance


cases = [
    ("rgba-mapscalars-off", "rgba", 0, 0, None),
    ("la-mapscalars-off", "la", 0, 0, None),
    ("la-multicomponents-mapping", "la", 1, 1, None),
    ("vec-component-1", "vec", 1, 0, 1, 1.0),
    ("vec-component-1-default-unit", "vec", 1, 0, 1),
    ("vec-magnitude", "vec", 1, 0, None),
]
failed = []
for name, array, map_scalars, multi_mapping, component, *unit in cases:
    configure(array, map_scalars, multi_mapping, component, *unit)
    images = {}
    for representation in ("Raystage", "Volume"):
        display.SetRepresentationType(representation)
        images[representation] = rt.screenshot(
            view, "%s/MultiComponent-%s-%s.png" % (args.temp, name, representation), (300, 300))
    error = rt.rmse(images["Raystage"], images["Volume"])
    content = float(abs(images["Volume"] - [25.5, 25.5, 38.25]).mean())
    print("%-28s RMSE Raystage vs Volume = %.3f/255 (image content %.1f/255)"
          % (name, error, content))
    if name.endswith("default-unit"):
        # Stock reads component k's opacity with the property's unit distance of
        # component k, which ParaView never sets (1): the display's is ignored.
        # Raystage uses the display's. Stock's image is the one at unit distance 1.
        ignored = rt.rmse(images["Volume"], stock_at_unit_distance_1)
        print("%-28s stock at the default unit distance vs at 1: RMSE %.3f/255 "
              "(stock ignores it for component %d)" % (name, ignored, component))
        if ignored >= 2.0:
            failed.append(name)
        continue
    stock_at_unit_distance_1 = images["Volume"]
    if error >= 2.0 or content < 2.0:
        failed.append(name)
if failed:
    raise RuntimeError("Raystage differs from the stock Volume representation: %s" % failed)
print("PASSED")
