#!/usr/bin/env python3
"""Success per target kind of one planner on two scenarios, and the second scenario's rate
re-weighted to the first one's mix of target kinds (does a difference come from the kinds
drawn?). Usage: scripts/per-kind.py [PLANNER [SCENARIO_A SCENARIO_B [RUNS]]]
(defaults: g2n2 novel-single novel-dense results/runs)."""
import collections, csv, statistics, sys

planner, a, b, runs = (sys.argv[1:] + ["g2n2", "novel-single", "novel-dense", "results/runs"][len(sys.argv) - 1:])[:4]
def rows(sc):
    return list(csv.DictReader(open(f"{runs}/{planner}/{sc}/trials.csv")))
def per_kind(rs):
    by = collections.defaultdict(lambda: [0, 0])
    for r in rs:
        by[r["target_kind"]][0] += int(r["success"])
        by[r["target_kind"]][1] += 1
    return by
ra, rb = rows(a), rows(b)
ka, kb = per_kind(ra), per_kind(rb)
for sc, rs, k in ((a, ra, ka), (b, rb, kb)):
    rate = 100 * sum(int(r["success"]) for r in rs) / len(rs)
    inst = statistics.mean(int(r["visible_targets"]) for r in rs)
    print(f"{planner} on {sc}: {rate:.1f}% of {len(rs)}, {inst:.2f} visible target instances a trial; per kind: " + ", ".join(f"{n} {s}/{t}" for n, (s, t) in sorted(k.items())))
missing = [n for n in ka if n not in kb]
if missing:
    sys.exit(f"{b} has no trial with target kind(s) {', '.join(missing)}: no re-weighting")
w = sum(t for s, t in ka.values())
print(f"{b} re-weighted to {a}'s mix of target kinds: {100 * sum(t * kb[n][0] / kb[n][1] for n, (s, t) in ka.items()) / w:.1f}%")
