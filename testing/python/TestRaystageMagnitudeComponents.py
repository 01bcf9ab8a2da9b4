"""pvpython (issue 24): a 4-component unsigned char array at ParaView's
defaults (Map Scalars on, coloured by Magnitude), Raystage beside the stock
Volume representation in one view.

ParaView gives both IndependentComponents on and the colour map's vector mode
Magnitude (vtkImageVolumeRepresentation::UpdateMapperParameters); the stock
vtkSmartVolumeMapper computes the magnitude with vtkImageMagnitude, whose
output keeps the array's type: past 255 it wraps, in rings where the magnitude
crosses 256. Raystage draws the magnitude itself, the values the colour map's
range (about 219 to 340 here) is of. Checked:

- Raystage's image of the 4 components equals Raystage's and stock's images
  of the magnitude as a float array (within 2/255);
- stock's image of the 4 components equals stock's image of the magnitude
  wrapped to unsigned char (within 2/255), and differs from the true one: the
  reason Raystage differs from stock;
- the display warns once, over several renders, that Raystage draws the true
  magnitude and Volume wraps it; an array whose magnitude stays below 256 gives
  no warning (and there Raystage and stock agree within 2/255).
"""
from paraview.simple import *
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())
SIZE = (300, 300)
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


producer = rt.programmable_volume(40, """
def magnitude(columns):
    return numpy.sqrt(sum(c.astype(numpy.float64) ** 2 for c in columns))
shell = numpy.maximum(0, 1 - r) * (0.75 + 0.25 * numpy.cos(6 * x))
big = [numpy.round(250 * f) for f in (0.2 + 0.1 * x, 0.3 + 0.1 * y, 0.9 + 0.05 * z, shell)]
small = [numpy.round(120 * f) for f in (0.2 + 0.1 * x, 0.3 + 0.1 * y, 0.9 + 0.05 * z, shell)]
add("rgba", big, numpy.uint8)
add("magnitude", [magnitude(big)], numpy.float32)
add("wrapped", [numpy.mod(numpy.floor(magnitude(big)), 256)], numpy.uint8)
add("small", small, numpy.uint8)
add("small_magnitude", [magnitude(small)], numpy.float32)
""")
view = rt.make_view(SIZE)
rt.set_camera(view, [2.6, 2.0, 4.2], [0, 0, 0], angle=20)
display = Show(producer, view)


def render(representation, array, colours_of, name):
    """The display coloured by `array` (Magnitude) with the colour map and opacity
    function of `colours_of` over its magnitude range; returns image and output."""
    window = vtkStringOutputWindow()
    ColorBy(display, ("POINTS", array))
    lut = GetColorTransferFunction(array)
    lut.VectorMode = "Magnitude"
    lo, hi = producer.PointData[colours_of].GetRange(-1)
    lut.ApplyPreset("Cool to Warm", True)
    lut.RescaleTransferFunction(lo, hi)
    GetOpacityTransferFunction(array).Points = [lo, 0.0, 0.5, 0.0, hi, 1.0, 0.5, 0.0]
    display.SetRepresentationType(representation)
    original = vtkOutputWindow.GetInstance()
    original.Register(None)
    vtkOutputWindow.SetInstance(window)
    try:
        image = None
        for i in range(3):
            image = rt.screenshot(view, "%s/Magnitude-%s-%s.png" % (args.temp, name, representation),
                                  SIZE)
    finally:
        vtkOutputWindow.SetInstance(original)
        original.UnRegister(None)
    return image, window.GetOutput()


raystage, said = render("Raystage", "rgba", "magnitude", "rgba")
stock, _ = render("Volume", "rgba", "magnitude", "rgba")
true_raystage, _ = render("Raystage", "magnitude", "magnitude", "magnitude")
true_stock, _ = render("Volume", "magnitude", "magnitude", "magnitude")
wrapped_stock, _ = render("Volume", "wrapped", "magnitude", "wrapped")
pairs = {"Raystage(rgba) vs Raystage(float magnitude)": rt.rmse(raystage, true_raystage),
         "Raystage(rgba) vs Volume(float magnitude)": rt.rmse(raystage, true_stock),
         "Volume(rgba) vs Volume(uint8 wrapped magnitude)": rt.rmse(stock, wrapped_stock),
         "Volume(rgba) vs Volume(float magnitude)": rt.rmse(stock, true_stock),
         "Raystage(rgba) vs Volume(rgba)": rt.rmse(raystage, stock)}
for name, error in pairs.items():
    print("%-50s RMSE %.3f/255" % (name, error))
check(pairs["Raystage(rgba) vs Raystage(float magnitude)"] < 2.0 and
      pairs["Raystage(rgba) vs Volume(float magnitude)"] < 2.0, "Raystage draws the magnitude")
check(pairs["Volume(rgba) vs Volume(uint8 wrapped magnitude)"] < 2.0 and
      pairs["Volume(rgba) vs Volume(float magnitude)"] > 5.0,
      "stock draws the magnitude wrapped to unsigned char")
print("Raystage's output over 3 renders:\n" + said.strip())
check(said.count("Raystage draws the magnitude of the 4-component unsigned char array") == 1,
      "the display warns once that Volume wraps the magnitude")
small_raystage, quiet = render("Raystage", "small", "small_magnitude", "small")
small_stock, _ = render("Volume", "small", "small_magnitude", "small")
check("draws the magnitude" not in quiet, "no warning where the magnitude stays below 256")
check(rt.rmse(small_raystage, small_stock) < 2.0,
      "below 256 Raystage and stock agree (RMSE %.3f)" % rt.rmse(small_raystage, small_stock))
if failures:
    raise RuntimeError("; ".join(failures))
print("PASSED")
