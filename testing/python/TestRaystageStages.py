"""pvpython: the stage capture behind the Raystage Inspector (issue 12). With
the display's StageExportDirectory set, CaptureStages() then a render writes
every stage of that frame as <name>.exr (float RGBA) and <name>.png (9 + 9
files, builtin session); StageCaptureCount counts the captures. A render
without a request captures and writes nothing; an empty folder writes nothing."""
import os
import shutil

from paraview.simple import *
from paraview import vtk
from vtkmodules.vtkIOImage import vtkPNGReader

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())
SIZE = (200, 160)
NAMES = ["proxy_geometry", "entry_points", "exit_points", "ray_length", "sample_count",
         "skipped_fraction", "accumulated_opacity", "depth", "final_colour"]

wavelet, view, display = rt.show_small_wavelet(SIZE, rescale=True)
Render(view)


def capture_count():
    display.UpdatePropertyInformation()
    return display.GetPropertyValue("StageCaptureCount")


assert capture_count() == 0, "a capture before any request"
folder = os.path.join(args.temp, "stages")
shutil.rmtree(folder, ignore_errors=True)

# The three lines a user writes.
display.StageExportDirectory = folder
display.CaptureStages()
Render(view)

written = sorted(os.listdir(folder)) if os.path.isdir(folder) else []
expected = sorted([n + ".exr" for n in NAMES] + [n + ".png" for n in NAMES])
print("capture 1: StageCaptureCount %d, %d files in %s" % (capture_count(), len(written), folder))
assert written == expected, "files written: %s" % written
assert capture_count() == 1, "StageCaptureCount did not count the capture"

reader = vtkPNGReader()
reader.SetFileName(os.path.join(folder, "final_colour.png"))
reader.Update()
dims = reader.GetOutput().GetDimensions()
scalars = reader.GetOutput().GetPointData().GetScalars()
rng = [scalars.GetRange(c) for c in range(scalars.GetNumberOfComponents())]
print("final_colour.png: %d x %d, channel ranges %s" % (dims[0], dims[1], rng))
assert (dims[0], dims[1]) == SIZE, "the stage is not view-sized"
assert max(r[1] for r in rng) > 50, "the final colour PNG is blank"

# No request: no capture, the files stay as they were.
stamp = os.path.getmtime(os.path.join(folder, "depth.exr"))
Render(view)
assert capture_count() == 1, "a render without a request captured"
assert os.path.getmtime(os.path.join(folder, "depth.exr")) == stamp, "files rewritten"

# An empty folder: captured, not written.
display.StageExportDirectory = ""
display.CaptureStages()
Render(view)
print("capture 2 (no folder): StageCaptureCount %d" % capture_count())
assert capture_count() == 2, "the second capture was not counted"
assert os.path.getmtime(os.path.join(folder, "depth.exr")) == stamp, "written without a folder"
print("PASSED")
