"""gui.TestRaystageInspectorScreenFit*: the Raystage Inspector must not grow ParaView's
main window past the screen (issue 24, item 4).

1. starts its own Xvfb with the screen size asked for (--screen WxH, e.g. 1280x800)
   on a display it picks (always stopped at the end);
2. runs `paraview -qwindowgeometry WxH+0+0 --dr --plugins=Raystage
   --test-script=<xml> --exit` on it: the main window fills the screen, as a
   maximised one would (--geometry WxH: another size; "default": ParaView's own,
   1152x762 without settings); the events show a Wavelet as Raystage, open the inspector
   from the View menu, capture, enlarge a thumbnail and trace a pixel;
3. while ParaView runs, reads the geometry of its top-level "ParaView" window
   every 0.2 s with `xwininfo -root -children` (no window manager: the size is
   the one Qt asks for) and keeps the largest height and width seen.
Prints the largest size and PASSED when the playback succeeded and the main window
never was taller (nor wider) than the screen.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

CLIENT_SECONDS = 200
FAILURES = ("event FAILED", "Couldn't find object", "Unhandled error", "Failed Image Test",
            "Success =  false")
# xwininfo -root -children: 0x1a00008 "ParaView 5.11.0": ("paraview" "ParaView")  1280x775+0+0  +0+0
WINDOW = re.compile(r'^\s*0x[0-9a-f]+ "(?P<name>[^"]*)".*?\s(?P<w>\d+)x(?P<h>\d+)[+-]\d+[+-]\d+',
                    re.M)


def parse():
    parser = argparse.ArgumentParser()
    for name in ("paraview", "plugin-dir", "xml", "out"):
        parser.add_argument("--" + name, required=True)
    parser.add_argument("--screen", default="1280x800")
    parser.add_argument("--geometry", default="screen")
    parser.add_argument("--xvfb", default="Xvfb")
    parser.add_argument("--xwininfo", default="xwininfo")
    return parser.parse_args()


def start_xvfb(xvfb, screen):
    """An Xvfb of its own (the suite's display is 1920x1080) on a display it picks itself
    (-displayfd: no race with other servers); returns (process, display)."""
    read_end, write_end = os.pipe()
    server = subprocess.Popen([xvfb, "-displayfd", str(write_end), "-screen", "0", screen + "x24",
                               "-nolisten", "tcp", "-noreset"], stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, pass_fds=(write_end,))
    os.close(write_end)
    with os.fdopen(read_end) as numbers:
        number = numbers.readline().strip()  # written once the server accepts clients
    if not number.isdigit():
        stop(server)
        raise RuntimeError("could not start Xvfb with a %s screen" % screen)
    return server, ":" + number


def stop(process):
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()


def main_window_size(xwininfo, env):
    """(width, height) of the top-level window named ParaView..., or None."""
    result = subprocess.run([xwininfo, "-root", "-children"], stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, env=env, timeout=10)
    for match in WINDOW.finditer(result.stdout.decode(errors="replace")):
        # The main window's title: "ParaView 5.11.0" (its menus are "ParaView" too).
        if re.match(r"ParaView \d", match.group("name")):
            return int(match.group("w")), int(match.group("h"))
    return None


def run_paraview(args, env):
    """Runs the playback; returns (its output, the largest main window width and height)."""
    geometry = args.screen if args.geometry == "screen" else args.geometry
    command = [args.paraview] + ([] if geometry == "default" else
                                 ["-qwindowgeometry", geometry + "+0+0"])
    command += ["--dr", "--plugins=Raystage", "--test-directory=" + args.out,
                "--test-script=" + args.xml, "--exit"]
    print("running: " + " ".join(command), flush=True)
    log_path = os.path.join(args.out, "paraview.log")
    largest = [0, 0]
    with open(log_path, "w") as log:
        client = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=env,
                                  cwd=args.out)
        start, last = time.time(), None
        try:
            while client.poll() is None and time.time() < start + CLIENT_SECONDS:
                size = main_window_size(args.xwininfo, env)
                if size and size != last:
                    print("%5.1f s: main window %dx%d" % ((time.time() - start,) + size),
                          flush=True)
                    last = size
                    largest = [max(largest[0], size[0]), max(largest[1], size[1])]
                time.sleep(0.2)
        finally:
            stop(client)
    with open(log_path) as text:
        return text.read(), largest


def main():
    args = parse()
    width, height = (int(v) for v in args.screen.split("x"))
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    xvfb, display = start_xvfb(args.xvfb, args.screen)
    env = dict(os.environ, DISPLAY=display, PV_PLUGIN_PATH=args.plugin_dir)
    try:
        output, largest = run_paraview(args, env)
    finally:
        stop(xvfb)
    print(output, flush=True)
    print("screen %dx%d, largest main window %dx%d" % (width, height, largest[0], largest[1]),
          flush=True)
    if largest[1] == 0:
        raise RuntimeError("no ParaView main window was seen")
    if largest[1] > height or largest[0] > width:
        raise RuntimeError("the main window grew past the %dx%d screen: %dx%d"
                           % (width, height, largest[0], largest[1]))
    failed = [f for f in FAILURES if f in output]
    if "is finished. Success =  true" not in output or failed:
        raise RuntimeError("the GUI playback failed: %s" % (", ".join(failed) or "not finished"))
    print("PASSED")


main()
