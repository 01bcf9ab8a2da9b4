"""pvpython: the GPU ray trace from ParaView (issue 12). The Raystage display's
TracePixel property requests the trace of the view's central pixel at the next
render; LastRayTrace holds it as CSV (one row per sample, then "# name=value"
fields). Written to a file and opened with ParaView's CSV reader it is a table
in the pipeline, which SpreadSheet and Line Chart views show: the test checks
the samples are in ray order, the accumulated opacity never falls, the trace
ends at its FinalRGBA, and that a Line Chart view of it renders."""
import os

from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())
SIZE = (200, 200)

wavelet, view, display = rt.show_small_wavelet(SIZE, rescale=True)
Render(view)

display.UpdatePropertyInformation()
assert not display.GetPropertyValue("LastRayTrace"), "a trace before any request"
display.TracePixel = [SIZE[0] // 2, SIZE[1] // 2]
Render(view)
display.UpdatePropertyInformation()
text = display.GetPropertyValue("LastRayTrace")
lines = text.strip().split("\n")
fields = dict(l[2:].split("=", 1) for l in lines if l.startswith("# "))
rows = [l for l in lines[1:] if not l.startswith("# ")]
columns = lines[0].split(",")
print("trace of pixel %s: %d samples, %d columns, EndReason %s, StepsSkipped %s, FinalRGBA %s"
      % (fields.get("Pixel"), len(rows), len(columns), fields.get("EndReason"),
         fields.get("StepsSkipped"), fields.get("FinalRGBA")))
assert len(rows) > 10, "too few samples traced"
for name in ("Index", "T", "Scalar", "AccumulatedA", "ClassifiedA", "TextureX"):
    assert name in columns, "no column " + name
values = [[float(v) for v in r.split(",")] for r in rows]
index = [v[columns.index("Index")] for v in values]
alpha = [v[columns.index("AccumulatedA")] for v in values]
assert index == sorted(index), "samples out of ray order"
assert all(b >= a - 1e-6 for a, b in zip(alpha, alpha[1:])), "accumulated opacity fell"
final = [float(x) for x in fields["FinalRGBA"].split()]
assert abs(final[3] - alpha[-1]) < 1e-5, "the trace does not end at FinalRGBA"

# As a table in the pipeline: the CSV reader's output, shown in a line chart.
path = os.path.join(args.temp, "RayTrace.csv")
with open(path, "w") as f:
    f.write("\n".join([lines[0]] + rows) + "\n")
table = CSVReader(FileName=[path])
table.UpdatePipeline()
info = table.GetDataInformation()
print("CSV reader: %d rows" % info.GetNumberOfRows())
assert info.GetNumberOfRows() == len(rows), "the table lost rows"
chart = CreateView("XYChartView")
chart.ViewSize = [400, 300]
line = Show(table, chart)
line.UseIndexForXAxis = 0
line.XArrayName = "T"
line.SeriesVisibility = ["AccumulatedA", "Scalar"]
Render(chart)
SaveScreenshot(os.path.join(args.temp, "RayTrace-chart.png"), chart, ImageResolution=[400, 300])
print("PASSED")
