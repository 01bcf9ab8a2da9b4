"""pvpython: the representation's module properties assemble the fragment shader
they name. For each configuration (set through GradientMode, ClassificationMode,
ShadingMode, CompositingMode and, for ISO, RaystageIsosurfaceValues; the 2D case
through ParaView's own TransferFunction2D), the FragmentShaderSource information
property must carry exactly the chosen module of each slot
(//RAYSTAGE::<Slot>: shaders/<folder>/<choice>.glsl), no sibling module, and
gradient code only when a chosen module needs it. Each image must be non-blank
and differ from the plain DVR image. Also checks that UseTransfer2D and
ClassificationMode, IsosurfaceValues and RaystageIsosurfaceValues stay one
setting each."""
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())

# The choices of each slot, as the mapper's shader folders name them.
SLOTS = {
    "Gradient": ("gradient", ["none", "forward_difference", "backward_difference",
                              "central_difference", "sobel", "precomputed"]),
    "Classification": ("classification", ["intensity", "transfer_function_1d",
                                          "transfer_function_2d", "pre_integrated"]),
    "Shading": ("shading", ["none", "lambert", "phong", "blinn_phong"]),
    "Compositing": ("compositing", ["dvr", "mip", "minip", "average", "additive", "iso",
                                    "first_hit_point", "first_hit_normal", "mida"]),
}
GRADIENT_CODE = "vec3 rs_gradient(vec3 t)\n{"
DEFAULTS = {"GradientMode": "CentralDifference", "ClassificationMode": "TransferFunction1D",
            "ShadingMode": "None", "CompositingMode": "DVR"}
COARSE = {"SamplingRate": 0.25}  # pre-integration differs from DVR only between far samples


def files(gradient="none", classification="transfer_function_1d", shading="none",
          compositing="dvr"):
    """The file expected in each slot (the plain DVR's unless named)."""
    return dict(Gradient=gradient, Classification=classification, Shading=shading,
                Compositing=compositing)


# name: (property values on top of DEFAULTS, expected file per slot)
CONFIGURATIONS = [
    ("DVR", {}, files()),
    ("PhongDVR", {"ShadingMode": "Phong"}, files("central_difference", shading="phong")),
    ("LambertForward", {"ShadingMode": "Lambert", "GradientMode": "ForwardDifference"},
     files("forward_difference", shading="lambert")),
    ("BlinnPhongSobel", {"ShadingMode": "BlinnPhong", "GradientMode": "Sobel"},
     files("sobel", shading="blinn_phong")),
    ("PhongPrecomputed", {"ShadingMode": "Phong", "GradientMode": "Precomputed"},
     files("precomputed", shading="phong")),
    # MIP does not shade: the Phong choice must not pull in shading or a gradient.
    ("MIP", {"CompositingMode": "MIP", "ShadingMode": "Phong"}, files(compositing="mip")),
    ("MinIP", {"CompositingMode": "MinIP"}, files(compositing="minip")),
    ("Average", {"CompositingMode": "Average"}, files(compositing="average")),
    ("Additive", {"CompositingMode": "Additive"}, files(compositing="additive")),
    ("ISO", {"CompositingMode": "ISO", "ShadingMode": "Phong",
             "RaystageIsosurfaceValues": [130.0, 210.0]},
     files("central_difference", shading="phong", compositing="iso")),
    ("FirstHitPoint", {"CompositingMode": "FirstHitPoint"}, files(compositing="first_hit_point")),
    ("FirstHitNormal", {"CompositingMode": "FirstHitNormal"},
     files("central_difference", compositing="first_hit_normal")),
    ("MIDA", {"CompositingMode": "MIDA"}, files(compositing="mida")),
    ("Intensity", {"ClassificationMode": "Intensity"}, files(classification="intensity")),
    ("DVRCoarse", COARSE, files()),
    ("PreIntegrated", dict(COARSE, ClassificationMode="PreIntegrated"),
     files(classification="pre_integrated")),
    ("TransferFunction2D", {"ClassificationMode": "TransferFunction2D"},
     files("central_difference", classification="transfer_function_2d")),
]


def slot_lines(source):
    """{slot: [module source names]} from the //RAYSTAGE::<Slot>: <name> lines."""
    found = {}
    for line in source.split("\n"):
        if line.startswith("//RAYSTAGE::") and ": " in line:
            slot, name = line[len("//RAYSTAGE::"):].split(": ", 1)
            found.setdefault(slot, []).append(name)
    return found


def check_source(name, source, expected):
    """Problems with the assembled source of a configuration (empty: none)."""
    problems = []
    if not source:
        return ["FragmentShaderSource is empty"]
    found = slot_lines(source)
    for slot, (folder, choices) in SLOTS.items():
        wanted = "shaders/%s/%s.glsl" % (folder, expected[slot])
        if found.get(slot) != [wanted]:
            problems.append("slot %s holds %s, expected [%s]" % (slot, found.get(slot), wanted))
        for sibling in choices:
            if sibling != expected[slot] and ("shaders/%s/%s.glsl" % (folder, sibling)) in source:
                problems.append("sibling shaders/%s/%s.glsl is in the source" % (folder, sibling))
    needs_gradient = expected["Gradient"] != "none"
    if (GRADIENT_CODE in source) != needs_gradient:
        problems.append("gradient code %s" % ("missing" if needs_gradient else "compiled in"))
    return problems


