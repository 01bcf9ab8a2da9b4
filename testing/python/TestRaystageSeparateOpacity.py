"""pvpython: UseSeparateOpacityArray in the 'Raystage' representation against
ParaView's stock 'Volume' on the same view, camera, colour map and opacity
function (issue 9).

As in stock, the colour comes from the colour array (its component or
magnitude, as the colour map's vector mode says) and the opacity from the
opacity function read at the separate opacity array's component (or its
magnitude): ParaView's volume representation appends the two as a
2-component "<colour>_and_opacity" array and draws it as dependent
components (luminance-alpha). The opacity function's points span the opacity
array's range, as ParaView's editor shows it once the display is rescaled.

Cases: a scalar colour array with a scalar opacity array of another range;
a vector's magnitude coloured, opacity from a scalar; a vector's component
coloured, opacity from another vector's component; opacity from a vector's
magnitude. Each must be within 1/255 RMSE of stock; the image must have
content, and must differ from the image without the separate array (so the
opacity array is really read). Half of the cases set the array through the
Raystage group's copies (RaystageUseSeparateOpacityArray, ...), which must be
the display's properties both ways."""
from paraview.simple import *
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())

N = 40
producer = rt.programmable_volume(N, """
add("colour", [0.5 + 0.5 * x + 0.2 * numpy.sin(3 * y)])
add("density", [400 * numpy.maximum(0, 1.3 - r) * (0.75 + 0.25 * numpy.cos(6 * x)) - 50])
add("flow", [x + 1.5, numpy.sin(2 * y + z), numpy.cos(3 * x * z)])
add("shell", [0.3 * numpy.exp(-8 * (r - 0.7) ** 2), numpy.maximum(0, 1.2 - r), 0.2 * z])
""")
view = rt.make_view((300, 300))
rt.set_camera(view, [2.6, 2.0, 4.2], [0, 0, 0], angle=20)
display = Show(producer, view)


def opacity_range(array, component):
    info = producer.PointData[array]
    if component >= info.GetNumberOfComponents():
        return info.GetRange(-1)
    return info.GetRange(component)


def set_opacity_array(separate, opacity, opacity_component, prefix):
    """Through the display's properties (prefix "") or the Raystage group's
    copies ("Raystage"); the other set must follow."""
    display.SetPropertyWithName(prefix + "UseSeparateOpacityArray", separate)
    display.SetPropertyWithName(prefix + "OpacityArrayName", ["POINTS", opacity])
    display.SetPropertyWithName(prefix + "OpacityComponent", opacity_component)
    other = "" if prefix else "Raystage"
    values = [list(display.GetPropertyValue(p + name)) if name == "OpacityArrayName"
              else display.GetPropertyValue(p + name) for p in (prefix, other)
              for name in ("UseSeparateOpacityArray", "OpacityArrayName", "OpacityComponent")]
    if values[:3] != values[3:]:
        tied_failures.append("%s -> %s: %s" % (prefix or "display", other or "display", values))


def configure(colour, colour_component, opacity, opacity_component, separate, prefix=""):
    lut = rt.color_by(display, colour, colour_component)
    set_opacity_array(separate, opacity, opacity_component, prefix)
    display.RescaleTransferFunctionToDataRange(False, True)
    lut.ApplyPreset("Cool to Warm", True)
    lo, hi = opacity_range(opacity, opacity_component)
    pwf = GetOpacityTransferFunction(colour)
    # ParaView's rescale puts the opacity function over the opacity array's range.
    shown = (pwf.Points[0], pwf.Points[-4])
    if separate and (abs(shown[0] - lo) > 1e-6 * (hi - lo) or abs(shown[1] - hi) > 1e-6 * (hi - lo)):
        tied_failures.append("opacity function over %s after the rescale, not [%g, %g]"
                             % (shown, lo, hi))
    pwf.Points = [lo, 0.0, 0.5, 0.0, lo + 0.1 * (hi - lo), 0.0, 0.5, 0.0, hi, 1.0, 0.5, 0.0]
    return lo, hi


messages = vtkStringOutputWindow()


def screenshot_collecting_messages(path):
    """rt.screenshot with the warnings and errors of the render kept in `messages`."""
    original = vtkOutputWindow.GetInstance()
    original.Register(None)
    vtkOutputWindow.SetInstance(messages)
    try:
        return rt.screenshot(view, path, (300, 300))
    finally:
        vtkOutputWindow.SetInstance(original)
        original.UnRegister(None)


cases = [
    # name, colour array, colour component (None: magnitude), opacity array, its
    # component, set through the display ("") or the Raystage group ("Raystage")
    ("scalar-by-scalar", "colour", 0, "density", 0, ""),
    ("magnitude-by-scalar", "flow", None, "density", 0, "Raystage"),
    ("component-by-component", "flow", 1, "shell", 1, ""),
    ("scalar-by-magnitude", "colour", 0, "shell", 3, "Raystage"),
]
failed = []
tied_failures = []
for name, colour, colour_component, opacity, opacity_component, prefix in cases:
    lo, hi = configure(colour, colour_component, opacity, opacity_component, 1, prefix)
    images = {}
    for representation in ("Raystage", "Volume"):
        display.SetRepresentationType(representation)
        images[representation] = screenshot_collecting_messages(
            "%s/SeparateOpacity-%s-%s.png" % (args.temp, name, representation))
    # The same display without the separate array: the opacity must come from it.
    display.UseSeparateOpacityArray = 0
    display.SetRepresentationType("Raystage")
    without = rt.screenshot(
        view, "%s/SeparateOpacity-%s-without.png" % (args.temp, name), (300, 300))
    error = rt.rmse(images["Raystage"], images["Volume"])
    content = float(abs(images["Volume"] - [25.5, 25.5, 38.25]).mean())
    read = rt.rmse(images["Raystage"], without)
    print("%-24s RMSE Raystage vs Volume = %.3f/255 (content %.1f/255; opacity over "
          "[%.4g, %.4g]; without the separate array %.1f/255 away)"
          % (name, error, content, lo, hi, read))
    if error >= 1.0 or content < 2.0 or read < 2.0:
        failed.append(name)
# The separate array is read: no render may say it is not (nor that the colour
# array's count of components is not drawn: the combined array has two).
said = messages.GetOutput()
print("messages of the renders:\n" + said)
for wrong in ("UseSeparateOpacityArray", "draws 2 components"):
    if wrong in said:
        failed.append("a render warned: '%s'" % wrong)
if tied_failures:
    raise RuntimeError("the Raystage group's opacity array is not the display's: %s"
                       % tied_failures)
if failed:
    raise RuntimeError("Raystage's separate opacity array differs from stock Volume: %s" % failed)
print("PASSED")
