"""Plain VTK Python (issue 20): no paraview.simple, no proxies, no plugin.

`from raystage.vtk import vtkRaystageMapper` in any Python with ParaView's
vtkmodules (python3, pvpython, pvbatch), and a vtkmodules script that swaps its
mapper for Raystage's. The scene is cxx.TestRaystageBox's (Marschner-Lobb 41^3,
300x300, its transfer functions and camera), rebuilt here with vtkmodules; the
image must equal the C++ result: the image RaystageCxxTests TestRaystageBox
renders in this run (--cxx-driver; its PNG written by VTK's vtkTesting for a
baseline that does not exist), within --tolerance RMSE in /255 and at most
--max-difference on any channel. VTK's stock mapper on the same scene must
differ from Raystage's by less than --stock-tolerance (the scene is the same one).

With --factory autoload (VTK_AUTOLOAD_PATH set by ctest at the RaystageFactory
library's folder, before the interpreter starts) or --factory register
(vtkRaystageObjectFactory.RegisterAsDefault() called here), the script's own
vtkGPUVolumeRayCastMapper() must return a vtkRaystageMapper whose image equals
the C++ result of the same mapper: RaystageCxxTests TestRaystageBoxStockDefaults
(the factory's mappers start at the stock defaults). Prints PASSED at the end.
"""
import argparse
import math
import os
import subprocess
import sys


def parse_args():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cxx-driver", required=True, help="path of RaystageCxxTests")
    parser.add_argument("--temp", default=".", help="folder for the written images")
    parser.add_argument("--factory", default="", choices=("", "autoload", "register"),
                        help="expect the override: by VTK_AUTOLOAD_PATH or by RegisterAsDefault")
    parser.add_argument("--tolerance", type=float, default=0.05, help="RMSE /255 vs C++")
    parser.add_argument("--max-difference", type=float, default=2.0, help="max /255 vs C++")
    parser.add_argument("--stock-tolerance", type=float, default=4.0,
                        help="RMSE /255 between Raystage and the stock mapper")
    args, _ = parser.parse_known_args()
    os.makedirs(args.temp, exist_ok=True)
    return args


ARGS = parse_args()
import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)
from vtkmodules.vtkRenderingVolume import vtkGPUVolumeRayCastMapper
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401  (the stock GPU mapper)

from raystage.vtk import vtkRaystageMapper, vtkRaystageObjectFactory


def marschner_lobb(n, f_m=6.0, alpha=0.25):
    """MakeMarschnerLobb(n) of libraries/Toolkit: float, [-1, 1]^3, x fastest."""
    h = 2.0 / (n - 1)
    z, y, x = numpy.meshgrid(*(3 * [-1.0 + h * numpy.arange(n)]), indexing="ij")
    r = numpy.sqrt(x * x + y * y)
    rho = numpy.cos(2.0 * math.pi * f_m * numpy.cos(math.pi * r / 2.0))
    values = (1.0 - numpy.sin(math.pi * z / 2.0) + alpha * (1.0 + rho)) / (2.0 * (1.0 + alpha))
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    image.SetSpacing(h, h, h)
    image.SetOrigin(-1.0, -1.0, -1.0)
    array = numpy_to_vtk(values.astype(numpy.float32).ravel(), deep=True)
    array.SetName("MarschnerLobb")
    image.GetPointData().SetScalars(array)
    return image


def make_property():
    """MakeProperty(0, 1, 0.1) of libraries/Toolkit."""
    color = vtkColorTransferFunction()
    for x, r, g, b in ((0.0, 0.1, 0.2, 0.8), (0.45, 0.2, 0.8, 0.3), (0.7, 0.9, 0.8, 0.2),
                       (1.0, 0.9, 0.1, 0.1)):
        color.AddRGBPoint(x, r, g, b)
    opacity = vtkPiecewiseFunction()
    for x, a in ((0.0, 0.0), (0.3, 0.0), (0.5, 0.3), (0.75, 0.6), (1.0, 0.9)):
        opacity.AddPoint(x, a)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(0.1)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    return prop


