"""pvpython (issue 24, item 2): a box of the 2D transfer-function editor draws in
Raystage as in stock Volume, in one view.

Generated volumes (a smooth field on [-1, 1]^3 at 64^3 and 40^3, the second's
spacing 1.6 times longer along z), coloured by their array with ParaView's default unit
distance, one 2D box from the editor (TransferFunction2D Boxes) and the 2D
switch on; the display is rendered as Volume and as Raystage in the same view
and camera. Stock Volume takes a texel's alpha at each of its samples (it does
not correct a 2D function's opacity), at the still-render sample distance of
vtkSmartVolumeMapper (SpacingAdjustedSampleDistance: it depends on the volume's
size), so its box's alpha is the opacity over that length; Raystage reads it
per the same length (vtkRaystageMapper::OPACITY_PER_STOCK_SAMPLE) and converges
to it. Before, Raystage read it per the unit distance and drew the box fainter
(mean red 208 against 239 here on the Wavelet, RMSE 31/255).

Pass: over the pixels either image covers, RMSE < 3/255 and the mean red within
2% for each volume; with the switch off (1D) the two agree as well."""
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())

SIZE = (300, 300)
VOLUMES = {
    "smooth 64^3": (64, 1.0),
    "smooth 40^3 stretched": (40, 1.6),
}
failures = []


def compare(name, display, view, tag):
    images = {}
    for representation in ("Volume", "Raystage"):
        display.SetRepresentationType(representation)
        images[representation] = rt.screenshot(
            view, "%s/Tf2dVsVolume-%s-%s-%s.png" % (args.temp, tag, representation,
                                                    name.split()[1]), SIZE)
    error, covered, red_raystage, red_volume = rt.covered_rmse(images["Raystage"],
                                                               images["Volume"])
    ok = covered > 0.05 and error < 3.0 and abs(red_raystage - red_volume) <= 0.02 * red_volume
    print("%s, %s: %.1f%% covered, RMSE Raystage vs Volume %.3f/255, mean red %.1f vs %.1f %s"
          % (name, tag, 100 * covered, error, red_raystage, red_volume,
             "ok" if ok else "FAILED"))
    if not ok:
        failures.append("%s %s" % (name, tag))


def run(name, n, stretch):
    source = rt.programmable_volume(
        n, "add('f%d', [numpy.sin(2.5 * x + 0.5) * numpy.cos(2 * y) + 0.6 * z * z])\n"
        "out.SetSpacing(2.0 / (n - 1), 2.0 / (n - 1), %g * 2.0 / (n - 1))" % (n, stretch))
    view = rt.make_view(SIZE)
    display = Show(source, view)
    display.SetRepresentationType("Volume")
    array = "f%d" % n
    ColorBy(display, ("POINTS", array))
    display.RescaleTransferFunctionToDataRange(True)
    lut = GetColorTransferFunction(array)
    lo, hi = lut.RGBPoints[0], lut.RGBPoints[-4]
    GetOpacityTransferFunction(array).Points = [lo, 0.0, 0.5, 0.0, hi, 0.3, 0.5, 0.0]
    tf2d = GetTransferFunction2D(array)
    tf2d.Range = [lo, hi, 0.0, 1.0]
    tf2d.OutputDimensions = [256, 256]
    tf2d.Boxes = [lo + 0.4 * (hi - lo), 0.05, 0.55 * (hi - lo), 0.5, 1.0, 0.25, 0.1, 0.35]
    Render(view)
    rt.set_camera(view, [2.6, 1.8, 3.4], [0, 0, 0], angle=30)
    view.ResetCamera(False)
    compare(name, display, view, "1D")
    display.UseTransfer2D = 1
    lut.Use2DTransferFunction = 1
    compare(name, display, view, "2D box")
    print("  unit distance %.4f (Raystage now reads the box per the stock sample distance)"
          % display.ScalarOpacityUnitDistance)
    Delete(display)
    Delete(source)
    Delete(view)


for name, (n, stretch) in VOLUMES.items():
    run(name, n, stretch)
if failures:
    raise RuntimeError("Raystage's 2D box differs from stock Volume: %s" % failures)
print("PASSED")
