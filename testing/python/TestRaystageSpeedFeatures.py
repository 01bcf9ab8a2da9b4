"""pvpython: the Raystage representation's speed features. On a Wavelet whose
opacity is zero below 230 (most of the volume invisible), EmptySpaceSkipping
gives the same image as without it (RMSE < 0.5/255) with fewer samples
(FrameStatistics, with CollectStatistics on); unchanged frames redraw no
entry/exit textures; the SampleCount debug view renders."""
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())


def statistics(display):
    display.UpdatePropertyInformation()
    text = display.GetPropertyValue("FrameStatistics")
    return {k: float(v) for k, v in (line.split("=") for line in text.split("\n") if "=" in line)}


view = rt.make_view((256, 256))
wavelet, display = rt.show_raystage_wavelet(
    view, [37.35, 0, 0.5, 0, 230, 0, 0.5, 0, 276.8, 0.6, 0.5, 0])
display.CollectStatistics = 1
rt.set_camera(view, [90, 60, 120])

failures = []
display.EmptySpaceSkipping = 0
off = rt.screenshot(view, args.temp + "/Speed-off.png", (256, 256))
stats_off = statistics(display)
display.EmptySpaceSkipping = 1
on = rt.screenshot(view, args.temp + "/Speed-on.png", (256, 256))
stats_on = statistics(display)
error = rt.rmse(on, off)
print("skipping off: %d samples; on: %d samples, %d in non-empty blocks, %.0f%% blocks empty; "
      "RMSE on vs off %.3f/255" % (stats_off["SamplesTaken"], stats_on["SamplesTaken"],
                                  stats_on["SamplesInNonEmptyBlocks"],
                                  100 * stats_on["EmptyBlockFraction"], error))
if error >= 0.5:
    failures.append("skipping changes the image")
if not (stats_on["SamplesTaken"] < 0.5 * stats_off["SamplesTaken"]):
    failures.append("skipping saves too few samples")
if stats_on["SamplesTaken"] > 1.25 * stats_on["SamplesInNonEmptyBlocks"]:
    failures.append("more than 1.25 x the samples in non-empty blocks")

before = statistics(display)["EntryExitRenders"]
Render(view)
Render(view)
after = statistics(display)["EntryExitRenders"]
print("entry/exit redraws over two unchanged frames: %d" % (after - before))
if after != before:
    failures.append("unchanged frames redraw the entry/exit textures")

display.DebugOutput = "SampleCount"
heat = rt.screenshot(view, args.temp + "/Speed-samplecount.png", (256, 256))
content = float(abs(heat - [25.5, 25.5, 38.25]).mean())
print("sample-count view: mean difference from the background %.1f/255" % content)
if content < 1.0:
    failures.append("the sample-count view is blank")

if failures:
    raise RuntimeError("; ".join(failures))
print("PASSED")