def configure(display, settings):
    values = dict(DEFAULTS, SamplingRate=2.0)
    values.update(settings)
    for key, value in values.items():
        setattr(display, key, value)


def fragment_source(display, view):
    Render(view)
    display.UpdatePropertyInformation()
    return display.GetPropertyValue("FragmentShaderSource")


# The displayed image carries a precomputed 'Gradient' array (RaystageGradient)
# so that GradientMode Precomputed has what it reads.
wavelet = Wavelet(WholeExtent=[-20, 20, -20, 20, -20, 20])
image = RaystageGradient(Input=wavelet)
view = rt.make_view((256, 256))
display = rt.show_raystage(image, view, rescale=True, preset="Cool to Warm")
display.Specular = 0.4
Render(view)  # paraview.simple resets the camera at the first render
rt.set_camera(view, [60, 45, 80], angle=30)

# ParaView's own 2D transfer function of the array: value x gradient magnitude
# boxes (ColorBy already set it as the display's TransferFunction2D).
transfer2d = GetTransferFunction2D("RTData")
transfer2d.Boxes = [150.0, 0.0, 130.0, 6.0, 0.1, 0.3, 1.0, 0.6,
                    150.0, 6.0, 130.0, 60.0, 1.0, 0.9, 0.1, 0.9]
assert display.TransferFunction2D is not None and \
    display.TransferFunction2D.SMProxy == transfer2d.SMProxy, \
    "the display does not use the array's TransferFunction2D"

# Defaults of the properties match the mapper's.
for key, value in DEFAULTS.items():
    assert getattr(display, key) == value, "%s defaults to %s" % (key, getattr(display, key))
assert display.GradientArrayName == "Gradient", display.GradientArrayName
for key in ("GradientShader", "ClassificationShader", "ShadingShader", "CompositingShader"):
    assert getattr(display, key) == "", "%s is not empty by default" % key

display.Visibility = 0
background = rt.screenshot(view, args.temp + "/ShaderModules-background.png", (256, 256))
display.Visibility = 1

failures = []
images = {}
for name, settings, expected in CONFIGURATIONS:
    configure(display, settings)
    source = fragment_source(display, view)
    problems = check_source(name, source, expected)
    images[name] = rt.screenshot(view, "%s/ShaderModules-%s.png" % (args.temp, name), (256, 256))
    content = rt.rmse(images[name], background)
    # Compared with DVR at the same sampling rate.
    reference = "DVRCoarse" if settings.get("SamplingRate") and name != "DVRCoarse" else "DVR"
    versus_dvr = rt.rmse(images[name], images[reference])
    print("%-18s content %6.2f/255, vs DVR %6.2f/255, %d source lines%s"
          % (name, content, versus_dvr, source.count("\n"),
             "" if not problems else ": " + "; ".join(problems)))
    if content < 3.0:
        problems.append("blank image (RMSE %.2f to the background)" % content)
    if name not in ("DVR", "DVRCoarse") and versus_dvr < 1.0:
        problems.append("looks like DVR (RMSE %.2f)" % versus_dvr)
    if problems:
        failures.append("%s: %s" % (name, "; ".join(problems)))

# One setting each: the ISO values are the display's IsosurfaceValues, and the
# 2D classification is the colour map editor's UseTransfer2D.
configure(display, {"RaystageIsosurfaceValues": [130.0, 210.0]})
if list(display.IsosurfaceValues) != [130.0, 210.0]:
    failures.append("RaystageIsosurfaceValues did not reach IsosurfaceValues: %s"
                    % list(display.IsosurfaceValues))
display.IsosurfaceValues = [99.0]
if list(display.RaystageIsosurfaceValues) != [99.0]:
    failures.append("IsosurfaceValues did not reach RaystageIsosurfaceValues: %s"
                    % list(display.RaystageIsosurfaceValues))
display.ClassificationMode = "TransferFunction2D"
if display.UseTransfer2D != 1:
    failures.append("ClassificationMode TransferFunction2D left UseTransfer2D off")
display.UseTransfer2D = 0
if display.ClassificationMode != "TransferFunction1D":
    failures.append("UseTransfer2D off left ClassificationMode %s" % display.ClassificationMode)
display.ClassificationMode = "PreIntegrated"
display.UseTransfer2D = 1
if display.ClassificationMode != "TransferFunction2D":
    failures.append("UseTransfer2D on left ClassificationMode %s" % display.ClassificationMode)
problems = check_source("UseTransfer2D", fragment_source(display, view),
                        CONFIGURATIONS[-1][2])
if problems:
    failures.append("UseTransfer2D on: " + "; ".join(problems))
display.ClassificationMode = "Intensity"
if display.UseTransfer2D != 0:
    failures.append("ClassificationMode Intensity left UseTransfer2D on")

if failures:
    raise RuntimeError("shader modules:\n  " + "\n  ".join(failures))
print("PASSED")
