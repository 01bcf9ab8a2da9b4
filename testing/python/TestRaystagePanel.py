"""pvpython: the Raystage display panel's properties do what the panel says.

- Scalar Opacity Unit Distance in the Raystage group (RaystageScalarOpacityUnitDistance)
  is the display's ScalarOpacityUnitDistance both ways, and changes the image; so
  are Use Cropping and its box (RaystageUseCropping, ...), which crop.
- FrameStatistics and FragmentShaderSource describe the last render without an
  explicit UpdatePropertyInformation (refreshed after each render).
- The ProxyGeometry input offers polydata only: its pipeline connection rejects the
  image and accepts a RaystageProxyGeometry output.
- The RaystageProxyGeometry filter's own display is an Outline.
- Switching a display coloured by Solid Color to Raystage colours it by the first
  point array; a Solid Color Raystage display reports once that it draws nothing.
- A shared Volume setting that Raystage ignores (BlendMode, Shade) is reported once.
  Shade lights the volume with VTK's stock model (issue 21, python.TestRaystageShade)
  unless ShadingMode names another model: it is checked under ShadingMode Phong.
"""
from paraview.simple import *
from paraview import servermanager

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())
SIZE = (200, 200)
OPACITY = [37.35, 0, 0.5, 0, 150, 0.05, 0.5, 0, 276.8, 0.8, 0.5, 0]
failures = []


def check(ok, what):
    print("%s: %s" % ("ok" if ok else "FAILED", what))
    if not ok:
        failures.append(what)


def unit_distance(view, display):
    display.RaystageScalarOpacityUnitDistance = 1.0
    near = rt.screenshot(view, args.temp + "/Panel-unit1.png", SIZE)
    check(abs(display.ScalarOpacityUnitDistance - 1.0) < 1e-12,
          "RaystageScalarOpacityUnitDistance 1 -> ScalarOpacityUnitDistance %g"
          % display.ScalarOpacityUnitDistance)
    display.RaystageScalarOpacityUnitDistance = 5.0
    far = rt.screenshot(view, args.temp + "/Panel-unit5.png", SIZE)
    change = rt.rmse(near, far)
    print("unit distance 1 vs 5 (Raystage group): RMSE %.2f/255" % change)
    check(change > 5.0, "the Raystage group's unit distance changes the image")
    display.ScalarOpacityUnitDistance = 2.5
    check(abs(display.RaystageScalarOpacityUnitDistance - 2.5) < 1e-12,
          "ScalarOpacityUnitDistance 2.5 -> RaystageScalarOpacityUnitDistance %g"
          % display.RaystageScalarOpacityUnitDistance)


def cropping(view, display):
    whole = rt.screenshot(view, args.temp + "/Panel-uncropped.png", SIZE)
    display.RaystageUseCropping = 1
    display.RaystageCroppingOrigin = [-31, -31, -31]
    display.RaystageCroppingScale = [0.5, 1, 1]
    cropped = rt.screenshot(view, args.temp + "/Panel-cropped.png", SIZE)
    print("Raystage group's cropping: UseCropping=%d CroppingScale=%s, image change %.2f/255"
          % (display.UseCropping, list(display.CroppingScale), rt.rmse(whole, cropped)))
    check(display.UseCropping == 1 and list(display.CroppingScale) == [0.5, 1, 1],
          "the Raystage group's cropping is the display's")
    check(rt.rmse(whole, cropped) > 5.0, "the Raystage group's cropping crops")
    display.RaystageUseCropping = 0
    check(display.UseCropping == 0, "turning the Raystage group's cropping off turns it off")


def statistics_value(display, key):
    for line in display.GetPropertyValue("FrameStatistics").splitlines():
        name, _, value = line.partition("=")
        if name == key:
            return float(value)
    return None


def information_refresh(view, display):
    display.CollectStatistics = 1
    Render(view)
    source = display.GetPropertyValue("FragmentShaderSource")
    rays = statistics_value(display, "RaysCast")
    print("after a render: RaysCast=%s, FragmentShaderSource %d characters" % (rays, len(source)))
    check(bool(rays) and rays > 0, "FrameStatistics counts the rays of the last render")
    check(len(source) > 1000, "FragmentShaderSource holds the program of the last render")
    display.CompositingMode = "MIP"
    Render(view)
    mip = display.GetPropertyValue("FragmentShaderSource")
    check(mip != source, "FragmentShaderSource follows the next render (MIP)")
    display.CompositingMode = "DVR"
    display.CollectStatistics = 0


def proxy_input_domain(wavelet, display):
    prop = display.GetProperty("ProxyGeometry").SMProperty
    connection = prop.FindDomain("vtkSMProxyListDomain").GetProxy(0)
    inputs = connection.GetProperty("Input")
    proxy = RaystageProxyGeometry(Input=wavelet)
    verdicts = {}
    for name, source in (("image", wavelet), ("RaystageProxyGeometry", proxy)):
        inputs.RemoveAllUncheckedProxies()
        inputs.AddUncheckedInputConnection(source.SMProxy, 0)
        verdicts[name] = bool(inputs.IsInDomains())
    inputs.ClearUncheckedElements()
    print("ProxyGeometry connection accepts: %s" % verdicts)
    check(not verdicts["image"], "the ProxyGeometry input rejects the image")
    check(verdicts["RaystageProxyGeometry"], "the ProxyGeometry input accepts the proxy filter")
    return proxy


def proxy_filter_display(view, proxy):
    shown = Show(proxy, view)
    print("RaystageProxyGeometry's own display: %s" % shown.Representation)
    check(shown.Representation == "Outline", "the proxy filter's display defaults to Outline")
    Hide(proxy, view)




def solid_color(view, messages):
    wavelet = Wavelet(WholeExtent=[-31, 32, -31, 32, -31, 32])
    display = Show(wavelet, view)
    display.SetRepresentationType("Outline")
    ColorBy(display, None)
    display.SetRepresentationType("Raystage")
    coloured = display.ColorArrayName
    print("Solid Color switched to Raystage colours by %s" % (coloured,))
    check(coloured[1] == "RTData", "switching Solid Color to Raystage picks RTData")
    ColorBy(display, None)
    before = messages.count("without a colour array")
    messages.render(view)
    reported = messages.count("without a colour array") - before
    check(reported == 1, "a Solid Color Raystage display is reported once (%d)" % reported)
    Delete(display)
    Delete(wavelet)


def ignored_settings(view, display, messages):
    display.ShadingMode = "Phong"
    for name, value, text in (("BlendMode", "Isosurface", "BlendMode is ignored"),
                              ("Shade", 1, "Shade is ignored")):
        before = messages.count(text)
        display.SetPropertyWithName(name, value)
        messages.render(view)
        reported = messages.count(text) - before
        check(reported == 1, "%s set for Raystage is reported once (%d)" % (name, reported))
    display.BlendMode = "Composite"
    display.Shade = 0
    display.ShadingMode = "None"


messages = rt.Messages()
view = rt.make_view(SIZE)
wavelet, display = rt.show_raystage_wavelet(view, OPACITY)
rt.set_camera(view, [90, 60, 120])
ResetCamera(view)
unit_distance(view, display)
cropping(view, display)
information_refresh(view, display)
proxy = proxy_input_domain(wavelet, display)
proxy_filter_display(view, proxy)
ignored_settings(view, display, messages)
Hide(wavelet, view)
solid_color(view, messages)
print("messages collected around renders:\n" + messages.window.GetOutput())
if failures:
    raise RuntimeError("; ".join(failures))
print("PASSED")
