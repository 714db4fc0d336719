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


PHASES = ["move", "pregrasp_wait", "approach", "grasp_wait", "close", "lift", "hold"]


def main():
    before_dir, after_dir = Path(sys.argv[1]), Path(sys.argv[2])
    out = ["# The execution-realism change, cell by cell", "",
           f"Before: `{before_dir}` (the published runs, old execution). After: `{after_dir}` (collision reflex, "
           "speed-limited finger drive, piles at rest). Same trial seeds; only trials present in both are compared.", "",
           "| planner | scenario | trials | success before | success after | outcomes before | outcomes after | reflex trips (phase) | not arrived before | peak finger speed before / after (m/s) | trials over 0.0505 m/s after | scenes not at rest before / re-dropped after / never at rest after | only before / only after | McNemar p |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    phase_rows = []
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
        speeds_b = [float(r["peak_finger_speed"]) for r in rb if r.get("peak_finger_speed")]
        peak_b = f"{max(speeds_b):.4f}" if speeds_b else "-"
        over = sum(v > 0.0505 for v in speeds_a)
        frozen_b = sum(r.get("scene_at_rest") == "0" for r in rb)
        redropped_a = sum(int(r.get("settle_rebuilds") or 0) > 0 for r in ra)
        never_a = sum(r["outcome"] == "sim_error" and r.get("n_objects") == "0" for r in ra)
        out.append(f"| {planner} | {scenario} | {len(common)} | {sb} ({100*sb/len(common):.1f}%) | {sa} ({100*sa/len(common):.1f}%) | "
                   f"{counts(rb)} | {counts(ra)} | {trips}" + (f" ({ph})" if ph else "") + f" | {not_arrived} | {peak_b} / {peak_a} | {over} | {frozen_b} / {redropped_a} / {never_a} | {only_b} / {only_a} | {mcnemar(only_b, only_a):.2g} |")
        by_phase = {}
        for r in ra:
            for part in filter(None, (r.get("finger_speed_by_phase") or "").split(";")):
                name, v = part.split("=")
                by_phase[name] = max(by_phase.get(name, 0.0), float(v))
        phase_rows.append(f"| {planner} | {scenario} | " + " | ".join(f"{by_phase[p]:.4f}" if p in by_phase else "-" for p in PHASES) + " |")
    out += ["", "Runs of the old execution recorded the finger speed only while closing, so their peak over every phase is not known (`-`).",
            "A scene not at rest before was frozen in motion after 6 s; after, a pile not at rest after 15 s is dropped again (up to 3 times), and one that never rests is a `sim_error` trial.", "",
            "Fastest finger per phase after, m/s (the hand's limit is 0.05):", "",
            "| planner | scenario | " + " | ".join(PHASES) + " |", "|---|---|" + "---|" * len(PHASES)] + phase_rows + [""]
    print("\n".join(out))


if __name__ == "__main__":
    main()
