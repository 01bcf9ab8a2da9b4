"""Every compositing mode on several ranks equals the serial image: pvbatch
renders testing/python/raystage_modes_scene.py in one process, then under
`mpiexec -np 2` and `-np 3` (uneven pieces of one Wavelet); each image must be
within 1/255 RMSE of the serial one. Covers the pieces' shared sample lattice,
the shared data range, the ranks' own combination of MIP/MinIP/Average/Additive,
first-hit colours in whole-dataset coordinates, ISO crossings at shared faces,
MIDA's pieces continuing one another's rays in order, and gradients read from
ghost layers; and a volume only rank 0 reads (no rank may wait for the
others, which never render it)."""
import argparse
import os
import subprocess
import sys

import raystage_testing as rt
from raystage_modes_scene import CASES, READER_CASES

TOLERANCE = 1.0


def render(args, ranks):
    here = os.path.dirname(os.path.abspath(__file__))
    command = [args.pvbatch, "--force-offscreen-rendering",
               os.path.join(here, "raystage_modes_scene.py"), "--plugin", args.plugin,
               "--temp", args.temp, "--out", args.temp]
    if ranks > 1:
        command = [args.mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + \
            command
    # Without this process's MPI singleton variables (pvpython initialised MPI).
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "PMI_"))}
    env["PYTHONPATH"] = here
    result = subprocess.run(command, env=env, timeout=240, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, universal_newlines=True)
    print(result.stdout[-2000:])
    if result.returncode != 0:
        raise RuntimeError("pvbatch on %d ranks failed (%d)" % (ranks, result.returncode))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--temp", required=True)
    parser.add_argument("--pvbatch", required=True)
    parser.add_argument("--mpiexec", required=True)
    args, _ = parser.parse_known_args()
    os.makedirs(args.temp, exist_ok=True)
    for ranks in (1, 2, 3):
        render(args, ranks)
    worst = 0.0
    failed = []
    for name in [case[0] for case in CASES] + [case[0] for case in READER_CASES]:
        serial = rt.read_png("%s/%s-1.png" % (args.temp, name))
        errors = [rt.rmse(serial, rt.read_png("%s/%s-%d.png" % (args.temp, name, ranks)))
                  for ranks in (2, 3)]
        worst = max([worst] + errors)
        print("%-18s serial vs 2 ranks %.2f/255, vs 3 ranks %.2f/255" % (name, errors[0], errors[1]))
        if max(errors) > TOLERANCE:
            failed.append(name)
    print("worst %.2f/255 (tolerance %.1f)" % (worst, TOLERANCE))
    if failed:
        raise RuntimeError("on several ranks these differ from the serial image: " +
                           ", ".join(failed))
    print("PASSED")


if __name__ == "__main__":
    sys.exit(main())
