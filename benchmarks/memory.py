#!/usr/bin/env python3
"""Memory stays flat: the peak resident set (VmHWM) and current resident set (VmRSS) of a
clutterbench process, sampled each time a trial row lands, from the first trial to the last.

    python3 benchmarks/memory.py [--bin BIN] [--trials N] [--suite-trials M] [--out DIR]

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


def rows_in(folder):
    """Trial rows written so far under folder (every trials.csv below it, headers left out)."""
    n = 0
    for p in Path(folder).rglob("trials.csv"):
        with open(p) as f:
            n += max(sum(1 for _ in f) - 1, 0)
    return n


def watch(name, cmd, out_dir, total):
    """Runs cmd, sampling memory whenever the row count grows; returns the samples."""
    samples = []
    log = open(out_dir / f"{name}.log", "w")
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
    seen = 0
    t0 = time.time()
    while True:
        done = proc.poll() is not None
        n = rows_in(out_dir / name)
        if n > seen:
            hwm, rss = status_kib(proc.pid, "VmHWM"), status_kib(proc.pid, "VmRSS")
            if hwm is not None:
                samples.append((name, n, round(time.time() - t0, 1), hwm / 1024, rss / 1024))
                print(f"{name}: trial {n}/{total}: peak {hwm / 1024:.0f} MiB, now {rss / 1024:.0f} MiB", flush=True)
            seen = n
        if done:
            break
        time.sleep(0.2)
    if proc.returncode != 0:
        sys.exit(f"{name}: {' '.join(cmd)} failed (exit {proc.returncode}); see {out_dir / (name + '.log')}")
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
        w.writerow(["what", "trials_done", "seconds", "peak_rss_mib", "rss_mib"])
        for s in samples:
            w.writerow([s[0], s[1], s[2], f"{s[3]:.1f}", f"{s[4]:.1f}"])
    lines = [
        "# Memory over a run and a suite (benchmarks/memory.py)",
        "",
        "Peak resident set (VmHWM) and resident set (VmRSS) of the process when the first and the last",
        "trial row landed, one worker. The bar: the last within 10% of the first.",
        "",
        "| what | trials | peak after first (MiB) | peak after last (MiB) | ratio | RSS after first | RSS after last | ratio |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for name in ["run", "suite"]:
        s = [x for x in samples if x[0] == name]
        if not s:
            continue
        f, l = s[0], s[-1]
        lines.append(f"| {name} | {l[1]} | {f[3]:.0f} | {l[3]:.0f} | {l[3] / f[3]:.3f} | {f[4]:.0f} | {l[4]:.0f} | {l[4] / f[4]:.3f} |")
    lines += ["", f"run: `run --planner g2n2 --scenario block-dense --trials {a.trials} --seed 2 --jobs 1` (dev split); suite: benchmarks/suites/memory.toml, `--jobs 1`."]
    (out / "memory.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
