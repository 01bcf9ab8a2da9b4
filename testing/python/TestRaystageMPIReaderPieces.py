"""Every compositing mode on reader-split pieces equals the serial image:
testing/python/raystage_reader_scene.py (a Marschner-Lobb .vti written here and
../shared/data volumes where present, read by ParaView's XMLImageDataReader,
which the pipeline splits into pieces) rendered by pvbatch in one process, then
under `mpiexec -np N pvbatch` for N in --ranks and by a pvpython client of
`mpiexec -np N pvserver` for N in --server-ranks. Each Raystage image must be
within 0.5/255 RMSE of the serial one; stock Volume's images (Composite, shaded,
Isosurface) are reported beside them, not checked. The ctest runs 2 and 3 ranks
of pvbatch and 2 of pvserver; the 4-rank sweep is the same script with
--ranks 2,3,4 --server-ranks 2,3,4 (README, "Several ranks")."""
import argparse
import os
import subprocess
import sys

import raystage_processes as rp
import raystage_testing as rt

TOLERANCE = 0.5
STARTUP_SECONDS = 90
SERVER_LIFETIME_SECONDS = 400
PVBATCH_SECONDS = 400


def parse():
    parser = argparse.ArgumentParser()
    for name in ("plugin", "temp", "pvbatch", "mpiexec"):
        parser.add_argument("--" + name, required=True)
    parser.add_argument("--pvserver", default="")
    parser.add_argument("--pvpython", default="pvpython")
    parser.add_argument("--ranks", default="2,3")
    parser.add_argument("--server-ranks", default="2")
    args, _ = parser.parse_known_args()
    os.makedirs(args.temp, exist_ok=True)
    args.ranks = [int(r) for r in args.ranks.split(",") if r]
    args.server_ranks = [int(r) for r in args.server_ranks.split(",") if r] \
        if args.pvserver else []
    return args


def print_times(output):
    for line in output.splitlines():
        if line.startswith("MS "):
            print("ms/frame %s" % line[3:])


def case_names(output):
    for line in output.splitlines():
        if line.startswith("CASES "):
            return line.split()[1:]
    raise RuntimeError("the scene printed no cases")


def render_client_server(args, ranks):
    """The scene through a pvpython client of `mpiexec -np <ranks> pvserver`."""
    port = rp.free_port()
    log_path = "%s/ReaderPieces-pvserver%d.log" % (args.temp, ranks)
    server = rp.start_logged(
        rp.pvserver_command(args.mpiexec, args.pvserver, ranks, port, SERVER_LIFETIME_SECONDS),
        log_path, rp.child_environment())
    try:
        if not rp.wait_until_listening(server[0], log_path, STARTUP_SECONDS):
            raise RuntimeError("pvserver on %d ranks did not listen (see %s)" % (ranks, log_path))
        here = os.path.dirname(os.path.abspath(__file__))
        env = rp.child_environment()
        env["PYTHONPATH"] = here
        result = subprocess.run(
            [args.pvpython, "--force-offscreen-rendering",
             os.path.join(here, "raystage_reader_scene.py"), "--connect", str(port),
             "--plugin", args.plugin, "--temp", args.temp, "--out", args.temp],
            env=env, timeout=SERVER_LIFETIME_SECONDS - 30, stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT, universal_newlines=True)
        print(result.stdout[-1500:])
        print_times(result.stdout)
        if result.returncode != 0 or "pvserver%d:" % ranks not in result.stdout:
            raise RuntimeError("the client of pvserver on %d ranks failed" % ranks)
    finally:
        rp.stop_server(*server)


def compare(args, names, suffixes):
    """Prints each case's RMSE against serial per run; returns the failed Raystage cases."""
    failed = []
    print("%-24s %s  (RMSE /255 against serial; stock Volume not checked)" % (
        "case", "  ".join("%10s" % s for s in suffixes)))
    for name in names:
        serial = rt.read_png("%s/%s-1.png" % (args.temp, name))
        errors = [rt.rmse(serial, rt.read_png("%s/%s-%s.png" % (args.temp, name, s)))
                  for s in suffixes]
        stock = "-Stock-" in name
        print("%-24s %s%s" % (name, "  ".join("%10.3f" % e for e in errors),
                              "  (stock)" if stock else ""))
        if not stock and max(errors) > TOLERANCE:
            failed.append(name)
    return failed


def main():
    args = parse()
    ml = os.path.join(args.temp, "raystage-reader-ml.vti")
    if os.path.exists(ml):
        os.remove(ml)  # the serial run writes it
    outputs = [rt.run_pvbatch(args, "raystage_reader_scene.py", 1, PVBATCH_SECONDS)]
    names = case_names(outputs[0])
    suffixes = []
    for ranks in args.ranks:
        outputs.append(rt.run_pvbatch(args, "raystage_reader_scene.py", ranks, PVBATCH_SECONDS))
        suffixes.append(str(ranks))
    for ranks in args.server_ranks:
        render_client_server(args, ranks)
        suffixes.append("pvserver%d" % ranks)
    for output in outputs:
        print_times(output)
    failed = compare(args, names, suffixes)
    worst = max(rt.rmse(rt.read_png("%s/%s-1.png" % (args.temp, n)),
                        rt.read_png("%s/%s-%s.png" % (args.temp, n, s)))
                for n in names if "-Stock-" not in n for s in suffixes)
    rt.report_ranks(worst, TOLERANCE, failed)


if __name__ == "__main__":
    sys.exit(main())
