#!/usr/bin/env python3
"""Two planners on the same trials, split by whether they executed a grasp on the same target
instance: successes of each in both groups (does a difference come from which instance was
chosen, or from the grasp on it?). Usage:
  scripts/instance-choice.py [A B SCENARIO [RUNS]] (defaults: gsp gsp-as novel-dense results/runs)"""
import csv, sys

a, b, scenario, runs = (sys.argv[1:] + ["gsp", "gsp-as", "novel-dense", "results/runs"][len(sys.argv) - 1:])[:4]
def rows(p):
    return {r["trial"]: r for r in csv.DictReader(open(f"{runs}/{p}/{scenario}/trials.csv"))}
ra, rb = rows(a), rows(b)
trials = sorted(set(ra) & set(rb), key=int)
for same in (True, False):
    group = [t for t in trials if (ra[t]["chosen_instance"] == rb[t]["chosen_instance"]) == same]
    wins = [sum(int(r[t]["success"]) for t in group) for r in (ra, rb)]
    what = "the same instance" if same else "different instances"
    print(f"{scenario}, {what}: {len(group)} trials; {a} {wins[0]} successes, {b} {wins[1]}")
