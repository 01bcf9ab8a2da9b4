"""pvpython (issue 24, item 1): the colour map's 2D switch and Raystage's
ClassificationMode are one setting for every display that shares the colour map.

A split view: a Wavelet shown as Raystage in the left view and as stock Volume in
the right one, both coloured by RTData (one colour map, one 2D transfer function
with a box). The colour map editor's "Use 2D transfer function" checkbox sets the
lookup table's Use2DTransferFunction and the active display's UseTransfer2D; each
step below does what it does (or what a script does) and checks that every
display of the colour map (and a second, hidden Raystage display in the right
view) follows, and that Raystage draws what stock Volume draws (RMSE over the
pixels either covers):

1. tick with the Volume display active: Raystage turns TransferFunction2D;
2. clear it there: Raystage turns TransferFunction1D;
3. Raystage's ClassificationMode set to TransferFunction2D by hand: the switch
   (and the Volume display) turn 2D;
4. the tick cleared with the Volume display active: Raystage leaves the box;
5. tick with the Raystage display active: the Volume display turns 2D;
6. the lookup table's switch alone turned off (a script): every display is 1D;
7. the switch on, a new display coloured by the colour map turns 2D.

Before this was fixed Raystage ignored the checkbox in another view (step 1) and
kept the box after it was cleared (step 4)."""
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())

SIZE = (300, 300)
TOLERANCE = 3.0  # RMSE (1/255) over the covered pixels, Raystage against Volume

wavelet = Wavelet(WholeExtent=[-31, 32, -31, 32, -31, 32])
left, right = rt.make_view(SIZE), rt.make_view(SIZE)
layout = CreateLayout("split")
layout.SplitHorizontal(0, 0.5)
AssignViewToLayout(view=left, layout=layout, hint=1)
AssignViewToLayout(view=right, layout=layout, hint=2)

raystage = Show(wavelet, left)
raystage.SetRepresentationType("Raystage")
ColorBy(raystage, ("POINTS", "RTData"))
volume = Show(wavelet, right)
volume.SetRepresentationType("Volume")
ColorBy(volume, ("POINTS", "RTData"))
# The same colour map in one view: a second Raystage display, hidden.
small = Wavelet(WholeExtent=[-8, 8, -8, 8, -8, 8])
other = Show(small, right)
other.SetRepresentationType("Raystage")
ColorBy(other, ("POINTS", "RTData"))
Hide(small, right)

lut = GetColorTransferFunction("RTData")
volume.RescaleTransferFunctionToDataRange(True)
lut.ApplyPreset("Cool to Warm", True)
GetOpacityTransferFunction("RTData").Points = [37.35, 0.0, 0.5, 0.0, 150.0, 0.02, 0.5, 0.0,
                                              276.83, 0.25, 0.5, 0.0]
tf2d = GetTransferFunction2D("RTData")
tf2d.Range = [37.35, 276.83, 0.0, 1.0]
tf2d.OutputDimensions = [256, 256]
# x, y, width, height (editor units: value, normalised gradient), r, g, b, a
tf2d.Boxes = [120.0, 0.0, 140.0, 0.6, 1.0, 0.2, 0.1, 0.4]
for view in (left, right):
    Render(view)  # the first render resets the camera: set it after
    rt.set_camera(view, [90, 60, 120], [0, 0, 0], angle=30)

failures = []


def expect(what, actual, wanted):
    ok = actual == wanted
    print("  %-44s %-20s %s" % (what, actual, "ok" if ok else "FAILED (want %s)" % wanted))
    if not ok:
        failures.append(what)


def compare_images(step):
    a = rt.screenshot(left, "%s/Switch-%s-Raystage.png" % (args.temp, step), SIZE)
    b = rt.screenshot(right, "%s/Switch-%s-Volume.png" % (args.temp, step), SIZE)
    error, covered, red_a, red_b = rt.covered_rmse(a, b)
    ok = covered > 0.05 and error < TOLERANCE
    print("  image: %.1f%% covered, RMSE Raystage vs Volume %.3f/255 over it (mean red %.1f vs "
          "%.1f) %s" % (100 * covered, error, red_a, red_b, "ok" if ok else "FAILED"))
    if not ok:
        failures.append("%s: image" % step)


def check(step, use2d):
    print("%s:" % step)
    mode = "TransferFunction2D" if use2d else "TransferFunction1D"
    expect("Raystage ClassificationMode", raystage.ClassificationMode, mode)
    expect("hidden Raystage ClassificationMode (one view)", other.ClassificationMode, mode)
    expect("Raystage UseTransfer2D", raystage.UseTransfer2D, int(use2d))
    expect("Volume UseTransfer2D", volume.UseTransfer2D, int(use2d))
    expect("colour map Use2DTransferFunction", lut.Use2DTransferFunction, int(use2d))
    compare_images(step)


def tick(display, on):
    """What the colour map editor's checkbox does with `display` active."""
    SetActiveView(left if display is raystage else right)
    SetActiveSource(wavelet)
    display.UseTransfer2D = int(on)
    lut.Use2DTransferFunction = int(on)


check("0 start", False)
tick(volume, True)
check("1 ticked, Volume active", True)
tick(volume, False)
check("2 cleared, Volume active", False)
raystage.ClassificationMode = "TransferFunction2D"
check("3 Raystage TransferFunction2D by hand", True)
tick(volume, False)
check("4 cleared, Volume active", False)
tick(raystage, True)
check("5 ticked, Raystage active", True)
lut.Use2DTransferFunction = 0
check("6 the colour map's switch off alone", False)

# 7: a display coloured by a colour map whose switch is on turns 2D with it.
lut.Use2DTransferFunction = 1
late = Show(Wavelet(WholeExtent=[-4, 4, -4, 4, -4, 4]), right)
late.SetRepresentationType("Raystage")
ColorBy(late, ("POINTS", "RTData"))
Hide(late.Input, right)
print("7 a display coloured later, the switch on:")
expect("its UseTransfer2D", late.UseTransfer2D, 1)
expect("its ClassificationMode", late.ClassificationMode, "TransferFunction2D")
check("7 the others", True)

if failures:
    raise RuntimeError("the 2D switch and Raystage's classification came apart: %s" % failures)
print("PASSED")
