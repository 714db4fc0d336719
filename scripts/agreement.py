"""Paired agreement of two runs of the same trials (a change that should change nothing that
matters: sleeping, another matrix kernel), used by scripts/sleep-agreement.py and
scripts/simd-agreement.py.

Trials are paired by planner label, scenario and trial index. Per planner and in all: the
trials, the outcome agreement (the same outcome: success, collision, slip, ...), the success
agreement, the executed-grasp agreement (the executed pose within 1 mm and 1 degree), the
discordant pairs (a success only in the first run / only in the second) and the exact
two-sided binomial test of their split. The speed issue's rule: a change is adopted only if at
least 98% of the outcomes agree and the discordant pairs show no direction (p >= 0.05)."""
import csv
import math
import sys
from pathlib import Path

# The rule, as the speed issue states it.
MIN_SAME_OUTCOME = 0.98
MIN_P = 0.05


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


def rows(path):
    with open(path) as f:
        return {int(r["trial"]): r for r in csv.DictReader(f)}


class Counts:
    """One planner's (or all planners') paired counts, and two per-trial seconds summed."""

    def __init__(self):
        self.n = self.same_outcome = self.same_success = self.same_grasp = 0
        self.only_a = self.only_b = 0
        self.secs_a = self.secs_b = 0.0

    def add(self, ra, rb, secs):
        ok_a, ok_b = ra["outcome"] == "success", rb["outcome"] == "success"
        self.n += 1
        self.same_outcome += ra["outcome"] == rb["outcome"]
        self.same_success += ok_a == ok_b
        self.same_grasp += same_grasp(ra, rb)
        self.only_a += ok_a and not ok_b
        self.only_b += ok_b and not ok_a
        self.secs_a += secs(ra)
        self.secs_b += secs(rb)

    def merged(self, o):
        out = Counts()
        for k in vars(out):
            setattr(out, k, getattr(self, k) + getattr(o, k))
        return out

    def p(self):
        return binom_two_sided(self.only_a, self.only_a + self.only_b)

    def rule_met(self):
        return self.n > 0 and self.same_outcome / self.n >= MIN_SAME_OUTCOME and self.p() >= MIN_P


def pair(a_root, b_root, secs, missing_hint, labels=None):
    """Counts per planner label of the trials both roots hold (each root holds
    LABEL/SCENARIO/trials.csv); `labels` restricts the comparison to those planners; `secs`
    gives a trial's seconds for the time column. Exits naming the missing file when the
    second root lacks a cell of the first."""
    per = {}
    for f in sorted(Path(a_root).glob("*/*/trials.csv")):
        label, scen = f.parts[-3], f.parts[-2]
        if labels is not None and label not in labels:
            continue
        g = Path(b_root) / label / scen / "trials.csv"
        if not g.exists():
            sys.exit(f"{g} is missing: {missing_hint}")
        a, b = rows(f), rows(g)
        c = per.setdefault(label, Counts())
        for t in sorted(set(a) & set(b)):
            c.add(a[t], b[t], secs)
    if not per:
        sys.exit(f"no trials.csv under {a_root}")
    return per


def table(per, names, secs_heading):
    """The Markdown table, one row per planner and one for all; returns (lines, all)."""
    a, b = names
    out = [
        f"| planner | trials | same outcome | same success | same executed grasp | discordant ({a} only / {b} only) | p | {secs_heading}, {a} / {b} |",
        "|---|---:|---:|---:|---:|---|---:|---|",
    ]
    tot = Counts()
    for label, c in per.items():
        out.append(row(label, c))
        tot = tot.merged(c)
    out.append(row("all", tot))
    return out, tot


def row(label, c):
    pct = lambda k: f"{k} ({100 * k / c.n:.1f}%)"
    return f"| {label} | {c.n} | {pct(c.same_outcome)} | {pct(c.same_success)} | {pct(c.same_grasp)} | {c.only_a} / {c.only_b} | {c.p():.3g} | {c.secs_a:.0f} / {c.secs_b:.0f} |"


def rule_line(tot, met, not_met):
    return (f"Rule (at least {100 * MIN_SAME_OUTCOME:.0f}% of outcomes the same, discordant pairs without direction, "
            f"p >= {MIN_P}): {met if tot.rule_met() else not_met} "
            f"({100 * tot.same_outcome / tot.n:.1f}% the same, p = {tot.p():.3g}).")


def summary(title, intro, per, names, secs_heading, met, not_met):
    """The whole Markdown summary: the title, the intro lines, the table and the rule's verdict."""
    lines, tot = table(per, names, secs_heading)
    return "\n".join([f"# {title}", "", *intro, "", *lines, "", rule_line(tot, met, not_met)])
