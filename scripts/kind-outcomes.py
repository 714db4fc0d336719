#!/usr/bin/env python3
"""Outcome counts per target kind, for every planner of a runs folder, on the novel scenarios
(issue 24's "which kinds slip"): which kinds fail, and how (slipped, collision, empty ...).

    scripts/kind-outcomes.py RUNS [--scenarios novel-single,novel-medium,novel-dense] [--out FILE.md] [--csv FILE.csv]

RUNS holds <planner>/<scenario>/trials.csv (a suite's OUT/runs, or results/<suite>/runs).
The Markdown has one table per scenario: a row per target kind, a column per planner, each
cell `successes / slipped / trials`, and the kind's slip share over all planners; below it,
every outcome's count per planner. The CSV is long form: scenario, planner, kind, outcome,
trials of that kind, count. A planner without a scenario's folder is left out of that table.
"""
import argparse
import collections
import csv
import sys
from pathlib import Path


def read(runs, scenarios):
    """{scenario: {planner: [rows]}} for the folders that exist."""
    out = collections.defaultdict(dict)
    for planner_dir in sorted(p for p in Path(runs).iterdir() if p.is_dir()):
        for sc in scenarios:
            f = planner_dir / sc / "trials.csv"
            if f.exists():
                with open(f, newline="") as fh:
                    rows = list(csv.DictReader(fh))
                missing = {"target_kind", "outcome"} - set(rows[0] if rows else {"target_kind", "outcome"})
                if missing:
                    sys.exit(f"{f}: no column {', '.join(sorted(missing))}")
                out[sc][planner_dir.name] = rows
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs")
    ap.add_argument("--scenarios", default="novel-single,novel-medium,novel-dense")
    ap.add_argument("--out", help="Markdown file (default: standard output)")
    ap.add_argument("--csv", help="long-form CSV file")
    a = ap.parse_args()
    if not Path(a.runs).is_dir():
        sys.exit(f"{a.runs}: not a folder (give a runs folder: <planner>/<scenario>/trials.csv)")
    scenarios = [s for s in a.scenarios.split(",") if s]
    data = read(a.runs, scenarios)
    if not data:
        sys.exit(f"{a.runs}: no trials.csv for {', '.join(scenarios)}")
    md = [f"# Outcomes per target kind ({a.runs})", "",
          "Each cell: successes / slipped / trials of that target kind. Slip share: slipped over all trials of the kind, every planner together.", ""]
    long = []
    for sc in scenarios:
        planners = data.get(sc)
        if not planners:
            continue
        kinds = sorted({r["target_kind"] for rows in planners.values() for r in rows})
        md += [f"## {sc}", "", "| kind | " + " | ".join(planners) + " | slip share |", "|---|" + "---:|" * (len(planners) + 1)]
        for k in kinds:
            cells, slipped, total = [], 0, 0
            for rows in planners.values():
                mine = [r for r in rows if r["target_kind"] == k]
                s = sum(r["outcome"] == "success" for r in mine)
                sl = sum(r["outcome"] == "slipped" for r in mine)
                cells.append(f"{s} / {sl} / {len(mine)}")
                slipped, total = slipped + sl, total + len(mine)
            md.append(f"| {k} | " + " | ".join(cells) + f" | {100 * slipped / max(total, 1):.0f}% |")
        outcomes = sorted({r["outcome"] for rows in planners.values() for r in rows})
        md += ["", "| outcome | " + " | ".join(planners) + " |", "|---|" + "---:|" * len(planners)]
        for o in outcomes:
            md.append(f"| {o} | " + " | ".join(str(sum(r["outcome"] == o for r in rows)) for rows in planners.values()) + " |")
        md.append("")
        for p, rows in planners.items():
            by = collections.Counter((r["target_kind"], r["outcome"]) for r in rows)
            n = collections.Counter(r["target_kind"] for r in rows)
            long += [(sc, p, k, o, n[k], c) for (k, o), c in sorted(by.items())]
    text = "\n".join(md) + "\n"
    if a.out:
        Path(a.out).write_text(text)
    else:
        sys.stdout.write(text)
    if a.csv:
        with open(a.csv, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["scenario", "planner", "target_kind", "outcome", "kind_trials", "count"])
            w.writerows(long)


if __name__ == "__main__":
    main()
