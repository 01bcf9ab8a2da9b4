#!/usr/bin/env python3
"""Smoke test of raystage-bench: one small run, then its files and results.json.

    check_bench_output.py RAYSTAGE_BENCH OUT_DIR

Runs `RAYSTAGE_BENCH --quick --size 64 64 --datasets ml41 --out OUT_DIR` and checks
that results.json, results.csv, results.md, error_vs_time.png and the reference
images exist, that results.json is a list of objects with exactly the documented
keys and sane values, and that the CSV has the same rows.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

KEYS = {"renderer", "dataset", "width", "height", "sampling_rate", "error_target",
        "classification", "ess",
        "ms_per_frame", "rmse", "max_abs", "psnr", "samples_per_pixel"}


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def main():
    if len(sys.argv) != 3:
        fail("usage: check_bench_output.py RAYSTAGE_BENCH OUT_DIR")
    bench, out = sys.argv[1], sys.argv[2]
    shutil.rmtree(out, ignore_errors=True)
    command = [bench, "--quick", "--size", "64", "64", "--datasets", "ml41", "--out", out,
               "--error-targets", "2"]
    print(" ".join(command), flush=True)
    result = subprocess.run(command, timeout=110)
    if result.returncode != 0:
        fail("raystage-bench returned %d" % result.returncode)

    for name in ("results.json", "results.csv", "results.md", "error_vs_time.png",
                 "reference-ml41.exr", "reference-ml41.png"):
        path = os.path.join(out, name)
        if not os.path.isfile(path) or os.path.getsize(path) == 0:
            fail("missing or empty: " + path)
    with open(os.path.join(out, "error_vs_time.png"), "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            fail("error_vs_time.png is not a PNG")

    with open(os.path.join(out, "results.json")) as f:
        rows = json.load(f)
    if not isinstance(rows, list) or not rows:
        fail("results.json is not a non-empty list")
    for row in rows:
        if not isinstance(row, dict) or set(row) != KEYS:
            fail("a row's keys are %s, expected %s" % (sorted(row), sorted(KEYS)))
        if row["renderer"] not in ("raystage", "vtk-gpu"):
            fail("renderer %r" % row["renderer"])
        if row["dataset"] != "ml41" or row["width"] != 64 or row["height"] != 64:
            fail("dataset/size of %r" % row)
        if not isinstance(row["ess"], bool):
            fail("ess is not a boolean: %r" % row)
        for key in ("sampling_rate", "error_target", "ms_per_frame", "rmse", "max_abs", "psnr",
                    "samples_per_pixel"):
            value = row[key]
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                fail("%s is not a finite number: %r" % (key, row))
        if not (row["ms_per_frame"] > 0 and 0 <= row["rmse"] <= row["max_abs"] <= 1
                and row["samples_per_pixel"] > 0):
            fail("implausible values: %r" % row)
    renderers = {row["renderer"] for row in rows}
    if renderers != {"raystage", "vtk-gpu"}:
        fail("expected rows of both renderers, got %s" % sorted(renderers))
    classifications = {row["classification"] for row in rows if row["renderer"] == "raystage"}
    if not {"tf1d", "preintegrated"} <= classifications:
        fail("raystage classifications: %s" % sorted(classifications))
    rates = sorted({row["sampling_rate"] for row in rows if row["error_target"] == 0})
    targeted = [row for row in rows if row["error_target"] == 2]
    if sorted(row["classification"] for row in targeted) != ["preintegrated", "tf1d"]:
        fail("--error-targets 2: expected a TF1D and a PreIntegrated row, got %r" % targeted)
    if rates != [0.5, 1, 2, 4]:
        fail("--quick rates: %s" % rates)

    with open(os.path.join(out, "results.csv")) as f:
        table = list(csv.DictReader(f))
    if len(table) != len(rows) or set(table[0]) != KEYS:
        fail("results.csv does not match results.json")
    with open(os.path.join(out, "results.md")) as f:
        markdown = f.read()
    if ("## ml41" not in markdown or "| renderer |" not in markdown
            or "Error targets" not in markdown or "at stock's RMSE" not in markdown):
        fail("results.md has no table for ml41")
    print("bench smoke test: %d rows, keys and files fine" % len(rows))


if __name__ == "__main__":
    main()
