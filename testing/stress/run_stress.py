#!/usr/bin/env python3
"""Runs the hostile-input suite: every case of raystage-stress in its own process.

Each case runs as `raystage-stress --case NAME` with a timeout. Its last line,
RESULT<TAB>kind<TAB>message, gives the outcome (OK, ERROR = one clear message,
BLACK, NAN, WRONG); the driver adds CRASH (killed by a signal, or no RESULT line)
and HANG (the timeout passed). Prints the table, writes it to OUT/stress-results.md
(and each case's output to OUT/logs/NAME.log) and fails if any case is not OK or ERROR.
"""
import argparse
import os
import signal
import subprocess
import sys
import time

PASSING = ("OK", "ERROR")
LABELS = {"OK": "image OK", "ERROR": "clear error"}


def list_cases(exe):
    out = subprocess.run([exe, "--list"], check=True, capture_output=True, text=True).stdout
    return [line.split("\t") for line in out.splitlines() if line.strip()]


def run_case(exe, name, timeout, logs):
    start = time.monotonic()
    proc = subprocess.Popen([exe, "--case", name], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, errors="replace",
                            start_new_session=True)
    try:
        output, _ = proc.communicate(timeout=timeout)
        code = proc.returncode
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        output, _ = proc.communicate()
        code = None
    seconds = time.monotonic() - start
    with open(os.path.join(logs, name + ".log"), "w") as log:
        log.write(output)
    if code is None:
        return "HANG", "no end after %d s" % timeout, seconds
    results = [l for l in output.splitlines() if l.startswith("RESULT\t")]
    if code < 0 or not results:
        why = "signal %s" % signal.Signals(-code).name if code < 0 else "exit %d" % code
        tail = " / ".join(l for l in output.splitlines()[-3:] if l.strip())
        return "CRASH", "%s without a result; last output: %s" % (why, tail[:300]), seconds
    _, kind, message = (results[-1].split("\t", 2) + [""])[:3]
    return kind, message, seconds


def table(rows):
    lines = ["| case | outcome | seconds | message |", "|---|---|---:|---|"]
    for name, kind, message, seconds in rows:
        text = message.replace("|", "/")
        lines.append("| %s | %s | %.1f | %s |" % (name, LABELS.get(kind, kind), seconds, text))
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--exe", required=True, help="the raystage-stress executable")
    parser.add_argument("--out", required=True, help="folder for stress-results.md and logs")
    parser.add_argument("--timeout", type=float, default=60, help="seconds per case")
    parser.add_argument("--quick", action="store_true", help="leave out the slow cases")
    parser.add_argument("-R", "--regex", default="", help="only cases whose name holds this")
    args = parser.parse_args()

    logs = os.path.join(args.out, "logs")
    os.makedirs(logs, exist_ok=True)
    cases = [c for c in list_cases(args.exe)
             if (not args.quick or c[2] != "slow") and args.regex in c[0]]
    rows = []
    start = time.monotonic()
    for name, _group, _speed in cases:
        kind, message, seconds = run_case(args.exe, name, args.timeout, logs)
        rows.append((name, kind, message, seconds))
        print("%-48s %-11s %5.1fs  %s" % (name, LABELS.get(kind, kind), seconds, message[:160]),
              flush=True)
    total = time.monotonic() - start
    counts = {}
    for row in rows:
        counts[row[1]] = counts.get(row[1], 0) + 1
    summary = ", ".join("%d %s" % (n, LABELS.get(k, k)) for k, n in sorted(counts.items()))
    failed = [r for r in rows if r[1] not in PASSING]
    report = "# Raystage hostile-input suite\n\n%d cases%s in %.0f s: %s.\n\n%s\n" % (
        len(rows), " (quick subset)" if args.quick else "", total, summary, table(rows))
    with open(os.path.join(args.out, "stress-results.md"), "w") as f:
        f.write(report)
    print("\n%d cases in %.0f s: %s; %d failed. Table: %s" % (
        len(rows), total, summary, len(failed), os.path.join(args.out, "stress-results.md")))
    return 1 if failed or not rows else 0


if __name__ == "__main__":
    sys.exit(main())
