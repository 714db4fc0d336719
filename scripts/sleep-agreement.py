#!/usr/bin/env python3
"""The sleeping study's summary (scripts/sleep-study.sh): the same trials without (OFF) and with
(ON) MuJoCo's sleeping (in settling and execution, or in execution only, as ON's run.json
says), paired by planner, scenario and trial.

    scripts/sleep-agreement.py OFF_RUNS ON_RUNS      (each holds LABEL/SCENARIO/trials.csv)

Per planner and in all: the trials, the outcome agreement (the same outcome: success,
collision, slip, ...), the success agreement, the executed-grasp agreement (the executed pose
within 1 mm and 1 degree), the discordant pairs (success only without sleeping / only with)
and the exact two-sided binomial test of their split. The speed issue's rule: sleeping is
adopted only if at least 98% of the outcomes agree and the discordant pairs show no direction
(p >= 0.05)."""
import csv
import json
import math
import sys
from pathlib import Path


def binom_two_sided(k, n):
    """Exact two-sided binomial p of k successes in n at p = 1/2 (the tables' convention: the
    probability of every split at most as likely as the one seen)."""
    if n == 0:
        return 1.0
    probs = [math.comb(n, i) / 2**n for i in range(n + 1)]
    return min(1.0, sum(p for p in probs if p <= probs[k] * (1 + 1e-9)))


def pose(r):
    return [float(r[k]) for k in ("x", "y", "z")], [float(r[k]) for k in ("qw", "qx", "qy", "qz")]


def same_grasp(a, b):
    """Both trials executed a grasp (an empty or nan pose: none) and the two poses agree."""
    if "" in (a["x"], b["x"]):
        return False
    (pa, qa), (pb, qb) = pose(a), pose(b)
    if any(math.isnan(v) for v in pa + pb):
        return False
    dist = math.dist(pa, pb)
    dot = min(1.0, abs(sum(x * y for x, y in zip(qa, qb))))
    return dist <= 1e-3 and math.degrees(2 * math.acos(dot)) <= 1.0


def sleeping_where(root):
    """Where the ON runs slept, from their run.json: settling and execution (`sleep = true`) or
    trial execution only (`sleep_execution = true`)."""
    run = json.load(open(next(Path(root).glob("*/*/run.json"))))
    if run.get("settle", {}).get("sleep"):
        return "settling and execution"
    if run.get("exec", {}).get("sleep"):
        return "trial execution only (the same settled scenes)"
    sys.exit(f"{root}: its runs did not sleep (run.json has neither settle.sleep nor exec.sleep)")


def rows(path):
    with open(path) as f:
        return {int(r["trial"]): r for r in csv.DictReader(f)}


def main():
    off_root, on_root = Path(sys.argv[1]), Path(sys.argv[2])
    per = {}
    for f in sorted(off_root.glob("*/*/trials.csv")):
        label, scen = f.parts[-3], f.parts[-2]
        g = on_root / label / scen / "trials.csv"
        if not g.exists():
            sys.exit(f"{g} is missing: run scripts/sleep-study.sh to the end")
        a, b = rows(f), rows(g)
        c = per.setdefault(label, [0, 0, 0, 0, 0, 0, 0.0, 0.0])
        for t in sorted(set(a) & set(b)):
            ra, rb = a[t], b[t]
            ok_a, ok_b = ra["outcome"] == "success", rb["outcome"] == "success"
            c[0] += 1
            c[1] += ra["outcome"] == rb["outcome"]
            c[2] += ok_a == ok_b
            c[3] += same_grasp(ra, rb)
            c[4] += ok_a and not ok_b
            c[5] += ok_b and not ok_a
            c[6] += (float(ra["settle_ms"]) + float(ra["sim_ms"])) / 1e3
            c[7] += (float(rb["settle_ms"]) + float(rb["sim_ms"])) / 1e3
    if not per:
        sys.exit(f"no trials.csv under {off_root}")
    print(f"# MuJoCo's sleeping in {sleeping_where(on_root)}: agreement with the trials without it\n")
    print("`scripts/sleep-study.sh` (benchmarks/suites/sleep-study.toml, dev split, seed 4), paired by")
    print("planner, scenario and trial. Executed grasp: the same pose within 1 mm and 1 degree.")
    print("Discordant: a success only without sleeping / only with it; p: exact two-sided binomial")
    print("test of their split. Settle + execute: worker seconds summed over the trials (wall")
    print("clock per trial: they move with whatever shared the cores, so they are no speed measure).\n")
    print("| planner | trials | same outcome | same success | same executed grasp | discordant (off only / on only) | p | settle + execute s, off / on |")
    print("|---|---:|---:|---:|---:|---|---:|---|")
    tot = [0] * 6 + [0.0, 0.0]
    for label, c in per.items():
        n = c[0]
        print(f"| {label} | {n} | {c[1]} ({100 * c[1] / n:.1f}%) | {c[2]} ({100 * c[2] / n:.1f}%) | {c[3]} ({100 * c[3] / n:.1f}%) | {c[4]} / {c[5]} | {binom_two_sided(c[4], c[4] + c[5]):.3g} | {c[6]:.0f} / {c[7]:.0f} |")
        tot = [x + y for x, y in zip(tot, c)]
    n = tot[0]
    p = binom_two_sided(tot[4], tot[4] + tot[5])
    print(f"| all | {n} | {tot[1]} ({100 * tot[1] / n:.1f}%) | {tot[2]} ({100 * tot[2] / n:.1f}%) | {tot[3]} ({100 * tot[3] / n:.1f}%) | {tot[4]} / {tot[5]} | {p:.3g} | {tot[6]:.0f} / {tot[7]:.0f} |")
    adopt = tot[1] / n >= 0.98 and p >= 0.05
    print(f"\nRule (at least 98% of outcomes the same, discordant pairs without direction, p >= 0.05): "
          f"{'met: sleeping may be adopted' if adopt else 'not met: sleeping stays off'} "
          f"({100 * tot[1] / n:.1f}% the same, p = {p:.3g}).")


if __name__ == "__main__":
    main()
