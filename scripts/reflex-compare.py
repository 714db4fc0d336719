#!/usr/bin/env python3
"""Before/after table of the execution-realism change: for every cell run in AFTER
(<planner>/<scenario>/trials.csv), the same cell of BEFORE (the published runs of the old
execution, the same trial seeds): success, outcome counts, how many trials the reflex stopped
and in which phase, the peak finger speed, and the exact McNemar test on the paired trials.

usage: scripts/reflex-compare.py BEFORE_RUNS AFTER_RUNS > before-after.md
"""
import csv
import math
import sys
from collections import Counter
from pathlib import Path


def rows(path):
    with open(path, newline="") as f:
        return {int(r["trial"]): r for r in csv.DictReader(f)}


def mcnemar(b, c):
    """Exact two-sided McNemar p on b, c discordant pairs."""
    n = b + c
    if n == 0:
        return 1.0
    k = min(b, c)
    p = sum(math.comb(n, i) for i in range(k + 1)) / 2**n
    return min(1.0, 2 * p)


def counts(rs):
    c = Counter(r["outcome"] for r in rs)
    return ", ".join(f"{n} {o.replace('_', ' ')}" for o, n in c.most_common() if o != "success")


def main():
    before_dir, after_dir = Path(sys.argv[1]), Path(sys.argv[2])
    out = ["# The execution-realism change, cell by cell", "",
           f"Before: `{before_dir}` (the published runs, old execution). After: `{after_dir}` (collision reflex, "
           "speed-limited finger drive, piles at rest). Same trial seeds; only trials present in both are compared.", "",
           "| planner | scenario | trials | success before | success after | outcomes before | outcomes after | reflex trips (phase) | not arrived before | peak finger speed before / after (m/s) | only before / only after | McNemar p |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for tf in sorted(after_dir.glob("*/*/trials.csv")):
        planner, scenario = tf.parent.parent.name, tf.parent.name
        bf = before_dir / planner / scenario / "trials.csv"
        if not bf.exists():
            continue
        a, b = rows(tf), rows(bf)
        common = sorted(set(a) & set(b))
        if not common:
            continue
        ra, rb = [a[t] for t in common], [b[t] for t in common]
        sa = sum(r["outcome"] == "success" for r in ra)
        sb = sum(r["outcome"] == "success" for r in rb)
        only_b = sum(b[t]["outcome"] == "success" and a[t]["outcome"] != "success" for t in common)
        only_a = sum(a[t]["outcome"] == "success" and b[t]["outcome"] != "success" for t in common)
        phases = Counter(r["reflex_phase"] for r in ra if r["outcome"] == "collision")
        trips = sum(phases.values())
        ph = ", ".join(f"{p} {n}" for p, n in phases.most_common())
        not_arrived = sum(r.get("arrived") == "0" for r in rb)
        speeds_a = [float(r["peak_finger_speed"]) for r in ra if r.get("peak_finger_speed")]
        peak_a = f"{max(speeds_a):.4f}" if speeds_a else "-"
        out.append(f"| {planner} | {scenario} | {len(common)} | {sb} ({100*sb/len(common):.1f}%) | {sa} ({100*sa/len(common):.1f}%) | "
                   f"{counts(rb)} | {counts(ra)} | {trips}" + (f" ({ph})" if ph else "") + f" | {not_arrived} | - / {peak_a} | {only_b} / {only_a} | {mcnemar(only_b, only_a):.2g} |")
    out += ["", "The old execution recorded the finger speed only while closing, so its peak over every phase is not known (`-`).", ""]
    print("\n".join(out))


if __name__ == "__main__":
    main()
