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
    args = rt.parse_mpi_args()
    for ranks in (1,) + RANKS:
        render(args, ranks)
    failed = []
    worst = 0.0
    for name in [case[0] for case in CASES]:
        serial, errors = rt.rank_errors(args.temp, name, RANKS)
        content = float(abs(serial - [25.5, 25.5, 38.25]).mean())
        worst = max([worst] + errors)
        print("%-18s serial vs %s ranks: %s /255 (content %.1f/255)" % (
            name, "/".join(str(r) for r in RANKS), " ".join("%.2f" % e for e in errors), content))
        if max(errors) > TOLERANCE or content < 2.0:
            failed.append(name)
    rt.report_ranks(worst, TOLERANCE, failed)


if __name__ == "__main__":
    sys.exit(main())
