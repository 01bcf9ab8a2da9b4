"""pvpython: the representation's RaystageWriteDepth and RaystageDepthThreshold
reach the mapper. The volume's colours do not change with them; the render
window's depth at the view centre (an opaque part of the Wavelet) is the far
plane without depth and in front of it with depth, which is what ParaView's
z-buffer readers (picking a point, the non-composited renderer) see."""
from paraview.simple import *

import raystage_testing as rt

args = rt.parse_args()
rt.load_raystage(args, globals())

view = rt.make_view((300, 300))
wavelet, display = rt.show_raystage_wavelet(
    view, [37.35, 0.0, 0.5, 0.0, 150.0, 0.3, 0.5, 0.0, 276.8, 1.0, 0.5, 0.0])
rt.set_camera(view, [90, 70, 120], angle=30)
assert display.RaystageWriteDepth == 0, "WriteDepth must be off by default"
assert abs(display.RaystageDepthThreshold - 0.5) < 1e-12, "DepthThreshold default 0.5"


def centre_depth():
    Render(view)
    window = view.GetRenderWindow()
    w, h = window.GetSize()
    return window.GetZbufferDataAtPoint(w // 2, h // 2)


without = rt.screenshot(view, args.temp + "/RaystageDepthProperty-off.png", (300, 300))
depth_off = centre_depth()
display.RaystageWriteDepth = 1
display.RaystageDepthThreshold = 0.3
with_depth = rt.screenshot(view, args.temp + "/RaystageDepthProperty-on.png", (300, 300))
depth_on = centre_depth()
difference = rt.rmse(without, with_depth)
print("centre depth: %.6f without, %.6f with WriteDepth; colour RMSE %.3f/255"
      % (depth_off, depth_on, difference))
assert difference < 0.5, "writing depth changed the volume's colours"
assert depth_off == 1.0, "without WriteDepth the volume must leave the depth buffer"
assert depth_on < 0.999, "with WriteDepth the volume must write its depth"
print("PASSED")
