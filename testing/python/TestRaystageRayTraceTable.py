"""pvpython: the ray trace as a pipeline table (issue 12). A pixel of a Raystage
display is traced; the "Raystage Ray Trace" source made from the display's
LastRayTrace text is fetched to the client: its columns and rows equal the
trace's (typed numeric columns), its field data holds EndReason, FinalRGBA and
the rest, malformed text is refused with an error and an empty table, and a
SpreadSheet view shows its rows."""
import os

from paraview import servermanager
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())
SIZE = (200, 200)

wavelet, view, display = rt.show_small_wavelet(SIZE)
display.TracePixel = [SIZE[0] // 2, SIZE[1] // 2]
Render(view)
display.UpdatePropertyInformation()
text = display.GetPropertyValue("LastRayTrace")
lines = text.strip().split("\n")
columns = lines[0].split(",")
rows = [[float(v) for v in l.split(",")] for l in lines[1:] if not l.startswith("# ")]
fields = dict(l[2:].split("=", 1) for l in lines if l.startswith("# "))
assert len(rows) > 10, "too few samples traced"

source = RaystageRayTrace(TraceText=text)
table = servermanager.Fetch(source)
print("table: %d columns, %d rows, %d fields" % (table.GetNumberOfColumns(),
      table.GetNumberOfRows(), table.GetFieldData().GetNumberOfArrays()))
assert table.GetNumberOfColumns() == len(columns), "columns differ from the trace"
assert table.GetNumberOfRows() == len(rows), "rows differ from the trace"
for c, name in enumerate(columns):
    column = table.GetColumn(c)
    assert column.GetName() == name, "column %d is %s, not %s" % (c, column.GetName(), name)
    assert column.GetClassName() == "vtkDoubleArray", name + " is not numeric"
    for r, row in enumerate(rows):
        assert column.GetValue(r) == row[c], "%s[%d]: %r != %r" % (name, r, column.GetValue(r), row[c])
data = table.GetFieldData()
assert data.GetAbstractArray("EndReason").GetValue(0) == fields["EndReason"], "EndReason lost"
final = data.GetArray("FinalRGBA")
assert final.GetNumberOfComponents() == 4, "FinalRGBA is not 4 numbers"
assert [final.GetComponent(0, k) for k in range(4)] == [float(x) for x in fields["FinalRGBA"].split()]
alpha = table.GetColumnByName("AccumulatedA")
assert abs(final.GetComponent(0, 3) - alpha.GetValue(alpha.GetNumberOfTuples() - 1)) < 1e-5

# Shown as any table: a SpreadSheet view lists the rows.
sheet = CreateView("SpreadSheetView")
sheet_display = Show(source, sheet)
sheet.FieldAssociation = "Row Data"
Render(sheet)
exported_path = os.path.join(args.temp, "RayTraceTable.csv")
ExportView(exported_path, view=sheet)
with open(exported_path) as f:
    exported = f.read().strip().split("\n")
print("spreadsheet export: %d lines" % len(exported))
assert len(exported) == len(rows) + 1, "the spreadsheet does not show every row"

# Malformed text: one clear error, an empty table.
source.TraceText = "Index,T\n1,2\n3\n"
bad = servermanager.Fetch(source)
assert bad.GetNumberOfRows() == 0 and bad.GetNumberOfColumns() == 0, "malformed text kept"
source.TraceText = ""
empty = servermanager.Fetch(source)
assert empty.GetNumberOfRows() == 0, "empty text made rows"
print("PASSED")
