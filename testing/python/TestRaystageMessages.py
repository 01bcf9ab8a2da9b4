"""pvpython (issue 24): what reaches VTK's output window, which ParaView's GUI
shows as Output Messages, from a Raystage display and its mapper:

1. Global Illumination Reach and Volumetric Scattering Blending set on the
   display: one warning "... are ignored by Raystage" over several renders;
2. a ClassificationShader with a typo on its line 10
   (testing/glsl/classification_typo_line10.glsl) while Collect Statistics is
   on and a trace and a stage capture are asked for, over four renders: one
   error, naming "the ClassificationShader override, line 10" (not the
   skeleton shaders/raycast.glsl), nothing from the programs derived from the
   frame's ("did not build"), and the last good image stays;
3. the typo fixed: no error; the capture asked for while it was broken is
   taken (StageCaptureCount + 1).
"""
import os

from paraview.simple import *
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())
SIZE = (200, 200)
GLSL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "glsl")
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


class Messages:
    """VTK's output while rendering (pvpython's own print goes through the same
    window, so it is collected only around renders)."""

    def __init__(self):
        self.window = vtkStringOutputWindow()

    def render(self, view, times):
        original = vtkOutputWindow.GetInstance()
        original.Register(None)
        vtkOutputWindow.SetInstance(self.window)
        try:
            images = [rt.screenshot(view, "%s/Messages-%d.png" % (args.temp, i), SIZE)
                      for i in range(times)]
        finally:
            vtkOutputWindow.SetInstance(original)
            original.UnRegister(None)
        return images[-1]

    def text(self):
        return self.window.GetOutput()

    def clear(self):
        self.window = vtkStringOutputWindow()


def ignored_shadows(view, display, messages):
    display.GlobalIlluminationReach = 0.5
    display.VolumetricScatteringBlending = 0.3
    messages.render(view, 3)
    said = messages.text().count("VolumetricScatteringBlending are ignored by Raystage")
    check(said == 1, "the shadow settings are reported once over 3 renders (%d)" % said)
    display.GlobalIlluminationReach = 0.0
    display.VolumetricScatteringBlending = 0.0
    messages.clear()


def broken_classification(view, display, messages):
    with open(os.path.join(GLSL, "classification_typo_line10.glsl")) as stream:
        broken = stream.read()
    good = messages.render(view, 1)
    messages.clear()
    display.CollectStatistics = 1
    display.ClassificationShader = broken
    display.TracePixel = [100, 100]
    display.CaptureStages()
    display.UpdatePropertyInformation()
    captures = display.GetPropertyValue("StageCaptureCount")
    kept = messages.render(view, 4)
    text = messages.text()
    print("output of four renders with the typo:\n" + text.strip())
    check(text.count("ERROR") == 1, "one error over four renders (%d)" % text.count("ERROR"))
    check("the ClassificationShader override, line 10: error" in text,
          "the error names the ClassificationShader override and its line 10")
    check("raycast.glsl, line 10" not in text and "did not build" not in text,
          "no skeleton line 10 and no error of a derived program")
    check(rt.rmse(kept, good) < 0.5, "the last good image stays (RMSE %.3f)" % rt.rmse(kept, good))
    messages.clear()
    display.ClassificationShader = broken.replace("textur(", "texture(")
    messages.render(view, 1)
    display.UpdatePropertyInformation()
    taken = display.GetPropertyValue("StageCaptureCount") - captures
    check("ERROR" not in messages.text(), "fixed: no error")
    check(taken == 1, "fixed: the capture asked for while it was broken is taken (%d)" % taken)


messages = Messages()
view = rt.make_view(SIZE)
wavelet, display = rt.show_raystage_wavelet(
    view, [37.35, 0.0, 0.5, 0.0, 150.0, 0.05, 0.5, 0.0, 276.8, 0.8, 0.5, 0.0])
Render(view)
rt.set_camera(view, [60, 45, 80], angle=30)
ignored_shadows(view, display, messages)
broken_classification(view, display, messages)
if failures:
    raise RuntimeError("; ".join(failures))
print("PASSED")
