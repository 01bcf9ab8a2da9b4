"""Helpers for Raystage's pvpython tests: arguments, plugin loading, image comparison."""
import argparse
import os
import statistics
import subprocess
import sys
import time

from paraview import servermanager
from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction,
                             GetOpacityTransferFunction, LoadPlugin, ProgrammableSource, Render,
                             SaveScreenshot, Show, Wavelet)
from paraview.vtk.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkIOImage import vtkPNGReader
import numpy

import raystage_processes


def parse_args():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True, help="path of Raystage.so")
    parser.add_argument("--baselines", default="", help="folder of baseline PNGs")
    parser.add_argument("--temp", default=".", help="folder for written images")
    args, _ = parser.parse_known_args()
    os.makedirs(args.temp, exist_ok=True)
    return args


def load_raystage(args, namespace):
    LoadPlugin(args.plugin, ns=namespace)


def make_view(size):
    """A render view with a fixed dark background and no orientation axes."""
    view = CreateView("RenderView")
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.Background = [0.1, 0.1, 0.15]
    view.UseColorPaletteForBackground = 0
    return view


def set_camera(view, position, focal=(0, 0, 0), up=(0, 1, 0), angle=None):
    view.CameraPosition = list(position)
    view.CameraFocalPoint = list(focal)
    view.CameraViewUp = list(up)
    if angle is not None:
        view.CameraViewAngle = angle


# The tests' opacity over a Wavelet's RTData: faint up to 150, 0.8 at its top.
WAVELET_OPACITY = [37.35, 0.0, 0.5, 0.0, 150.0, 0.05, 0.5, 0.0, 276.8, 0.8, 0.5, 0.0]


def show_raystage(source, view, opacity_points=WAVELET_OPACITY, rescale=False, preset=None):
    """source shown as Raystage in view, coloured by RTData (the colours rescaled to
    the data range and given a colour preset if asked) with the given opacity points."""
    display = Show(source, view)
    display.SetRepresentationType("Raystage")
    ColorBy(display, ("POINTS", "RTData"))
    if rescale:
        display.RescaleTransferFunctionToDataRange(True)
    if preset:
        GetColorTransferFunction("RTData").ApplyPreset(preset, True)
    GetOpacityTransferFunction("RTData").Points = list(opacity_points)
    return display


def show_raystage_wavelet(view, opacity_points):
    """A 64^3 Wavelet shown as Raystage, coloured by RTData with the given opacity points."""
    wavelet = Wavelet(WholeExtent=[-31, 32, -31, 32, -31, 32])
    return wavelet, show_raystage(wavelet, view, opacity_points)


def show_small_wavelet(size, rescale=False, preset=None):
    """A view of `size` showing a 41^3 Wavelet as Raystage with WAVELET_OPACITY (see
    show_raystage); returns the wavelet, the view and the display."""
    wavelet = Wavelet(WholeExtent=[-20, 20, -20, 20, -20, 20])
    view = make_view(size)
    return wavelet, view, show_raystage(wavelet, view, rescale=rescale, preset=preset)


def color_by(display, array, component=None):
    """Colours by a point array: its magnitude, or one component; returns the colour map."""
    ColorBy(display, ("POINTS", array))
    lut = GetColorTransferFunction(array)
    if component is None:
        lut.VectorMode = "Magnitude"
    else:
        lut.VectorMode = "Component"
        lut.VectorComponent = component
    return lut


def screenshot(view, path, size=(512, 512)):
    Render(view)
    SaveScreenshot(path, view, ImageResolution=list(size), TransparentBackground=0)
    return read_png(path)


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    dims = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(dims[1], dims[0], -1)[:, :, :3].astype(numpy.float64)


def rmse(a, b):
    """Root-mean-square difference of two RGB images, in units of 1/255."""
    return float(numpy.sqrt(numpy.mean((a - b) ** 2)))


def covered_rmse(a, b, background=(25.5, 25.5, 38.25)):
    """RMSE (1/255) of two RGB screenshots over the pixels either one covers
    (differs from the background by more than 2/255), the covered fraction and
    the mean red of each there."""
    bg = numpy.array(background)
    covered = (numpy.abs(a - bg).max(axis=2) > 2) | (numpy.abs(b - bg).max(axis=2) > 2)
    if not covered.any():
        return 0.0, 0.0, 0.0, 0.0
    error = float(numpy.sqrt(numpy.mean((a[covered] - b[covered]) ** 2)))
    return error, float(covered.mean()), float(a[covered][:, 0].mean()), \
        float(b[covered][:, 0].mean())


def ms_per_frame(view, frames=5):
    """Median ms of still renders after a warm-up (the window is finished each time)."""
    window = view.GetRenderWindow()
    view.StillRender()
    window.WaitForCompletion()
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        view.StillRender()
        window.WaitForCompletion()
        times.append(1000.0 * (time.perf_counter() - start))
    return statistics.median(times)


def compare_to_baseline(image_path, args, name, tolerance=2.0):
    """RMSE (1/255) of a written screenshot against baselines/<name>.png."""
    baseline = os.path.join(args.baselines, name + ".png")
    if not os.path.exists(baseline):
        raise RuntimeError("missing baseline %s (the test wrote %s)" % (baseline, image_path))
    error = rmse(read_png(image_path), read_png(baseline))
    print("%s: RMSE against baseline %.3f/255 (tolerance %.1f)" % (name, error, tolerance))
    if error > tolerance:
        raise RuntimeError("%s differs from its baseline: RMSE %.3f/255" % (name, error))


