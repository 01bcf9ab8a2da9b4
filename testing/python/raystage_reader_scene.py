"""The scene of python.TestRaystageMPIReaderPieces: volumes read from .vti files
by ParaView's XMLImageDataReader, which the pipeline splits into pieces (with
the ghost layers the representation asks for, none by default). A generated
Marschner-Lobb volume of uneven extent, written here with
vtkXMLImageDataWriter, in every compositing mode of Raystage and every blend
mode of stock Volume; and ../shared/data volumes where present. Run by pvbatch
(serially or under mpiexec) or by a pvpython client of a pvserver; writes
<out>/<case>-<ranks>.png."""
import math
import os
import sys

from paraview.simple import (ColorBy, GetColorTransferFunction, GetOpacityTransferFunction, Hide,
                             Render, Show, XMLImageDataReader)

import raystage_testing as rt

COMPOSITING = ["DVR", "MIP", "MinIP", "Average", "Additive", "ISO", "FirstHitPoint",
               "FirstHitNormal", "MIDA"]
# Raystage cases: (name, compositing, shading); 1 is Lambert (gradients at the seams).
RAYSTAGE_CASES = [(name, mode, 0) for mode, name in enumerate(COMPOSITING)] + [
    ("DVR-Lambert", 0, 1)]
# Stock Volume's blend modes (ParaView 5.11 offers no other for images): (name, blend, shade).
STOCK_CASES = [("Stock-Composite", "Composite", 0), ("Stock-Shaded", "Composite", 1),
               ("Stock-Isosurface", "Isosurface", 0)]
# Shared volumes (name, file, array, opacity points as fractions of the range).
SHARED = [("neghip", "neghip.vti", "SLCImage"), ("bolt", "bolt.vti", "SLCImage")]
SHARED_MODES = ["DVR", "MIP", "ISO", "FirstHitNormal", "MIDA"]
SIZE = (256, 256)
# Cases timed (ms/frame, median of 3 still renders) on the generated volume.
TIMED = ("DVR", "ISO", "MIP")
# 67 x 58 x 61 points: uneven pieces on 2, 3 and 4 ranks.
ML_DIMENSIONS = (67, 58, 61)


def write_marschner_lobb(path):
    """A float Marschner-Lobb volume over [-1, 1]^3 (spacing uneven per axis), as .vti."""
    import numpy
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    nx, ny, nz = ML_DIMENSIONS
    z, y, x = numpy.meshgrid(numpy.linspace(-1, 1, nz), numpy.linspace(-1, 1, ny),
                             numpy.linspace(-1, 1, nx), indexing="ij")
    radius = numpy.sqrt(x * x + y * y)
    rho = numpy.cos(2.0 * math.pi * 6.0 * numpy.cos(math.pi * radius / 2.0))
    values = (1.0 - numpy.sin(math.pi * z / 2.0) + 0.25 * (1.0 + rho)) / 2.5
    image = vtkImageData()
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(2.0 / (nx - 1), 2.0 / (ny - 1), 2.0 / (nz - 1))
    image.SetOrigin(-1, -1, -1)
    array = numpy_to_vtk(numpy.ascontiguousarray(values.ravel().astype(numpy.float32)), deep=1)
    array.SetName("ML")
    image.GetPointData().SetScalars(array)
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


def show(reader, view, array, data_range, representation, camera):
    """The reader shown as `representation` seen from camera (position, focal point),
    coloured by `array` over data_range with an opacity ramp that leaves the low third
    clear."""
    display = Show(reader, view)
    Render(view)  # the view's first render resets its camera
    rt.set_camera(view, camera[0], camera[1])
    display.SetRepresentationType(representation)
    ColorBy(display, ("POINTS", array))
    low, high = data_range
    lut = GetColorTransferFunction(array)
    lut.RescaleTransferFunction(low, high)
    span = high - low
    GetOpacityTransferFunction(array).Points = [
        low, 0.0, 0.5, 0.0, low + 0.35 * span, 0.0, 0.5, 0.0, low + 0.6 * span, 0.05, 0.5, 0.0,
        high, 0.35, 0.5, 0.0]
    return display


def isovalues(data_range):
    low, high = data_range
    return [low + f * (high - low) for f in (0.45, 0.6, 0.75)]


