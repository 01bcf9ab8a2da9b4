"""pvpython client against a server it starts itself: the Raystage proxy
geometry must reach the render ranks through the view's data delivery.

The script starts `mpiexec -np 2 pvserver` on a free port, connects a client
through localhost, loads the plugin on server and client, shows a Wavelet as Raystage with a
RaystageProxyGeometry clip (an oblique plane, so the pieces of the two ranks
are cut differently) as the display's ProxyGeometry, and compares with the same
scene rendered by a one-process builtin session (a child pvpython run with
--reference): the clipped images must agree within RMSE 1/255, and the clipped
image must differ clearly from the unclipped one. FrameStatistics and
FragmentShaderSource must come from the server's mapper after each render,
without an explicit UpdatePropertyInformation (rays counted, a program), and
so must StageCaptureCount after CaptureStages, whose files each rank writes
(9 EXR + 9 PNG; rank 1 into rank1/). The
server is always
stopped at the end, also on failure. (pvserver 5.11 has no option to listen on
the loopback interface only; it lives as long as this test.)
"""
import argparse
import os
import shutil
import subprocess
import sys

from paraview.simple import *
from paraview import servermanager

import raystage_processes as rp
import raystage_testing as rt

SIZE = (256, 256)
TOLERANCE = 1.0  # RMSE in 1/255 against the builtin session
MIN_CLIP_DIFFERENCE = 5.0  # RMSE in 1/255 between clipped and unclipped
STARTUP_SECONDS = 90
# The server ends itself (coreutils timeout) after this, even if this script is
# killed first (the ctest TIMEOUT is 240 s).
SERVER_LIFETIME_SECONDS = 220


def parse():
    parser = argparse.ArgumentParser()
    parser.add_argument("--reference", action="store_true", help="render in a builtin session")
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--pvpython", default="pvpython")
    parser.add_argument("--mpiexec", default="mpiexec")
    parser.add_argument("--pvserver", default="pvserver")
    args, _ = parser.parse_known_args()
    return args


def render_scene(prefix):
    """Renders the unclipped and clipped scene; returns both images."""
    view = rt.make_view(SIZE)
    wavelet, display = rt.show_raystage_wavelet(
        view, [37.35, 0, 0.5, 0, 150, 0.03, 0.5, 0, 276.8, 0.4, 0.5, 0])
    rt.set_camera(view, [90, 60, 120])
    proxy = RaystageProxyGeometry(Input=wavelet)
    proxy.UseClipPlane = 1
    proxy.ClipPlane.Origin = [4, 0, 6]
    proxy.ClipPlane.Normal = [-0.6, -0.3, -0.75]
    display.CollectStatistics = 1
    whole = rt.screenshot(view, prefix + "-whole.png", SIZE)
    first = render_information(display)
    display.ProxyGeometry = proxy
    clipped = rt.screenshot(view, prefix + "-clipped.png", SIZE)
    second = render_information(display)
    return whole, clipped, (first, second, capture_stages(view, display, prefix + "-stages"))


def capture_stages(view, display, folder):
    """CaptureStages with StageExportDirectory: the server's ranks write the
    files (rank r > 0 into rank<r>/); StageCaptureCount reaches the client
    after the render. Returns the count and the files of each folder."""
    shutil.rmtree(folder, ignore_errors=True)
    display.StageExportDirectory = folder
    display.CaptureStages()
    Render(view)
    listing = lambda path: sorted(f for f in os.listdir(path) if "." in f) if os.path.isdir(path) else []
    return (display.GetPropertyValue("StageCaptureCount"), listing(folder),
            listing(os.path.join(folder, "rank1")))


def render_information(display):
    """RaysCast and the length of FragmentShaderSource as the client sees them
    after a render (no UpdatePropertyInformation: the display refreshes them)."""
    rays = 0
    for line in display.GetPropertyValue("FrameStatistics").splitlines():
        if line.startswith("RaysCast="):
            rays = int(float(line.split("=")[1]))
    return rays, len(display.GetPropertyValue("FragmentShaderSource"))


