"""The scene of gui.TestRaystageOutputMessages and ...ClientServer (issue 24), run
by the paraview GUI (--script) before the recorded events, which then count the
rows of Output Messages: a Wavelet shown as Raystage with the shadow settings
(Global Illumination Reach, Volumetric Scattering Blending) set, which Raystage
does not read, and a ClassificationShader with a typo on its line 10
(testing/glsl/classification_typo_line10.glsl, its path in RAYSTAGE_TEST_GLSL:
paraview takes no script arguments) while Collect Statistics is on and a stage
capture is asked for; four renders. Raystage must say each of the two things
once: one warning, one error."""
import os

from paraview.simple import *

with open(os.environ["RAYSTAGE_TEST_GLSL"]) as stream:
    broken = stream.read()
wavelet = Wavelet()
display = Show(wavelet)
display.SetRepresentationType("Raystage")
ColorBy(display, ("POINTS", "RTData"))
view = GetActiveView()
view.OrientationAxesVisibility = 0
Render(view)
display.GlobalIlluminationReach = 0.5
display.VolumetricScatteringBlending = 0.3
display.CollectStatistics = 1
display.ClassificationShader = broken
display.CaptureStages()
for _ in range(4):
    Render(view)
