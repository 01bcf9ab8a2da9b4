"""Every compositing mode on several ranks equals the serial image: pvbatch
renders testing/python/raystage_modes_scene.py in one process, then under
`mpiexec -np 2`, `-np 3` and `-np 4` (uneven pieces of one Wavelet); each image
must be within 0.5/255 RMSE of the serial one, and each rank must hold about
its share of the volume texture (the largest rank at most 1.25 x the serial
bytes / ranks: ghost layers and uneven pieces). Covers the pieces' shared sample lattice,
the shared data range, the ranks' own combination of MIP/MinIP/Average/Additive,
first-hit colours in whole-dataset coordinates, ISO crossings at shared faces,
MIDA's pieces continuing one another's rays in order, and gradients read from
ghost layers; and a volume only rank 0 reads (no rank may wait for the
others, which never render it)."""
import argparse
import os
import sys

import raystage_testing as rt
from raystage_modes_scene import CASES, READER_CASES

TOLERANCE = 0.5
RANKS = (2, 3, 4)
SHARE_SLACK = 1.25


def render(args, ranks):
    output = rt.run_pvbatch(args, "raystage_modes_scene.py", ranks)
    for line in output.splitlines():
        if line.startswith("TEXTURE "):
            fields = dict(item.split("=") for item in line.split()[1:])
            return int(fields["all"]), int(fields["largest"])
    raise RuntimeError("pvbatch on %d ranks printed no texture bytes" % ranks)


def check_texture_shares(textures):
    """Each rank uploads only its piece: the largest rank's bytes near 1/N of the serial."""
    serial = textures[1][0]
    failed = []
    for ranks in RANKS:
        total, largest = textures[ranks]
        print("texture bytes: serial %d; %d ranks: all %d, largest rank %d (%.2f of serial/N)" % (
            serial, ranks, total, largest, largest * ranks / float(max(serial, 1))))
        if serial <= 0 or largest > SHARE_SLACK * serial / ranks:
            failed.append("texture share on %d ranks" % ranks)
    return failed


def main():
    args = rt.parse_mpi_args()
    textures = {ranks: render(args, ranks) for ranks in (1,) + RANKS}
    failed = check_texture_shares(textures)
    worst = 0.0
    for name in [case[0] for case in CASES] + [case[0] for case in READER_CASES]:
        errors = rt.rank_errors(args.temp, name, RANKS)[1]
        worst = max([worst] + errors)
        print("%-18s serial vs %s ranks: %s /255" % (
            name, "/".join(str(r) for r in RANKS), " ".join("%.2f" % e for e in errors)))
        if max(errors) > TOLERANCE:
            failed.append(name)
    rt.report_ranks(worst, TOLERANCE, failed)


if __name__ == "__main__":
    sys.exit(main())