def render(mapper, image, path):
    """RenderVolumeScene(mapper, image, 300, 30, 20) of testing/common; the window's RGB."""
    mapper.SetInputData(image)
    window = vtkRenderWindow()
    window.SetSize(300, 300)
    window.SetMultiSamples(0)
    renderer = vtkRenderer()
    renderer.SetBackground(0.1, 0.1, 0.15)
    window.AddRenderer(renderer)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(make_property())
    renderer.AddVolume(volume)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Azimuth(30)
    renderer.GetActiveCamera().Elevation(20)
    renderer.ResetCameraClippingRange()
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    pixels = as_array(grab.GetOutput())
    window.Finalize()
    return pixels


def as_array(image):
    dims = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    return vtk_to_numpy(scalars).reshape(dims[1], dims[0], -1)[:, :, :3].astype(numpy.float64)


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return as_array(reader.GetOutput())


def rmse(a, b):
    return float(numpy.sqrt(numpy.mean((a - b) ** 2)))


def cxx_result(temp, test):
    """The image the C++ test renders in this run, written by vtkTesting into temp/cxx."""
    folder = os.path.join(temp, "cxx")
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, test + ".png")
    if os.path.exists(path):
        os.remove(path)
    missing = os.path.join(temp, "no-baseline", test + ".png")
    env = dict(os.environ)
    env.pop("VTK_AUTOLOAD_PATH", None)
    subprocess.run([ARGS.cxx_driver, test, "-V", missing, "-T", folder], env=env,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120)
    assert os.path.exists(path), "RaystageCxxTests %s wrote no image" % test
    return read_png(path)


def check(label, pixels, reference):
    error = rmse(pixels, reference)
    worst = float(numpy.max(numpy.abs(pixels - reference)))
    covered = int(numpy.count_nonzero(numpy.any(numpy.abs(pixels - pixels[0, 0]) > 2, axis=2)))
    print("%s: RMSE %.4f /255 vs the C++ result, max %.0f /255, %d covered pixels"
          % (label, error, worst, covered))
    assert covered > 5000, "%s: the volume is missing (%d covered pixels)" % (label, covered)
    assert error <= ARGS.tolerance, "%s: RMSE %.4f /255 over %.2f" % (label, error, ARGS.tolerance)
    assert worst <= ARGS.max_difference, "%s: a channel off by %.0f /255" % (label, worst)
    return error


def main():
    print("python %s, raystage.vtk from %s" % (sys.version.split()[0],
                                               os.path.dirname(sys.modules["raystage"].__file__)))
    image = marschner_lobb(41)
    temp = ARGS.temp
    reference = cxx_result(temp, "TestRaystageBox")

    mapper = vtkRaystageMapper()
    assert mapper.IsA("vtkVolumeMapper"), "vtkRaystageMapper is not a vtkVolumeMapper"
    raystage = render(mapper, image, os.path.join(temp, "TestRaystageVTKPython_raystage.png"))
    check("vtkRaystageMapper()", raystage, reference)

    # The mapper a vtkmodules script makes; with the factory override it is Raystage's.
    if ARGS.factory == "register":
        assert vtkRaystageObjectFactory.RegisterAsDefault(), "RegisterAsDefault() refused"
    elif ARGS.factory == "autoload":
        assert os.environ.get("VTK_AUTOLOAD_PATH"), "--factory autoload needs VTK_AUTOLOAD_PATH"
    created = vtkGPUVolumeRayCastMapper()
    print("vtkGPUVolumeRayCastMapper() returned a %s" % created.GetClassName())
    path = os.path.join(temp, "TestRaystageVTKPython_gpu.png")
    if ARGS.factory:
        assert created.GetClassName() == "vtkRaystageMapper", \
            "the %s override did not make vtkGPUVolumeRayCastMapper() Raystage's" % ARGS.factory
        # Factory-made mappers start at the stock defaults (UseStockDefaults), as C++'s.
        check("vtkGPUVolumeRayCastMapper() (%s)" % ARGS.factory, render(created, image, path),
              cxx_result(temp, "TestRaystageBoxStockDefaults"))
    else:
        assert created.GetClassName() != "vtkRaystageMapper", "an override with no factory asked"
        created.SetAutoAdjustSampleDistances(0)
        created.SetSampleDistance(2.0 / 40)
        error = rmse(render(created, image, path), raystage)
        print("stock %s: RMSE %.4f /255 vs Raystage" % (created.GetClassName(), error))
        assert error <= ARGS.stock_tolerance, "stock and Raystage differ by %.4f /255" % error
    print("PASSED")


main()