# The script head of programmable_volume: an n^3 image on [-1, 1]^3, the point
# coordinates x, y, z (numpy, z slowest) and r = |(x, y, z)|, and add(name,
# columns, dtype) appending a point array of those columns.
_VOLUME_HEAD = """
import numpy

import raystage_processes
from vtkmodules.util.numpy_support import numpy_to_vtk
n = %d
out = self.GetOutput()
out.SetExtent(0, n - 1, 0, n - 1, 0, n - 1)
out.SetSpacing(2.0 / (n - 1), 2.0 / (n - 1), 2.0 / (n - 1))
out.SetOrigin(-1, -1, -1)
z, y, x = numpy.meshgrid(*[numpy.linspace(-1, 1, n)] * 3, indexing="ij")
r = numpy.sqrt(x * x + y * y + z * z)
def add(name, columns, dtype=numpy.float32):
    data = numpy.ascontiguousarray(numpy.stack([c.ravel() for c in columns], axis=1).astype(dtype))
    array = numpy_to_vtk(data, deep=1)
    array.SetName(name)
    out.GetPointData().AddArray(array)
"""

_VOLUME_INFO = """
executive = self.GetExecutive()
info = executive.GetOutputInformation(0)
info.Set(executive.WHOLE_EXTENT(), 0, %d, 0, %d, 0, %d)
"""


def programmable_volume(n, arrays_script):
    """A ProgrammableSource of an n^3 image on [-1, 1]^3 whose point arrays
    `arrays_script` makes with add(name, columns, dtype) from x, y, z and r."""
    return ProgrammableSource(OutputDataSetType="vtkImageData",
                              Script=_VOLUME_HEAD % n + arrays_script,
                              ScriptRequestInformation=_VOLUME_INFO % (n - 1, n - 1, n - 1))


def run_pvbatch(args, scene, ranks, timeout=240):
    """Runs the scene script beside this file under pvbatch (args.pvbatch), under
    args.mpiexec on `ranks` > 1, with --plugin, --temp and --out args.temp;
    returns its output, raises RuntimeError if it fails or takes over `timeout` s."""
    here = os.path.dirname(os.path.abspath(__file__))
    command = [args.pvbatch, "--force-offscreen-rendering", os.path.join(here, scene),
               "--plugin", args.plugin, "--temp", args.temp, "--out", args.temp]
    if ranks > 1:
        command = [args.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + \
            command
    # Without this process's MPI singleton variables (pvpython initialised MPI).
    env = raystage_processes.child_environment()
    env["PYTHONPATH"] = here
    result = subprocess.run(command, env=env, timeout=timeout, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, universal_newlines=True)
    print(result.stdout[-2000:])
    if result.returncode != 0:
        raise RuntimeError("pvbatch on %d ranks failed (%d)" % (ranks, result.returncode))
    return result.stdout



def start_scene(namespace, size=(256, 256)):
    """The start of a pvbatch scene script (run_pvbatch): its arguments, the --out folder,
    the number of ranks and a view of `size` without FXAA (FXAA smooths each rank's
    image before compositing but the serial image after: silhouettes would differ by
    ParaView's doing, not the mapper's). The plugin is loaded into `namespace`."""
    args = parse_args()
    out = sys.argv[sys.argv.index("--out") + 1]
    load_raystage(args, namespace)
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    view = make_view(size)
    view.UseFXAA = 0
    return args, out, ranks, view


def parse_mpi_args():
    """The arguments of a test that runs scenes under pvbatch on several ranks."""
    parser = argparse.ArgumentParser()
    for name in ("plugin", "temp", "pvbatch", "mpiexec"):
        parser.add_argument("--" + name, required=True)
    args, _ = parser.parse_known_args()
    os.makedirs(args.temp, exist_ok=True)
    return args


def rank_errors(temp, name, ranks):
    """The serial image <temp>/<name>-1.png and the RMSE (1/255) against it of
    <name>-<r>.png for each r in ranks."""
    serial = read_png("%s/%s-1.png" % (temp, name))
    return serial, [rmse(serial, read_png("%s/%s-%d.png" % (temp, name, r))) for r in ranks]


def report_ranks(worst, tolerance, failed):
    """The last lines of a comparison of ranks: PASSED, or RuntimeError naming the failures."""
    print("worst %.2f/255 (tolerance %.1f)" % (worst, tolerance))
    if failed:
        raise RuntimeError("on several ranks these differ from the serial image: " +
                           ", ".join(failed))
    print("PASSED")


class Messages:
    """Collects VTK's warnings and errors of the renders made through it
    (pvpython's own output goes through the same window, so it is collected
    only around renders)."""

    def __init__(self):
        self.window = vtkStringOutputWindow()

    def render(self, view, times=2):
        original = vtkOutputWindow.GetInstance()
        original.Register(None)
        vtkOutputWindow.SetInstance(self.window)
        try:
            for _ in range(times):
                Render(view)
        finally:
            vtkOutputWindow.SetInstance(original)
            original.UnRegister(None)

    def count(self, text):
        return self.window.GetOutput().count(text)
