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
"""
import argparse
import os
import shutil
import signal
import socket
import subprocess
import sys
import time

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
    return parser.parse_args()


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def environment(args):
    # A child mpiexec must not inherit an MPI singleton's settings.
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PMI_"))}
    env.update(PV_PLUGIN_PATH=args.plugin_dir, RAYSTAGE_PLUGIN=args.plugin,
               RAYSTAGE_SERVER_EXPORT=os.path.join(args.out, "server-export"))
    return env


def start_server(args, port):
    log_path = os.path.join(args.out, "pvserver.log")
    log = open(log_path, "w")
    command = ["timeout", "--kill-after=10", str(SERVER_LIFETIME_SECONDS), args.mpiexec,
               "--allow-run-as-root", "--oversubscribe", "-np", str(args.ranks), args.pvserver,
               "--force-offscreen-rendering", "--server-port=%d" % port]
    print("starting: " + " ".join(command), flush=True)
    server = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT,
                              env=environment(args), start_new_session=True)
    deadline = time.time() + STARTUP_SECONDS
    while time.time() < deadline:
        with open(log_path) as text:
            if "Accepting connection" in text.read():
                return server, log
        if server.poll() is not None:
            break
        time.sleep(0.25)
    stop_server(server, log)
    raise RuntimeError("pvserver did not listen (see %s)" % log_path)


def stop_server(server, log):
    try:
        server.wait(timeout=5)
    except subprocess.TimeoutExpired:
        for sig, wait in ((signal.SIGTERM, 10), (signal.SIGKILL, 10)):
            try:
                os.killpg(server.pid, sig)
                server.wait(timeout=wait)
                break
            except (ProcessLookupError, subprocess.TimeoutExpired):
                pass
    log.close()
    print("server stopped (exit code %s)" % server.returncode, flush=True)


def run_client(args, port):
    command = [args.paraview, "--dr", "--plugins=Raystage",
               "--server-url=cs://localhost:%d" % port, "--script=" + args.scene,
               "--test-directory=" + args.out, "--test-script=" + args.xml, "--exit"]
    print("running: " + " ".join(command), flush=True)
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            env=environment(args), timeout=CLIENT_SECONDS,
                            start_new_session=True)
    output = result.stdout.decode(errors="replace")
    print(output, flush=True)
    failed = [f for f in FAILURES if f in output]
    if "is finished. Success =  true" not in output or failed:
        raise RuntimeError("the GUI playback failed: %s" % (", ".join(failed) or "not finished"))


def main():
    args = parse()
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    port = free_port()
    server, log = start_server(args, port)
    try:
        run_client(args, port)
    finally:
        stop_server(server, log)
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
    print("PASSED")


main()
