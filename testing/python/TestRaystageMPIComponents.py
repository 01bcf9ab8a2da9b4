"""Multi-component volumes on several ranks equal the serial image: pvbatch
renders testing/python/raystage_components_scene.py in one process, then under
`mpiexec -np 2` and `-np 3` (uneven pieces, each with its own component
ranges): direct RGBA (Map Scalars off), luminance-alpha (Map Scalars off, and
Multi Components Mapping), independent components (coloured by one component
of a vector) and a separate opacity array. Each image must be within 1/255
RMSE of the serial one: every piece normalises each component over the range
all ranks share, not its own."""
import argparse
import os
import sys

import raystage_testing as rt
from raystage_components_scene import CASES

TOLERANCE = 1.0
RANKS = (2, 3)


def render(args, ranks):
    if "images" not in rt.run_pvbatch(args, "raystage_components_scene.py", ranks):
        raise RuntimeError("pvbatch on %d ranks wrote no images" % ranks)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--temp", required=True)
    parser.add_argument("--pvbatch", required=True)
    parser.add_argument("--mpiexec", required=True)
    args, _ = parser.parse_known_args()
    os.makedirs(args.temp, exist_ok=True)
    for ranks in (1,) + RANKS:
        render(args, ranks)
    failed = []
    worst = 0.0
    for name in [case[0] for case in CASES]:
        serial = rt.read_png("%s/%s-1.png" % (args.temp, name))
        content = float(abs(serial - [25.5, 25.5, 38.25]).mean())
        errors = [rt.rmse(serial, rt.read_png("%s/%s-%d.png" % (args.temp, name, ranks)))
                  for ranks in RANKS]
        worst = max([worst] + errors)
        print("%-18s serial vs %s ranks: %s /255 (content %.1f/255)" % (
            name, "/".join(str(r) for r in RANKS), " ".join("%.2f" % e for e in errors), content))
        if max(errors) > TOLERANCE or content < 2.0:
            failed.append(name)
    print("worst %.2f/255 (tolerance %.1f)" % (worst, TOLERANCE))
    if failed:
        raise RuntimeError("on several ranks these differ from the serial image: " +
                           ", ".join(failed))
    print("PASSED")


if __name__ == "__main__":
    sys.exit(main())
