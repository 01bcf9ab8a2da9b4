"""pvpython: a Raystage view that grows or shrinks after its first render draws the
whole volume. A 400x250 view of a cropped Wavelet (a RaystageProxyGeometry, so
the entry/exit points are rasterised) is rendered, resized to 400x500 and then
to 300x200; each image equals a fresh view of that size (RMSE < 0.5/255)."""
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())

OPACITY = [37.35, 0, 0.5, 0, 150, 0.05, 0.5, 0, 276.8, 0.8, 0.5, 0]


def render_at(view, size, name):
    view.ViewSize = list(size)
    rt.set_camera(view, [90, 60, 120])
    view.CameraParallelProjection = 0
    ResetCamera(view)
    return rt.screenshot(view, "%s/Resize-%s-%dx%d.png" % (args.temp, name, size[0], size[1]), size)


def show_cropped(view):
    wavelet, display = rt.show_raystage_wavelet(view, OPACITY)
    proxy = RaystageProxyGeometry(Input=wavelet)
    proxy.CropBox = [0, 1, 0, 1, 0, 0.8]
    display.ProxyGeometry = proxy
    display.CollectStatistics = 1
    return display


resized = rt.make_view((400, 250))
show_cropped(resized)
failures = []
for size in [(400, 250), (400, 500), (300, 200)]:
    grown = render_at(resized, size, "resized")
    fresh_view = rt.make_view(size)
    show_cropped(fresh_view)
    fresh = render_at(fresh_view, size, "fresh")
    error = rt.rmse(grown, fresh)
    content = float(abs(fresh - [26, 26, 38]).mean())
    print("%dx%d after resizing: RMSE to a fresh view %.3f/255 (content %.1f/255)"
          % (size[0], size[1], error, content))
    if error >= 0.5 or content < 2.0:
        failures.append("%dx%d differs from a fresh view" % size)
    Delete(fresh_view)

if failures:
    raise RuntimeError("; ".join(failures))
print("PASSED")
