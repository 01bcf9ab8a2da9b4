"""pvbatch under MPI (2 ranks): each rank renders its piece of a Wavelet with
the Raystage representation and ParaView composites them in order. The image
must match the single-process baseline (testing/baselines/TestRaystageMPI.png,
made by the same script in one process) within 2/255, and there must be as
many ranks as asked for (--ranks)."""
import sys

from paraview.simple import *
from paraview import servermanager

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
expected = int(sys.argv[sys.argv.index("--ranks") + 1]) if "--ranks" in sys.argv else 1
print("ranks: %d (expected %d)" % (ranks, expected))

view = rt.make_view((256, 256))
wavelet, display = rt.show_raystage_wavelet(
    view, [37.35, 0, 0.5, 0, 150, 0.02, 0.5, 0, 276.8, 0.25, 0.5, 0])
rt.set_camera(view, [90, 60, 120])
path = "%s/TestRaystageMPI-%d.png" % (args.temp, ranks)
image = rt.screenshot(view, path, (256, 256))
if ranks != expected:
    raise RuntimeError("ran on %d ranks, expected %d" % (ranks, expected))
rt.compare_to_baseline(path, args, "TestRaystageMPI")
print("PASSED")