def render_raystage(view, reader, array, data_range, camera, prefix, suffix, cases):
    display = show(reader, view, array, data_range, "Raystage", camera)
    display.RaystageIsosurfaceValues = isovalues(data_range)
    names = []
    for name, compositing, shading in cases:
        display.CompositingMode = compositing
        display.ShadingMode = shading
        rt.screenshot(view, "%s%s-%s.png" % (prefix, name, suffix), SIZE)
        names.append(prefix.rsplit("/", 1)[-1] + name)
        if name in TIMED and prefix.endswith("/ML-"):
            print("MS %s %s %.1f" % (suffix, name, rt.ms_per_frame(view, 3)))
    Hide(reader, view)
    return names


def render_stock(view, reader, array, data_range, camera, prefix, suffix):
    display = show(reader, view, array, data_range, "Volume", camera)
    display.IsosurfaceValues = isovalues(data_range)
    names = []
    for name, blend, shade in STOCK_CASES:
        display.BlendMode = blend
        display.Shade = shade
        rt.screenshot(view, "%s%s-%s.png" % (prefix, name, suffix), SIZE)
        names.append(prefix.rsplit("/", 1)[-1] + name)
    Hide(reader, view)
    return names


def render_ml(view, out, suffix, stock):
    """The generated volume (written once, by the first run) in every case."""
    path = os.path.join(out, "raystage-reader-ml.vti")
    if not os.path.exists(path):
        write_marschner_lobb(path)
    reader = XMLImageDataReader(FileName=[path])
    camera = ([2.5, 1.7, 3.5], [0, 0, 0])
    names = render_raystage(view, reader, "ML", (0.0, 1.0), camera, out + "/ML-", suffix,
                            RAYSTAGE_CASES)
    if stock:
        names += render_stock(view, reader, "ML", (0.0, 1.0), camera, out + "/ML-", suffix)
    return names


def render_shared(view, out, suffix, source, name, array, stock):
    """A ../shared/data volume in SHARED_MODES (and stock's modes), seen obliquely."""
    shared = XMLImageDataReader(FileName=[source])
    shared.UpdatePipeline()
    box = shared.GetDataInformation().GetBounds()
    center = [0.5 * (box[0] + box[1]), 0.5 * (box[2] + box[3]), 0.5 * (box[4] + box[5])]
    size = max(box[1] - box[0], box[3] - box[2], box[5] - box[4])
    camera = ([center[0] + 1.1 * size, center[1] + 0.8 * size, center[2] + 1.6 * size], center)
    cases = [(m, COMPOSITING.index(m), 0) for m in SHARED_MODES]
    prefix = "%s/%s-" % (out, name)
    names = render_raystage(view, shared, array, (0.0, 255.0), camera, prefix, suffix, cases)
    if stock:
        names += render_stock(view, shared, array, (0.0, 255.0), camera, prefix, suffix)
    return names


def render_all(view, out, suffix, shared_folder, stock=True):
    """Every case on `view`; images <out>/<case>-<suffix>.png. Returns the case names."""
    names = render_ml(view, out, suffix, stock)
    for name, filename, array in SHARED:
        source = os.path.join(shared_folder, filename) if shared_folder else ""
        if os.path.exists(source):
            names += render_shared(view, out, suffix, source, name, array, stock)
        else:
            print("skipped (absent): %s" % (source or filename))
    return names


def shared_data_folder():
    """../shared/data beside the checkout, or '' where it is absent."""
    here = os.path.dirname(os.path.abspath(__file__))
    folder = os.path.normpath(os.path.join(here, "..", "..", "..", "shared", "data"))
    return folder if os.path.isdir(folder) else ""


def connect_client(args, port):
    """As a pvpython client: connects to the pvserver on `port`, loads the plugin on
    both sides; returns the server's number of ranks and a view without FXAA."""
    from paraview.simple import Connect, LoadPlugin
    partitions = Connect("localhost", port).GetNumberOfDataPartitions()
    LoadPlugin(args.plugin, remote=True, ns=globals())
    LoadPlugin(args.plugin, remote=False, ns=globals())
    view = rt.make_view(SIZE)
    view.UseFXAA = 0
    return partitions, view


def main():
    if "--connect" in sys.argv:
        args = rt.parse_args()
        out = sys.argv[sys.argv.index("--out") + 1]
        ranks, view = connect_client(args, int(sys.argv[sys.argv.index("--connect") + 1]))
        suffix = "pvserver%d" % ranks
    else:
        args, out, ranks, view = rt.start_scene(globals(), SIZE)
        suffix = str(ranks)
    names = render_all(view, out, suffix, shared_data_folder())
    print("CASES " + " ".join(names))
    print("%s: %d images" % (suffix, len(names)))
    if "--connect" in sys.argv:
        from paraview.simple import Disconnect
        Disconnect()


if __name__ == "__main__":
    main()
