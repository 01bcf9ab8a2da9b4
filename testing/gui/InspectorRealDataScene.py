"""The scene of gui.TestRaystageInspectorRealData, run by the paraview GUI
(--script) before the recorded events: a real volume (neghip.vti of
../shared/data, its path in RAYSTAGE_REAL_VOLUME; paraview takes no script
arguments) shown as Raystage with an opacity function over its upper values,
seen from a fixed camera so the panel picture is the same in every run."""
import os

from paraview.simple import *

reader = XMLImageDataReader(FileName=[os.environ["RAYSTAGE_REAL_VOLUME"]])
display = Show(reader)
display.SetRepresentationType("Raystage")
ColorBy(display, ("POINTS", "SLCImage"))
display.RescaleTransferFunctionToDataRange(True)
GetOpacityTransferFunction("SLCImage").Points = [0.0, 0.0, 0.5, 0.0, 40.0, 0.0, 0.5, 0.0,
                                                120.0, 0.15, 0.5, 0.0, 255.0, 0.9, 0.5, 0.0]
view = GetActiveView()
view.OrientationAxesVisibility = 0
view.CameraPosition = [150.0, 110.0, 170.0]
view.CameraFocalPoint = [32.5, 32.5, 32.5]
view.CameraViewUp = [0.0, 1.0, 0.0]
Render(view)
print("scene ready: %s shown as %s" % (os.path.basename(reader.FileName[0]), display.Representation))
