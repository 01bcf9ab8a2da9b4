"""The scene of python.TestRaystageMPIModes: a Wavelet of uneven extent (64 x 59
x 62 points, so ranks get pieces of different sizes) rendered with the Raystage
representation in every compositing mode, and DVR lit (Lambert, reading
gradients across the pieces' shared faces) and pre-integrated. Run by pvbatch,
serially or under mpiexec; writes <out>/<case>-<ranks>.png."""
import sys

from paraview.simple import ColorBy, GetOpacityTransferFunction, Show, Wavelet
from paraview import servermanager

import raystage_testing as rt

COMPOSITING = ["DVR", "MIP", "MinIP", "Average", "Additive", "ISO", "FirstHitPoint",
               "FirstHitNormal", "MIDA"]
# (name, compositing, classification, shading)
CASES = [(name, mode, 1, 0) for mode, name in enumerate(COMPOSITING)] + [
    ("DVR-Lambert", 0, 1, 1), ("DVR-PreIntegrated", 0, 3, 0)]


def main():
    args = rt.parse_args()
    out = sys.argv[sys.argv.index("--out") + 1]
    rt.load_raystage(args, globals())
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    view = rt.make_view((256, 256))
    # FXAA smooths each rank's image before compositing but the serial image
    # after: silhouettes differ by ParaView's doing, not the mapper's.
    view.UseFXAA = 0
    wavelet = Wavelet(WholeExtent=[-30, 33, -27, 31, -29, 32])
    display = Show(wavelet, view)
    display.SetRepresentationType("Raystage")
    ColorBy(display, ("POINTS", "RTData"))
    GetOpacityTransferFunction("RTData").Points = [
        37.35, 0, 0.5, 0, 150, 0.02, 0.5, 0, 276.8, 0.25, 0.5, 0]
    display.RaystageIsosurfaceValues = [120, 180, 230]
    rt.set_camera(view, [90, 60, 120])
    for name, compositing, classification, shading in CASES:
        display.CompositingMode = compositing
        display.ClassificationMode = classification
        display.ShadingMode = shading
        rt.screenshot(view, "%s/%s-%d.png" % (out, name, ranks), (256, 256))
    print("ranks %d: %d images" % (ranks, len(CASES)))


if __name__ == "__main__":
    main()
