"""The scene of python.TestRaystageMPIComponents: multi-component arrays made
piece by piece from a Wavelet of uneven extent (64 x 59 x 62 points, so the
ranks get pieces of different sizes and different component ranges), rendered
with the Raystage representation in the multi-component classifications:

- rgba: 4 x unsigned char, Map Scalars off (direct RGBA);
- la: 2 x float, Map Scalars off (luminance-alpha);
- la-mapping: the same with Map Scalars on and Multi Components Mapping on;
- la-lambert: luminance-alpha lit (Lambert: gradients of component 0 across
  the pieces' shared faces);
- vec-component: 3 x float, Map Scalars on, coloured by component 1
  (independent components, one function per component);
- separate-opacity: a scalar coloured, the opacity from component 1 of the
  vector (UseSeparateOpacityArray: luminance-alpha of the combined array).

Run by pvbatch, serially or under mpiexec; writes <out>/<case>-<ranks>.png."""
import sys

from paraview.simple import (ColorBy, GetColorTransferFunction, GetOpacityTransferFunction,
                             ProgrammableFilter, Show, Wavelet)
from paraview import servermanager

import raystage_testing as rt

# Each piece computes its arrays from its own points (and ghost points): the
# values do not depend on the partition, their per-piece ranges do.
SCRIPT = """
import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk
inp = self.GetInputDataObject(0, 0)
out = self.GetOutputDataObject(0)
out.ShallowCopy(inp)
e, o, s = inp.GetExtent(), inp.GetOrigin(), inp.GetSpacing()
axes = [(numpy.arange(e[2 * a], e[2 * a + 1] + 1) * s[a] + o[a]) for a in range(3)]
z, y, x = [c.ravel() for c in numpy.meshgrid(axes[2], axes[1], axes[0], indexing="ij")]
x, y, z = x / 33.0, y / 31.0, z / 32.0
r = numpy.sqrt(x * x + y * y + z * z)
fields = [0.5 + 0.5 * x, 0.5 + 0.5 * numpy.sin(2 * y + z), 0.5 + 0.5 * numpy.cos(3 * x * z),
          numpy.maximum(0, 1 - r) * (0.75 + 0.25 * numpy.cos(6 * x))]
def add(name, columns, dtype):
    data = numpy.ascontiguousarray(numpy.stack(columns, axis=1).astype(dtype))
    array = numpy_to_vtk(data, deep=1)
    array.SetName(name)
    out.GetPointData().AddArray(array)
add("rgba", [numpy.round(250 * f) for f in fields], numpy.uint8)
add("la", [3 * fields[0] + 100, 3 * fields[3] + 100], numpy.float32)
add("vec", [10 * fields[0] + 2, 10 * fields[3] + 2, 10 * fields[2] + 2], numpy.float32)
add("scalar", [fields[1] - 0.25 * fields[0]], numpy.float32)
"""

# (name, array, MapScalars, MultiComponentsMapping, colour component or None,
#  opacity array and component or None, ShadingMode); the ranges below are the
#  whole dataset's (the same on every rank).
CASES = [
    ("rgba", "rgba", 0, 0, None, None, 0),
    ("la", "la", 0, 0, None, None, 0),
    ("la-mapping", "la", 1, 1, None, None, 0),
    ("la-lambert", "la", 0, 0, None, None, 1),
    ("vec-component", "vec", 1, 0, 1, None, 0),
    ("separate-opacity", "scalar", 1, 0, 0, ("vec", 1), 0),
]


def configure(source, display, case):
    name, array, map_scalars, multi_mapping, component, opacity, shading = case
    display.ShadingMode = shading
    lut = rt.color_by(display, array, component)
    display.MapScalars = map_scalars
    display.MultiComponentsMapping = multi_mapping
    display.UseSeparateOpacityArray = 1 if opacity else 0
    if opacity:
        display.OpacityArrayName = ["POINTS", opacity[0]]
        display.OpacityComponent = opacity[1]
    info = source.PointData[array]
    lut.ApplyPreset("Cool to Warm", True)
    lut.RescaleTransferFunction(*info.GetRange(0 if component is None else component))
    if opacity:
        lo, hi = source.PointData[opacity[0]].GetRange(opacity[1])
        start = lo
    elif not map_scalars or multi_mapping:
        # Dependent components: the opacity function is read with the last component.
        lo, hi = info.GetRange(info.GetNumberOfComponents() - 1)
        start = lo
    else:
        lo, hi = info.GetRange(component)
        start = lo + 0.25 * (hi - lo)
    GetOpacityTransferFunction(array).Points = [lo, 0.0, 0.5, 0.0, start, 0.0, 0.5, 0.0,
                                                hi, 0.6, 0.5, 0.0]


def main():
    args, out, ranks, view = rt.start_scene(globals())
    wavelet = Wavelet(WholeExtent=[-30, 33, -27, 31, -29, 32])
    source = ProgrammableFilter(Input=wavelet, Script=SCRIPT)
    source.UpdatePipeline()
    display = Show(source, view)
    display.SetRepresentationType("Raystage")
    rt.set_camera(view, [90, 60, 120])
    for case in CASES:
        configure(source, display, case)
        rt.screenshot(view, "%s/%s-%d.png" % (out, case[0], ranks), (256, 256))
    print("ranks %d: %d images" % (ranks, len(CASES)))


if __name__ == "__main__":
    main()
