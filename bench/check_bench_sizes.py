#!/usr/bin/env python3
"""Test of raystage-bench's size rows and --tf (a ParaView preset JSON).

    check_bench_sizes.py RAYSTAGE_BENCH PRESET OUT_DIR

1. A malformed preset is refused before anything renders (exit code 2, a message).
2. `RAYSTAGE_BENCH --size 64 64 --datasets sparse64u8 --tf PRESET --out OUT_DIR`: the size
   rows of the small size dataset (reference, raystage, vtk-gpu, each in a child process)
   with the preset as the transfer function. Checks sizes.csv (one row per mapper, measured,
   plausible memory, texture bytes, times and RMSE against the reference) and the "sizes"
   table and the preset's sentence in results.md.
"""
import csv
import math
import os
import shutil
import subprocess
import sys


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def check_bad_preset(bench, out):
    os.makedirs(out, exist_ok=True)
    bad = os.path.join(out, "bad-preset.json")
    with open(bad, "w") as f:
        f.write('[{"Name": "broken", "RGBPoints": [0, 1, 0]}]')
    result = subprocess.run([bench, "--tf", bad, "--out", out], capture_output=True, text=True,
                            timeout=60)
    if result.returncode != 2 or "RGBPoints" not in result.stderr:
        fail("a malformed preset: exit %d, stderr %r" % (result.returncode, result.stderr))
    print("malformed preset refused: " + result.stderr.strip())


def number(row, key):
    value = float(row[key])
    if not math.isfinite(value):
        fail("%s is not finite: %r" % (key, row))
    return value


def check_row(row):
    if row["status"] != "ok":
        fail("row not measured: %r" % row)
    if row["dataset"] != "sparse64u8" or row["voxels"] != str(64 ** 3) or \
            row["type"] != "unsigned char":
        fail("dataset, voxels or type of %r" % row)
    growth, peak = number(row, "host_growth_mib"), number(row, "peak_mib")
    first = number(row, "first_image_s")
    if not (peak > 0 and -64 < growth < peak and 0 < first < 60):
        fail("implausible memory or time: %r" % row)
    if row["mapper"] == "reference":
        return
    texture, ms = number(row, "texture_mib"), number(row, "ms_per_frame")
    expected = 0.25 if row["mapper"] == "vtk-gpu" else None  # 64^3 bytes for the stock mapper
    if not (0 < texture <= 1.0 + 1e-9) or (expected and abs(texture - expected) > 1e-9):
        fail("texture MiB of %r" % row)
    if not (ms > 0 and int(row["frames"]) >= 2):
        fail("ms/frame or frames of %r" % row)
    rmse = number(row, "rmse")
    if row["rmse_against"] != "reference" or not 0 <= rmse < 0.1:
        fail("RMSE against the reference of %r" % row)


def main():
    if len(sys.argv) != 4:
        fail("usage: check_bench_sizes.py RAYSTAGE_BENCH PRESET OUT_DIR")
    bench, preset, out = sys.argv[1:]
    shutil.rmtree(out, ignore_errors=True)
    check_bad_preset(bench, out)
    command = [bench, "--size", "64", "64", "--datasets", "sparse64u8", "--tf", preset,
               "--out", out]
    print(" ".join(command), flush=True)
    result = subprocess.run(command, timeout=100)
    if result.returncode != 0:
        fail("raystage-bench returned %d" % result.returncode)
    with open(os.path.join(out, "sizes.csv")) as f:
        rows = list(csv.DictReader(f))
    if sorted(r["mapper"] for r in rows) != ["raystage", "reference", "vtk-gpu"]:
        fail("expected one row per mapper: %r" % rows)
    for row in rows:
        check_row(row)
    with open(os.path.join(out, "results.md")) as f:
        markdown = f.read()
    for text in ("## sizes", "| dataset | voxels | type | mapper | host growth MiB",
                 'ParaView preset "Raystage bench test',
                 "rescaled from its range [0, 1] to the data range [0, "):
        if text not in markdown:
            fail("results.md lacks %r" % text)
    print("bench sizes/--tf test: %d rows fine" % len(rows))


if __name__ == "__main__":
    main()
