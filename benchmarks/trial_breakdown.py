#!/usr/bin/env python3
"""Where a trial's time goes, from committed result files (stdlib only).

Reads results/runs/<planner>/<scenario>/trials.csv and results/bench/sim_speed.csv (the raw
mj_step rate of settled scenes with the arm, measured by `cargo bench --bench sim_speed`), and
writes results/bench/trial_breakdown.md: mean seconds per trial split into settling (scene
build + settle + render), planning and execution (IK + grasp simulation), and the ratio of
settle + execution wall time to the raw cost of the same number of mj_step calls.
Run: python3 benchmarks/trial_breakdown.py (make bench runs it).
"""
import csv, glob, os, statistics as st, sys

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
raw = {}
with open(os.path.join(root, "results/bench/sim_speed.csv")) as f:
    for r in csv.DictReader(f):
        raw.setdefault(r["scenario"], []).append(float(r["raw_steps_per_s"]))
raw = {k: st.mean(v) for k, v in raw.items()}

lines = ["| planner | scenario | trials | s/trial | settle s | plan s | exec s | steps/trial | wall / raw-step cost |",
         "|---|---|---|---|---|---|---|---|---|"]
for path in sorted(glob.glob(os.path.join(root, "results/runs/*/*/trials.csv"))):
    rows = list(csv.DictReader(open(path)))
    if not rows:
        continue
    sc, pl = rows[0]["scenario"], rows[0]["planner"]
    settle = st.mean(float(r["settle_ms"]) for r in rows) / 1e3
    plan = st.mean(float(r["plan_ms"]) for r in rows) / 1e3
    ex = st.mean(float(r["sim_ms"]) for r in rows) / 1e3
    steps = st.mean(int(r["settle_steps"]) + int(r["exec_steps"]) for r in rows)
    ratio = (settle + ex) / (steps / raw[sc]) if sc in raw and steps else float("nan")
    lines.append(f"| {pl} | {sc} | {len(rows)} | {settle + plan + ex:.2f} | {settle:.2f} | {plan:.2f} | {ex:.2f} | {steps:.0f} | {ratio:.2f} |")
text = "\n".join(lines) + "\n"
out = os.path.join(root, "results/bench/trial_breakdown.md")
open(out, "w").write("# Trial time breakdown\n\nWritten by `python3 benchmarks/trial_breakdown.py` from results/runs and results/bench/sim_speed.csv.\n"
                     "The oracle's planning time includes its rehearsal simulations.\n\n" + text)
sys.stdout.write(text)
