"""Summarises scripts/oracle-sleep-study.sh's runs: per scenario, the oracle's successes and
mean planning time without (sleep0) and with (sleep1) sleeping rehearsals, the trials whose
outcome differs, and the planning-time ratio. Usage: oracle-sleep-summary.py RUNS_DIR."""
import csv
import sys
from pathlib import Path

runs = Path(sys.argv[1])
print("# The oracle's rehearsals without and with MuJoCo's sleeping\n")
print("Made by `scripts/oracle-sleep-study.sh` (20 trials per scenario, seed 2). Planning time is")
print("wall clock on this 2-core machine with `--jobs 2`.\n")
print("| scenario | successes, no sleep | successes, sleep | outcome differs | mean plan s, no sleep | mean plan s, sleep | no sleep / sleep |")
print("|---|---|---|---|---|---|---|")
tot = [0, 0, 0, 0.0, 0.0, 0]
for scen in ["block-normal", "block-medium", "block-dense", "novel-single", "novel-medium", "novel-dense"]:
    rows = []
    for v in ["sleep0", "sleep1"]:
        f = runs / v / scen / "trials.csv"
        rows.append({int(r["trial"]): r for r in csv.DictReader(open(f))})
    a, b = rows
    trials = sorted(set(a) & set(b))
    sa = sum(a[t]["outcome"] == "success" for t in trials)
    sb = sum(b[t]["outcome"] == "success" for t in trials)
    diff = sum(a[t]["outcome"] != b[t]["outcome"] for t in trials)
    pa = sum(float(a[t]["plan_ms"]) for t in trials) / len(trials) / 1e3
    pb = sum(float(b[t]["plan_ms"]) for t in trials) / len(trials) / 1e3
    print(f"| {scen} | {sa}/{len(trials)} | {sb}/{len(trials)} | {diff} | {pa:.2f} | {pb:.2f} | {pa / pb:.1f} |")
    tot = [tot[0] + sa, tot[1] + sb, tot[2] + diff, tot[3] + pa * len(trials), tot[4] + pb * len(trials), tot[5] + len(trials)]
n = tot[5]
print(f"| all | {tot[0]}/{n} | {tot[1]}/{n} | {tot[2]} | {tot[3] / n:.2f} | {tot[4] / n:.2f} | {tot[3] / tot[4]:.1f} |")
