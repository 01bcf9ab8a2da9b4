"""pvpython: the per-slot GLSL override properties. A valid CompositingShader
that writes constant red shows red wherever a ray crosses the volume; a broken
one (syntax error on its line 2) keeps the red image and is reported through
VTK's error output naming the CompositingShader override and line 2; a .pvsm
round trip (SaveState, ResetSession, LoadState) keeps the override text, the
module settings and the red image; clearing the override brings the original
image back."""
import os
import re

from paraview.simple import *
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())
SIZE = (256, 256)

RED = """void rs_compositeBegin(inout vec4 acc) { acc = vec4(0.0); }
bool rs_compositeSample(inout vec4 acc, float value, vec3 t, rs_Ray ray) { return false; }
vec4 rs_compositeEnd(vec4 acc, rs_Ray ray) { return vec4(1.0, 0.0, 0.0, 1.0); }
"""
# The same with a missing ';' on line 2.
BROKEN = RED.replace("{ return false; }", "{ return false }")
assert BROKEN != RED


class CapturedErrors:
    """VTK's error and warning output, kept in a string while active."""

    def __enter__(self):
        self.previous = vtkOutputWindow.GetInstance()
        self.previous.Register(None)
        self.window = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(self.window)
        return self

    def __exit__(self, *exc):
        vtkOutputWindow.SetInstance(self.previous)
        self.previous.UnRegister(None)
        self.text = self.window.GetOutput()
        return False


def fragment_source(display):
    display.UpdatePropertyInformation()
    return display.GetPropertyValue("FragmentShaderSource")


def red_check(image, background):
    """(fraction of pure red pixels, fraction of background pixels) of an image."""
    red = (abs(image[:, :, 0] - 255) <= 2) & (image[:, :, 1] <= 2) & (image[:, :, 2] <= 2)
    untouched = (abs(image - background).max(axis=2) <= 2)
    return float(red.mean()), float(untouched.mean()), red | untouched


def setup_camera(view):
    rt.set_camera(view, [60, 45, 80], angle=30)


wavelet, view, display = rt.show_small_wavelet(SIZE, rescale=True, preset="Cool to Warm")
Render(view)  # paraview.simple resets the camera at the first render
setup_camera(view)
# Settings that do not change the DVR image but must survive the state file.
display.GradientMode = "Sobel"
display.RaystageIsosurfaceValues = [123.0, 200.0]

display.Visibility = 0
background = rt.screenshot(view, args.temp + "/ShaderOverrides-background.png", SIZE)
display.Visibility = 1
original = rt.screenshot(view, args.temp + "/ShaderOverrides-original.png", SIZE)
assert rt.rmse(original, background) > 5.0, "the original image is blank"

# 1. A valid override: constant red where a ray crosses the volume's box.
display.CompositingShader = RED
with CapturedErrors() as captured:
    red = rt.screenshot(view, args.temp + "/ShaderOverrides-red.png", SIZE)
assert "ERROR" not in captured.text, "the valid override reported:\n" + captured.text
source = fragment_source(display)
assert "//RAYSTAGE::Compositing: the CompositingShader override" in source, \
    "the assembled source does not carry the override"
assert "shaders/compositing/dvr.glsl" not in source, "the built-in DVR module is still in"
red_fraction, background_fraction, explained = red_check(red, background)
print("red override: %.1f%% red, %.1f%% background, %.1f%% other"
      % (100 * red_fraction, 100 * background_fraction, 100 * (1 - explained.mean())))
assert red_fraction > 0.25, "the red override does not show (%.3f red)" % red_fraction
assert explained.mean() > 0.995, "pixels neither red nor background"
# Where DVR showed the volume, the override shows red.
shown = abs(original - background).max(axis=2) > 10
red_pixels = red_check(red, background)[2] & ~(abs(red - background).max(axis=2) <= 2)
assert shown.any() and red_pixels[shown].mean() > 0.99, \
    "the volume's pixels are not red under the override"

# 2. A broken override: the red image stays; the error names slot and line.
with CapturedErrors() as captured:
    display.CompositingShader = BROKEN
    kept = rt.screenshot(view, args.temp + "/ShaderOverrides-broken.png", SIZE)
message = captured.text
print("error output of the broken override:\n" + message.strip())
kept_error = rt.rmse(kept, red)
print("broken override vs red image: RMSE %.3f/255" % kept_error)
assert kept_error < 0.5, "a broken override changed the image (RMSE %.3f)" % kept_error
assert "CompositingShader override" in message, "the error does not name the override"
lines = re.findall(r"CompositingShader override, line (\d+)", message)
assert lines == ["2"], "the error names lines %s of the override, not [2]" % lines
assert "//RAYSTAGE::Compositing: the CompositingShader override" in fragment_source(display), \
    "FragmentShaderSource is not the last good program"

# 3. The state file keeps the (valid) override and the settings.
display.CompositingShader = RED
rt.screenshot(view, args.temp + "/ShaderOverrides-red-again.png", SIZE)
state = os.path.join(args.temp, "TestRaystageShaderOverrides.pvsm")
SaveState(state)
with open(state) as stream:
    assert "rs_compositeEnd" in stream.read(), "the state file lacks the override text"
ResetSession()
assert FindSource("Wavelet1") is None, "ResetSession kept the pipeline"
rt.load_raystage(args, globals())
LoadState(state)
view = GetRenderViews()[0]
wavelet = FindSource("Wavelet1")
display = GetDisplayProperties(wavelet, view)
assert display.Representation == "Raystage", display.Representation
assert display.CompositingShader == RED, "the override text changed in the state round trip"
assert display.GradientMode == "Sobel", display.GradientMode
assert list(display.IsosurfaceValues) == [123.0, 200.0], list(display.IsosurfaceValues)
assert list(display.RaystageIsosurfaceValues) == [123.0, 200.0], \
    list(display.RaystageIsosurfaceValues)
restored = rt.screenshot(view, args.temp + "/ShaderOverrides-restored.png", SIZE)
restored_error = rt.rmse(restored, red)
print("restored from .pvsm vs red image: RMSE %.3f/255" % restored_error)
assert restored_error < 1.0, "the state round trip changed the image (RMSE %.3f)" % restored_error

# 4. Clearing the override: the built-in module and the original image again.
display.CompositingShader = ""
cleared = rt.screenshot(view, args.temp + "/ShaderOverrides-cleared.png", SIZE)
cleared_error = rt.rmse(cleared, original)
print("cleared override vs original image: RMSE %.3f/255" % cleared_error)
assert "//RAYSTAGE::Compositing: shaders/compositing/dvr.glsl" in fragment_source(display)
assert cleared_error < 1.0, "clearing the override did not restore the image (RMSE %.3f)" \
    % cleared_error
print("PASSED")
