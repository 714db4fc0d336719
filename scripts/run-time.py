#!/usr/bin/env python3
"""Worker time of finished runs (planning + simulation + settling, from trials.csv), per run
folder and in all, and the wall time it makes on J workers if they stay busy. Usage:
  scripts/run-time.py [--workers J (default 2)] RUN_DIR_OR_SUITE_RUNS...
A folder holding trials.csv counts as one run; any other folder is searched for them, e.g.
  scripts/run-time.py results/paper-sim/runs results/ablation/runs"""
import csv, os, sys

args = sys.argv[1:]
workers = 2
if args[:1] == ["--workers"]:
    workers, args = int(args[1]), args[2:]
if not args:
    sys.exit(__doc__)
runs = []
for a in args:
    if os.path.exists(os.path.join(a, "trials.csv")):
        runs.append(a)
    else:
        runs += sorted(root for root, _, files in os.walk(a) if "trials.csv" in files)
total = 0.0
for run in runs:
    rows = list(csv.DictReader(open(os.path.join(run, "trials.csv"))))
    secs = sum(float(r["plan_ms"]) + float(r["sim_ms"]) + float(r["settle_ms"]) for r in rows) / 1000
    total += secs
    print(f"{run}: {len(rows)} trials, {secs / 3600:.2f} worker-hours ({secs / max(1, len(rows)):.1f} s a trial)")
print(f"all {len(runs)} runs: {total / 3600:.1f} worker-hours, {total / 3600 / workers:.1f} h of wall time on {workers} busy workers")
