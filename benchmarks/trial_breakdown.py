#!/usr/bin/env python3
"""Where a suite's time goes, from its trials.csv files (stdlib only).

Usage: python3 benchmarks/trial_breakdown.py [RUNS_DIR] [--out FILE]
RUNS_DIR holds <planner>/<scenario>/trials.csv (default results/paper-sim/runs; `make bench`
passes out/<suite>/runs after each suite). Prints, per planner, the worker-hours split into
settling (scene build + settle, or restoring a scene another planner settled, + render),
planning and execution (IK + grasp simulation), then the mean seconds per trial of every
cell with the ratio of settle + execution time to the raw cost of the same number of
mj_step calls (results/bench/sim_speed.csv, `cargo bench --bench sim_speed`), when that
file has the scenario. --out also writes the tables as Markdown.
Planning is the planners' own cost: where a suite's rows shared a stage (src/planner/memo.rs),
trials.csv's plan_reused_ms is the part of plan_ms measured in another row's trial, shown as
"reused" and left out of the worker time (runs made before the column count it 0).
"""
import csv, glob, os, statistics as st, sys

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
args = sys.argv[1:]
out = None
if "--out" in args:
    i = args.index("--out")
    if i + 1 >= len(args):
        sys.exit("--out needs a file name")
    out = args[i + 1]
    del args[i:i + 2]
runs = args[0] if args else os.path.join(root, "results/paper-sim/runs")
paths = sorted(glob.glob(os.path.join(runs, "*", "*", "trials.csv")))
if not paths:
    sys.exit(f"no <planner>/<scenario>/trials.csv under {runs}: name a runs folder (e.g. out/paper-sim/runs)")

raw = {}
sim_speed = os.path.join(root, "results/bench/sim_speed.csv")
if os.path.exists(sim_speed):
    with open(sim_speed) as f:
        for r in csv.DictReader(f):
            raw.setdefault(r["scenario"], []).append(float(r["raw_steps_per_s"]))
raw = {k: st.mean(v) for k, v in raw.items()}

per_planner = {}
cells = ["| planner | scenario | trials | worker s/trial | settle s | plan s | of it reused s | exec s | steps/trial | wall / raw-step cost |",
         "|---|---|---|---|---|---|---|---|---|---|"]
for path in paths:
    rows = list(csv.DictReader(open(path)))
    if not rows:
        continue
    sc, pl = rows[0]["scenario"], rows[0]["planner"]
    settle = [float(r["settle_ms"]) / 1e3 for r in rows]
    plan = [float(r["plan_ms"]) / 1e3 for r in rows]
    ex = [float(r["sim_ms"]) / 1e3 for r in rows]
    reused = [float(r.get("plan_reused_ms") or 0) / 1e3 for r in rows]
    t = per_planner.setdefault(pl, [0, 0.0, 0.0, 0.0, 0.0])
    t[0] += len(rows)
    t[1] += sum(settle)
    t[2] += sum(plan)
    t[3] += sum(ex)
    t[4] += sum(reused)
    steps = st.mean(int(r["settle_steps"]) + int(r["exec_steps"]) for r in rows)
    s, p, e, u = st.mean(settle), st.mean(plan), st.mean(ex), st.mean(reused)
    ratio = f"{(s + e) / (steps / raw[sc]):.2f}" if sc in raw and steps else "-"
    cells.append(f"| {pl} | {sc} | {len(rows)} | {s + p - u + e:.2f} | {s:.2f} | {p:.2f} | {u:.2f} | {e:.2f} | {steps:.0f} | {ratio} |")

totals = ["| planner | trials | worker-h | settle h | plan h | of it reused h | execute h |", "|---|---|---|---|---|---|---|"]
grand = [0, 0.0, 0.0, 0.0, 0.0]
for pl, (n, s, p, e, u) in sorted(per_planner.items(), key=lambda kv: -(kv[1][1] + kv[1][2] + kv[1][3] - kv[1][4])):
    totals.append(f"| {pl} | {n} | {(s + p - u + e) / 3600:.2f} | {s / 3600:.2f} | {p / 3600:.2f} | {u / 3600:.2f} | {e / 3600:.2f} |")
    grand = [grand[0] + n, grand[1] + s, grand[2] + p, grand[3] + e, grand[4] + u]
n, s, p, e, u = grand
totals.append(f"| all | {n} | {(s + p - u + e) / 3600:.2f} | {s / 3600:.2f} | {p / 3600:.2f} | {u / 3600:.2f} | {e / 3600:.2f} |")

text = f"Worker time of {runs} (summed over trials; wall time is about this over the workers; planning is each planner's own cost, of which the reused part was computed once for several rows)\n\n" + "\n".join(totals) + "\n\nPer cell, mean seconds per trial (the oracle's planning includes its rehearsals):\n\n" + "\n".join(cells) + "\n"
sys.stdout.write(text)
if out:
    with open(out, "w") as f:
        f.write("# Trial time breakdown\n\nWritten by `python3 benchmarks/trial_breakdown.py " + os.path.relpath(runs, root) + f" --out {out}`.\n\n" + text)
