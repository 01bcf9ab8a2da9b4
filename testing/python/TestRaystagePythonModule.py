"""pvpython: the `raystage` Python module shipped inside the plugin (issue 12).
After LoadPlugin, `import raystage` works; save_stages() writes the 9 EXR and 9
PNG of one frame and counts one capture; trace_pixel() returns a registered
"Raystage Ray Trace" source whose table holds the traced ray, its last
accumulated alpha equal to the pixel's FinalRGBA; both refuse a display that is
not Raystage with a clear ValueError. raystage.vtk (the VTK classes) is found
through the loaded plugin."""
import os
import shutil

from paraview import servermanager
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())
import raystage  # only importable once the plugin is loaded

# The plugin also finds raystage.vtk (the VTK Python wrapping, issue 20) in its
# lib/python3.11/site-packages: no PYTHONPATH set for it here.
from raystage.vtk import vtkRaystageMapper
assert "site-packages" not in os.environ.get("PYTHONPATH", ""), "the test must not set it"
mapper = vtkRaystageMapper()
print("raystage.vtk through the plugin: %s from %s" % (mapper.GetClassName(), raystage.__path__))
assert mapper.IsA("vtkVolumeMapper"), "raystage.vtk gave no vtkRaystageMapper"

SIZE = (180, 150)
wavelet, view, display = rt.show_small_wavelet(SIZE)
Render(view)

folder = os.path.join(args.temp, "module-stages")
shutil.rmtree(folder, ignore_errors=True)
files = raystage.save_stages(display, folder, view)
written = sorted(os.listdir(folder))
print("save_stages: %d paths returned, %d files written, capture count %d"
      % (len(files), len(written), raystage.capture_count(display)))
assert len(files) == 18 and all(os.path.isfile(f) for f in files), "missing stage files"
assert written == sorted(os.path.basename(f) for f in files), "unexpected files: %s" % written
assert raystage.capture_count(display) == 1, "one save_stages, not one capture"
assert display.StageExportDirectory == "", "save_stages left its folder on the display"

trace = raystage.trace_pixel(display, SIZE[0] // 2, SIZE[1] // 2, view, "CentreRay")
assert FindSource("CentreRay") == trace, "the trace source is not in the pipeline"
table = servermanager.Fetch(trace)
rows = table.GetNumberOfRows()
alpha = table.GetColumnByName("AccumulatedA")
final = table.GetFieldData().GetArray("FinalRGBA")
print("trace_pixel: %d samples, %d columns, last AccumulatedA %.6f, FinalRGBA alpha %.6f"
      % (rows, table.GetNumberOfColumns(), alpha.GetValue(rows - 1), final.GetComponent(0, 3)))
assert rows > 5, "too few samples traced"
assert abs(alpha.GetValue(rows - 1) - final.GetComponent(0, 3)) < 1e-5, "trace and pixel differ"
assert list(display.TracePixel) == [-1, -1], "trace_pixel left its pixel set"

# A display that is not Raystage: a clear error, not a silent nothing.
surface = Show(Sphere(), view)
for call in (lambda: raystage.save_stages(surface, folder, view),
             lambda: raystage.trace_pixel(surface, 1, 1, view)):
    try:
        call()
    except ValueError as error:
        print("refused: %s" % error)
    else:
        raise AssertionError("a non-Raystage display was accepted")
print("PASSED")