def start_server(args, temp):
    """Starts pvserver on args.ranks ranks; returns it (process, log) and its port."""
    port = rp.free_port()
    log_path = "%s/ClientServer-pvserver.log" % temp
    server = rp.start_logged(
        rp.pvserver_command(args.mpiexec, args.pvserver, args.ranks, port,
                            SERVER_LIFETIME_SECONDS),
        log_path, rp.child_environment())
    if not rp.wait_until_listening(server[0], log_path, STARTUP_SECONDS):
        exited = server[0].poll() is not None
        rp.stop_server(*server)
        raise RuntimeError("server exited early (see %s)" % log_path if exited else
                           "server did not listen within %d s (see %s)"
                           % (STARTUP_SECONDS, log_path))
    return server, port


def reference_images(args, options, temp):
    """The scene from a builtin (one-process) session in a child pvpython."""
    prefix = "%s/ClientServer-builtin" % temp
    command = [args.pvpython, "--force-offscreen-rendering", os.path.abspath(__file__),
               "--reference", "--plugin", options.plugin, "--temp", temp]
    subprocess.run(command, check=True, timeout=120, env=rp.child_environment())
    return rt.read_png(prefix + "-whole.png"), rt.read_png(prefix + "-clipped.png"), None


def remote_images(args, options, temp):
    server, port = start_server(args, temp)
    try:
        # No reference to the connection is kept: Disconnect() must close it
        # so the server exits by itself.
        partitions = Connect("localhost", port).GetNumberOfDataPartitions()
        print("connected: %d data partitions" % partitions)
        if partitions != args.ranks:
            raise RuntimeError("server has %d partitions, expected %d" % (partitions, args.ranks))
        LoadPlugin(options.plugin, remote=True, ns=globals())
        LoadPlugin(options.plugin, remote=False, ns=globals())
        images = render_scene("%s/TestRaystageClientServer" % temp)
        Disconnect()
        print("disconnected")
        return images
    finally:
        rp.stop_server(*server)


def main():
    args = parse()
    options = rt.parse_args()
    temp = os.path.abspath(options.temp)
    if args.reference:
        rt.load_raystage(options, globals())
        render_scene("%s/ClientServer-builtin" % temp)
        return
    builtin_whole, builtin_clipped, _ = reference_images(args, options, temp)
    whole, clipped, information = remote_images(args, options, temp)
    errors = {
        "unclipped vs builtin": rt.rmse(whole, builtin_whole),
        "clipped vs builtin": rt.rmse(clipped, builtin_clipped),
    }
    clip_difference = rt.rmse(whole, clipped)
    for name, value in errors.items():
        print("%s (pvserver, %d ranks): RMSE %.3f/255" % (name, args.ranks, value))
    print("clipped vs unclipped (pvserver): RMSE %.2f/255" % clip_difference)
    print("builtin clipped vs unclipped: RMSE %.2f/255" % rt.rmse(builtin_whole, builtin_clipped))
    failures = ["%s: RMSE %.3f/255 > %.1f" % (n, v, TOLERANCE)
                for n, v in errors.items() if v > TOLERANCE]
    if clip_difference < MIN_CLIP_DIFFERENCE:
        failures.append("the clip does not show: RMSE %.2f/255" % clip_difference)
    for when, (rays, source) in zip(("unclipped", "clipped"), information):
        print("after the %s render (pvserver): RaysCast=%d, FragmentShaderSource %d characters"
              % (when, rays, source))
        if rays <= 0 or source < 1000:
            failures.append("the %s render's statistics/source did not reach the client" % when)
    if information[0][0] == information[1][0]:
        failures.append("FrameStatistics did not refresh after the second render")
    count, rank0, rank1 = information[2]
    print("stage capture (pvserver): StageCaptureCount %s, %d files from rank 0, %d from rank 1"
          % (count, len(rank0), len(rank1)))
    if count != 1 or len(rank0) != 18 or (args.ranks > 1 and len(rank1) != 18):
        failures.append("the stage capture did not reach the server's ranks or its count the client")
    if failures:
        raise RuntimeError("; ".join(failures))
    print("PASSED")


main()
