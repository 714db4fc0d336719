#!/usr/bin/env python3
"""Compares re-run trials (NEW/LABEL/SCENARIO/trials.csv, e.g. a suite's shard) with the same
trials in OLD/LABEL/SCENARIO/trials.csv, every column but the timings (*_ms) and the commit
that computed the row (which differs by design when OLD was adopted). Scores may
differ by float round-off (up to 1e-5); any other difference fails (exit 1).
  scripts/compare-trials.py NEW_RUNS OLD_RUNS"""
import csv, pathlib, sys

new_root, old_root = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
same = rounded = differ = 0
worst = 0.0
for f in sorted(new_root.glob("*/*/trials.csv")):
    label, scen = f.parts[-3], f.parts[-2]
    old = {r["trial"]: r for r in csv.DictReader(open(old_root / label / scen / "trials.csv"))}
    for r in csv.DictReader(open(f)):
        o = old[r["trial"]]
        diffs = [k for k in r if not k.endswith("_ms") and k != "commit" and k in o and r[k] != o[k]]
        if diffs == ["score"] and abs(float(r["score"]) - float(o["score"])) <= 1e-5:
            rounded += 1
            worst = max(worst, abs(float(r["score"]) - float(o["score"])))
        elif diffs:
            differ += 1
            print(f"DIFF {label}/{scen} trial {r['trial']}: " + ", ".join(f"{k}: {o[k]} -> {r[k]}" for k in diffs[:8]))
        else:
            same += 1
print(f"{same + rounded + differ} trials re-run: {same} identical, {rounded} identical but for the score's "
      f"last digits (largest difference {worst:.1e}), {differ} different")
sys.exit(1 if differ else 0)
