"""The scene of python.TestRaystageMPIModes: a Wavelet of uneven extent (64 x 59
x 62 points, so ranks get pieces of different sizes) rendered with the Raystage
representation in every compositing mode, and DVR lit (Lambert, reading
gradients across the pieces' shared faces) and pre-integrated; then the same
volume from a file only rank 0 reads (the other ranks have nothing to render). Run by pvbatch,
serially or under mpiexec; writes <out>/<case>-<ranks>.png."""
import sys

from paraview.simple import (ColorBy, GetOpacityTransferFunction, Hide, LegacyVTKReader, SaveData,
                             Show, Wavelet)
from paraview import servermanager

import raystage_testing as rt

COMPOSITING = ["DVR", "MIP", "MinIP", "Average", "Additive", "ISO", "FirstHitPoint",
               "FirstHitNormal", "MIDA"]
# (name, compositing, classification, shading)
CASES = [(name, mode, 1, 0) for mode, name in enumerate(COMPOSITING)] + [
    ("DVR-Lambert", 0, 1, 1), ("DVR-PreIntegrated", 0, 3, 0)]
# (name, compositing) of the volume read by rank 0 alone
READER_CASES = [("SerialReader-DVR", 0), ("SerialReader-MIP", 1), ("SerialReader-MIDA", 8)]


def main():
    args, out, ranks, view = rt.start_scene(globals())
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
    print_texture_bytes(display, ranks)
    render_serial_reader(view, wavelet, display, out, ranks)
    print("ranks %d: %d images" % (ranks, len(CASES) + len(READER_CASES)))


def print_texture_bytes(display, ranks):
    """The volume texture bytes of the last render over all ranks and on the
    largest rank (the mapper's frame statistics), for the test to check that
    each rank holds about its share."""
    display.UpdatePropertyInformation()
    stats = dict(line.split("=", 1) for line in
                 display.GetPropertyValue("FrameStatistics").splitlines() if "=" in line)
    print("TEXTURE ranks=%d all=%s largest=%s" % (ranks, stats.get("TextureBytesAllRanks", "-1"),
                                                  stats.get("TextureBytesLargestRank", "-1")))


def render_serial_reader(view, wavelet, display, out, ranks):
    """The same volume from a legacy .vtk file, which only rank 0 reads: the
    other ranks have no data and never render it, so nothing may wait for them."""
    path = "%s/raystage-modes-wavelet.vtk" % out
    if ranks == 1:
        SaveData(path, proxy=wavelet)
    Hide(wavelet, view)
    reader = LegacyVTKReader(FileNames=[path])
    shown = Show(reader, view)
    shown.SetRepresentationType("Raystage")
    ColorBy(shown, ("POINTS", "RTData"))
    shown.RaystageIsosurfaceValues = [120, 180, 230]
    for name, compositing in READER_CASES:
        shown.CompositingMode = compositing
        rt.screenshot(view, "%s/%s-%d.png" % (out, name, ranks), (256, 256))


if __name__ == "__main__":
    main()
