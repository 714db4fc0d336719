#!/usr/bin/env python3
"""A published table beside the one it replaced: per cell (scenario, planner) the successes of
BEFORE and AFTER (each a suite's summary.csv) and a two-sided Fisher exact p on the two
counts. The test is unpaired on purpose: a republication on another seed split meets other
scenes, so its trials pair with nothing in the old table (paired comparisons between planners
of one table are in that table's table-details.md). BEFORE may be a git object
(`REV:results/paper-sim/summary.csv`), read with `git show`.

usage: scripts/table-before-after.py BEFORE AFTER [--label-before L] [--label-after L] [--note TEXT] > before-after.md
"""
import argparse
import csv
import io
import math
import subprocess
import sys
from pathlib import Path


def read_summary(where):
    """Rows of a summary.csv given as a path or a git REV:PATH."""
    if Path(where).exists():
        text = Path(where).read_text()
    elif ":" in where:
        done = subprocess.run(["git", "show", where], capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"{where}: neither a file nor a git object ({done.stderr.strip()})")
        text = done.stdout
    else:
        sys.exit(f"{where}: no such file")
    rows = list(csv.DictReader(io.StringIO(text)))
    for need in ("scenario", "planner", "trials", "successes"):
        if rows and need not in rows[0]:
            sys.exit(f"{where}: no '{need}' column (is it a suite's summary.csv?)")
    return {(r["scenario"], r["planner"]): r for r in rows}


def fisher(a, n1, b, n2):
    """Two-sided Fisher exact p for a/n1 against b/n2: the hypergeometric probabilities of
    every table with the same margins no likelier than the observed one."""
    k = a + b
    n = n1 + n2
    lo, hi = max(0, k - n2), min(k, n1)

    def p(x):
        return math.comb(n1, x) * math.comb(n2, k - x) / math.comb(n, k)

    observed = p(a)
    return min(1.0, sum(p(x) for x in range(lo, hi + 1) if p(x) <= observed * (1 + 1e-9)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--label-before", default="before")
    ap.add_argument("--label-after", default="after")
    ap.add_argument("--note", default="", help="a sentence under the title: what each table was made with")
    args = ap.parse_args()
    before, after = read_summary(args.before), read_summary(args.after)
    lb, la = args.label_before, args.label_after
    print(f"# {la} beside {lb}\n")
    if args.note:
        print(args.note + "\n")
    print(f"Written by `scripts/table-before-after.py {args.before} {args.after}`.")
    print("Successes per cell; p: two-sided Fisher exact test on the two counts (unpaired: the")
    print("two tables' trials are other scenes). Clean success where both tables record it.\n")
    print(f"| scenario | planner | {lb} | {la} | change (points) | p | {lb} clean | {la} clean |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for key, r in after.items():
        b = before.get(key)
        na, ka = int(r["trials"]), int(r["successes"])
        ca = r.get("clean_successes", "")
        clean_a = f"{ca}/{na}" if ca else "-"
        if b is None:
            print(f"| {key[0]} | {key[1]} | - | {ka}/{na} | | | - | {clean_a} |")
            continue
        nb, kb = int(b["trials"]), int(b["successes"])
        cb = b.get("clean_successes", "")
        clean_b = f"{cb}/{nb}" if cb else "-"
        change = 100 * ka / na - 100 * kb / nb
        p = fisher(kb, nb, ka, na)
        print(f"| {key[0]} | {key[1]} | {kb}/{nb} | {ka}/{na} | {change:+.1f} | {p:.2g} | {clean_b} | {clean_a} |")
    gone = [k for k in before if k not in after]
    if gone:
        print("\nIn the earlier table only: " + ", ".join(f"{p} on {s}" for s, p in gone) + ".")


if __name__ == "__main__":
    main()
