"""pvpython: load the plugin, run RaystageGradient on a Wavelet and check the
output: the input's RTData passed through, a 3-component "Gradient" point array
equal to numpy's central differences (divided by the spacing) in the interior,
and a "GradientMagnitude" array when ComputeMagnitude is on."""
from paraview import servermanager
from paraview.simple import *
from paraview.vtk.util.numpy_support import vtk_to_numpy
import numpy

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())

wavelet = Wavelet(WholeExtent=[-10, 12, -8, 9, -7, 6])
gradient = RaystageGradient(Input=wavelet)
gradient.UpdatePipeline()  # default scalars: the active ones (RTData)

assert gradient.PointData["Gradient"] is not None, "no Gradient array"
assert gradient.PointData["Gradient"].GetNumberOfComponents() == 3, "Gradient is not 3-component"
assert gradient.PointData["RTData"] is not None, "the input scalars are not passed through"
assert gradient.PointData["GradientMagnitude"] is None, "GradientMagnitude without ComputeMagnitude"

image = servermanager.Fetch(gradient)
dims = image.GetDimensions()
spacing = image.GetSpacing()
# numpy arrays indexed [z, y, x] (VTK point order: x fastest).
rtdata = vtk_to_numpy(image.GetPointData().GetArray("RTData")).astype(numpy.float64)
rtdata = rtdata.reshape(dims[2], dims[1], dims[0])
computed = vtk_to_numpy(image.GetPointData().GetArray("Gradient")).reshape(
    dims[2], dims[1], dims[0], 3)
expected = numpy.stack(
    [numpy.gradient(rtdata, spacing[0], axis=2),
     numpy.gradient(rtdata, spacing[1], axis=1),
     numpy.gradient(rtdata, spacing[2], axis=0)], axis=-1)
interior = (slice(1, -1), slice(1, -1), slice(1, -1))
scale = max(1.0, float(numpy.abs(expected[interior]).max()))
error = float(numpy.abs(computed[interior] - expected[interior]).max()) / scale
print("interior max |Gradient - numpy central differences| / max|gradient|: %.3g" % error)
assert error < 1e-5, "the gradient differs from numpy's central differences"
# numpy.gradient is one-sided (first order) on the boundary too.
boundary = float(numpy.abs(computed - expected).max()) / scale
print("whole image: %.3g" % boundary)
assert boundary < 1e-5, "the boundary gradient differs from numpy's one-sided differences"

gradient.SelectInputScalars = ["POINTS", "RTData"]
gradient.ComputeMagnitude = 1
gradient.ResultArrayName = "RTGradient"
gradient.UpdatePipeline()
assert gradient.PointData["RTGradient"] is not None, "ResultArrayName is not used"
assert gradient.PointData["GradientMagnitude"] is not None, "no GradientMagnitude array"
image = servermanager.Fetch(gradient)
vectors = vtk_to_numpy(image.GetPointData().GetArray("RTGradient")).astype(numpy.float64)
magnitude = vtk_to_numpy(image.GetPointData().GetArray("GradientMagnitude"))
assert numpy.allclose(magnitude, numpy.linalg.norm(vectors, axis=1), rtol=1e-5, atol=1e-4), \
    "GradientMagnitude is not the length of the gradient"
print("PASSED")
