"""gui.TestRaystageInspectorClientServer*: the ParaView GUI connected to a pvserver
it starts, driving the Raystage Inspector with recorded Qt events.

1. starts `mpiexec -np N pvserver` on a free port (ended by coreutils timeout
   even if this script is killed; always stopped at the end: SIGTERM, then
   SIGKILL to its process group);
2. runs `paraview --server-url=cs://localhost:PORT --plugins=Raystage
   --script=InspectorClientServerScene.py --test-script=<xml> --exit` (a
   Wavelet as Raystage with StageExportDirectory = <out>/server-export; the
   events open the inspector, capture, check 9 of 9 images gathered on the
   client, enlarge, switch channels, export into <out>/client-export and trace
   a pixel);
3. with --checker, RaystageCoreTests CheckStageExports <client-export> <server-export>: the 18
   client files, a non-black final colour, and every stage EXR equal to the
   server's export of the same capture (max abs difference 0).
Prints PASSED when all three hold.

With --measure (issue 24) it does all of that twice in one run, the client first
with RAYSTAGE_INSPECTOR_GATHER=full (every capture gathers every stage as full
floats, as before) and then as it is, reads the bytes and milliseconds the
inspector logs (--verbosity=INFO) and prints them: per capture (what Auto refresh does
after each render) the bytes gathered, the gather's and the whole capture's
milliseconds; the gathers of full floats (a stage enlarged, Export). It fails
unless a capture now gathers under 1/20 of the bytes it did.
"""
import re
import statistics
import argparse
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import raystage_processes as rp  # noqa: E402 (testing/python, plain Python)

STARTUP_SECONDS = 90
CLIENT_SECONDS = 200
SERVER_LIFETIME_SECONDS = 280
FAILURES = ("event FAILED", "Couldn't find object", "Unhandled error", "Failed Image Test",
            "Success =  false")


def parse():
    parser = argparse.ArgumentParser()
    for name in ("paraview", "pvserver", "mpiexec", "plugin", "plugin-dir", "xml", "scene",
                 "out"):
        parser.add_argument("--" + name, required=True)
    parser.add_argument("--checker", default="", help="RaystageCoreTests: compare the exports")
    parser.add_argument("--ranks", type=int, default=1)
    parser.add_argument("--measure", action="store_true")
    return parser.parse_args()


def environment(args, gather=None):
    env = {k: v for k, v in rp.child_environment().items()
           if not k.startswith("RAYSTAGE_INSPECTOR_")}
    env.update(PV_PLUGIN_PATH=args.plugin_dir, RAYSTAGE_PLUGIN=args.plugin,
               RAYSTAGE_SERVER_EXPORT=os.path.join(args.out, "server-export"))
    if gather:
        env["RAYSTAGE_INSPECTOR_GATHER"] = gather
    return env


def start_server(args, port):
    log_path = os.path.join(args.out, "pvserver.log")
    command = rp.pvserver_command(args.mpiexec, args.pvserver, args.ranks, port,
                                  SERVER_LIFETIME_SECONDS)
    server, log = rp.start_logged(command, log_path, environment(args))
    if rp.wait_until_listening(server, log_path, STARTUP_SECONDS):
        return server, log
    rp.stop_server(server, log)
    raise RuntimeError("pvserver did not listen (see %s)" % log_path)


def run_client(args, port, gather=None):
    command = [args.paraview, "--dr", "--plugins=Raystage",
               "--server-url=cs://localhost:%d" % port, "--script=" + args.scene,
               "--test-directory=" + args.out, "--test-script=" + args.xml, "--exit"]
    if args.measure:
        command.insert(1, "--verbosity=INFO")
    print("running: " + " ".join(command), flush=True)
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            env=environment(args, gather), timeout=CLIENT_SECONDS,
                            start_new_session=True)
    output = result.stdout.decode(errors="replace")
    print(output, flush=True)
    failed = [f for f in FAILURES if f in output]
    if "is finished. Success =  true" not in output or failed:
        raise RuntimeError("the GUI playback failed: %s" % (", ".join(failed) or "not finished"))
    return output


GATHER = re.compile(r"capture (\d+), (\d+) of 9 stages \((display|full)\)\. Gathered (\d+) bytes"
                    r".* in ([0-9.]+) ms")
SHOWN = re.compile(r"capture (\d+) shown in ([0-9.]+) ms \(its render ([0-9.]+) ms\)")


def summarise(label, output):
    """Prints and returns the gathers and captures the inspector logged."""
    gathers = [(m.group(3), int(m.group(2)), int(m.group(4)), float(m.group(5)))
               for m in GATHER.finditer(output)]
    shown = [(float(m.group(2)), float(m.group(3))) for m in SHOWN.finditer(output)]
    captures = [g for g in gathers if g[0] == "display"]
    if not captures or not shown:
        raise RuntimeError("%s: the inspector logged no capture" % label)
    print("%s: %d captures, each gathered %s bytes in %s ms; a capture took %s ms in all "
          "(its render %s ms)" % (label, len(captures), "/".join(str(g[2]) for g in captures),
                                 "/".join("%.0f" % g[3] for g in captures),
                                 "/".join("%.0f" % t[0] for t in shown),
                                 "/".join("%.0f" % t[1] for t in shown)), flush=True)
    for kind, stages, size, ms in gathers:
        if kind == "full":
            print("%s: full floats of %d stage(s): %d bytes in %.0f ms" % (label, stages, size, ms))
    return statistics.median(g[2] for g in captures), statistics.median(t[0] for t in shown)


def run_once(args, gather=None):
    """Server, client and export check; returns the client's output."""
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    port = rp.free_port()
    server, log = start_server(args, port)
    try:
        output = run_client(args, port, gather)
    finally:
        rp.stop_server(server, log)
    if not args.checker:
        print("PASSED")
        return
    check = subprocess.run([args.checker, "CheckStageExports",
                            os.path.join(args.out, "client-export"),
                            os.path.join(args.out, "server-export")],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=60)
    print(check.stdout.decode(errors="replace"), flush=True)
    if check.returncode != 0:
        raise RuntimeError("the client's export is not the server's")
    return output


def main():
    args = parse()
    if not args.measure:
        run_once(args)
        print("PASSED")
        return
    figures = {}
    for label, gather in (("before (every stage as full floats)", "full"), ("now", None)):
        figures[label] = summarise(label, run_once(args, gather))  # in the same folder, in turn
    (before_bytes, before_ms), (now_bytes, now_ms) = figures.values()
    print("a capture (what Auto refresh adds to each render): %d -> %d bytes (%.0f x fewer), "
          "%.0f -> %.0f ms" % (before_bytes, now_bytes, before_bytes / now_bytes, before_ms,
                               now_ms), flush=True)
    if now_bytes * 20 > before_bytes:
        raise RuntimeError("a capture still gathers %d of %d bytes" % (now_bytes, before_bytes))
    print("PASSED")


main()
