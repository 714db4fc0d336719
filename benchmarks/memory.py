#!/usr/bin/env python3
"""Memory stays flat: the peak resident set (VmHWM) and current resident set (VmRSS) of a
clutterbench process, sampled each time a trial row lands, from the first trial to the last.

    python3 benchmarks/memory.py [--bin BIN] [--trials N] [--suite-trials M] [--out DIR]

After each sample the process's peak is reset (`5` into /proc/PID/clear_refs), so each
sample also gives that trial's own peak; the peak after trial k is the largest own peak so
far (the first one includes start-up). A peak that grows while the resident set between
trials stays flat is the largest trial so far, not a leak.

Two measurements, each one process with one worker (--jobs 1, so rows land in trial order):
  run:   `run --planner g2n2 --scenario block-dense --trials N` (default 101), dev split seed 2;
  suite: benchmarks/suites/memory.toml (every learned planner on the densest scenarios).
Writes DIR/memory.csv (one row per landed trial) and DIR/memory.md (after the first trial vs
after the last, and their ratio; the bar is within 10%). Nothing here asserts a timing.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def status_kib(pid, field):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith(field + ":"):
                    return int(line.split()[1])
    except FileNotFoundError:
        return None
    return None


def reset_peak(pid):
    """Resets the process's VmHWM to its current resident set; False where not allowed."""
    try:
        with open(f"/proc/{pid}/clear_refs", "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


def rows_by_folder(folder):
    """Trial rows written so far in each trials.csv below folder (headers left out)."""
    out = {}
    for p in sorted(Path(folder).rglob("trials.csv")):
        with open(p) as f:
            out[str(p.parent.relative_to(folder))] = max(sum(1 for _ in f) - 1, 0)
    return out


def rows_in(folder):
    return sum(rows_by_folder(folder).values())


def watch(name, cmd, out_dir, total):
    """Runs cmd, sampling memory whenever the row count grows; returns the samples."""
    samples = []
    log = open(out_dir / f"{name}.log", "w")
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
    seen = 0
    last_counts = {}
    t0 = time.time()
    while True:
        # wait4 reaps the child and gives its peak resident set, so the last trial (whose row
        # lands just before the process exits) is measured too.
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
        done = pid != 0
        by_folder = rows_by_folder(out_dir / name)
        n = sum(by_folder.values())
        if n > seen:
            if done:
                hwm, rss = usage.ru_maxrss, None
            else:
                hwm, rss = status_kib(proc.pid, "VmHWM"), status_kib(proc.pid, "VmRSS")
            if hwm is not None:
                grown = [k for k in by_folder if by_folder[k] > last_counts.get(k, 0)]
                cell = grown[0] if grown else ""
                own = hwm / 1024
                peak = max(own, samples[-1][3] if samples and samples[-1][0] == name else 0.0)
                samples.append((name, n, round(time.time() - t0, 1), peak, None if rss is None else rss / 1024, cell, by_folder.get(cell, 0), own))
                if not done and not reset_peak(proc.pid):
                    sys.exit(f"{name}: cannot reset the peak through /proc/{proc.pid}/clear_refs (needs Linux and the same user)")
                now = "exited" if rss is None else f"now {rss / 1024:.0f} MiB"
                print(f"{name}: trial {n}/{total}: peak {peak:.0f} MiB, this trial's {own:.0f}, {now}", flush=True)
            seen = n
            last_counts = dict(by_folder)
        if done:
            code = os.waitstatus_to_exitcode(status)
            break
        time.sleep(0.2)
    if code != 0:
        sys.exit(f"{name}: {' '.join(cmd)} failed (exit {code}); see {out_dir / (name + '.log')}")
    return samples


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=str(ROOT / "target/release/clutterbench"))
    ap.add_argument("--trials", type=int, default=101)
    ap.add_argument("--out", default=str(ROOT / "results/bench"))
    ap.add_argument("--skip-suite", action="store_true")
    a = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="cb-memory-"))
    samples = watch(
        "run",
        [a.bin, "run", "--planner", "g2n2", "--scenario", "block-dense", "--trials", str(a.trials), "--seed", "2", "--jobs", "1", "--out", str(work / "run")],
        work,
        a.trials,
    )
    if not a.skip_suite:
        suite = ROOT / "benchmarks/suites/memory.toml"
        samples += watch("suite", [a.bin, "suite", str(suite), "--out", str(work / "suite"), "--jobs", "1"], work, "?")
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "memory.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["what", "cell", "cell_trials_done", "trials_done", "seconds", "peak_rss_mib", "trial_peak_mib", "rss_mib"])
        for s in samples:
            w.writerow([s[0], s[5], s[6], s[1], s[2], f"{s[3]:.1f}", f"{s[7]:.1f}", "" if s[4] is None else f"{s[4]:.1f}"])
    lines = [
        "# Memory over a run and a suite (benchmarks/memory.py)",
        "",
        "Peak resident set of the process (VmHWM; for the last trial the exited process's",
        "ru_maxrss) when a trial row landed, one worker. The bar: after the last trial within 10%",
        "of after the first, for the run and for every cell of the suite; and the suite's peak at",
        "the end within 10% of its largest cell's peak after that cell's first trial (cells do",
        "not add up).",
        "",
        "Beside it, each trial's own peak (the process's peak since the previous row; a cell's",
        "first trial in a suite also holds that planner's loading) and the resident set between",
        "trials (the last trial's is not taken: the process has exited), first and last.",
        "",
        "| what | trials | peak after trial 1 (MiB) | after trial 10 | after the last | last / first | own peak: trial 1, median, largest (trial) | between trials: first, last |",
        "|---|---:|---:|---:|---:|---:|---|---|",
    ]

    def row(label, s):
        f, l = s[0], s[-1]
        tenth = f"{s[9][3]:.0f}" if len(s) >= 10 else "–"
        owns = sorted(x[7] for x in s)
        med = owns[len(owns) // 2] if len(owns) % 2 else 0.5 * (owns[len(owns) // 2 - 1] + owns[len(owns) // 2])
        big = max(range(len(s)), key=lambda i: s[i][7])
        rss = [x[4] for x in s if x[4] is not None]
        between = f"{rss[0]:.0f}, {rss[-1]:.0f}" if rss else "–"
        return f"| {label} | {len(s)} | {f[3]:.0f} | {tenth} | {l[3]:.0f} | {l[3] / f[3]:.3f} | {f[7]:.0f}, {med:.0f}, {s[big][7]:.0f} ({big + 1}) | {between} |"

    run = [x for x in samples if x[0] == "run"]
    if run:
        lines.append(row("run", run))
    suite = [x for x in samples if x[0] == "suite"]
    if suite:
        cells = list(dict.fromkeys(x[5] for x in suite))
        firsts = []
        for c in cells:
            cs = [x for x in suite if x[5] == c]
            firsts.append(cs[0][3])
            lines.append(row(f"suite cell {c}", cs))
        lines.append(f"| suite, whole | {len(suite)} | largest cell after its first trial: {max(firsts):.0f} | | {suite[-1][3]:.0f} | {suite[-1][3] / max(firsts):.3f} | | |")
    lines += ["", f"run: `run --planner g2n2 --scenario block-dense --trials {a.trials} --seed 2 --jobs 1` (dev split); suite: benchmarks/suites/memory.toml, `--jobs 1`."]
    (out / "memory.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
