#!/usr/bin/env python3
"""Two builds of clutterbench on the same workloads: CPU time (user, kernel), page faults,
peak resident set and wall time of each process, and whether their outputs are the same to
the byte. Written for the change of allocator (glibc's malloc -> mimalloc), usable for any
pair of builds whose outputs should agree.

    python3 benchmarks/allocator_compare.py --old OLD_BIN --new NEW_BIN [--out FILE] [--reps N]

Workloads (dev split, seed 5, one worker, RAYON_NUM_THREADS=1), old and new one after the
other, N times (default 1):
  6gn, g2n2, gsp: `run --planner P --scenario block-dense --trials 2 --save-candidates`
      (same: every candidates file and trials.csv's columns up to the trial's timings);
  train: `train g2n2 --data data/train-blocks --max-arrangements 100 --epochs 1`
      (same: the weights file).
Nothing here asserts a timing; the figures go into FILE (default results/bench/allocator.md).
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# trials.csv's columns that are not the trial's own timings (plan_ms and later are).
KEEP = 19


def run(cmd, log):
    env = dict(os.environ, RAYON_NUM_THREADS="1")
    t0 = time.time()
    with open(log, "w") as f:
        p = subprocess.Popen(cmd, cwd=ROOT, stdout=f, stderr=subprocess.STDOUT, env=env)
        _, status, ru = os.wait4(p.pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"{' '.join(cmd)} failed; see {log}")
    return {"wall": time.time() - t0, "user": ru.ru_utime, "sys": ru.ru_stime, "faults": ru.ru_minflt, "rss": ru.ru_maxrss / 1024}


def trial_rows(folder):
    with open(folder / "trials.csv") as f:
        rows = list(csv.reader(f))
    return [r[:KEEP] for r in rows], [dict(zip(rows[0], r)) for r in rows[1:]]


def same_run(a, b):
    if trial_rows(a)[0] != trial_rows(b)[0]:
        return False
    files = sorted(p.name for p in (a / "candidates").iterdir())
    return files == sorted(p.name for p in (b / "candidates").iterdir()) and all((a / "candidates" / n).read_bytes() == (b / "candidates" / n).read_bytes() for n in files)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--old", required=True)
    ap.add_argument("--new", required=True)
    ap.add_argument("--out", default=str(ROOT / "results/bench/allocator.md"))
    ap.add_argument("--reps", type=int, default=1)
    a = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="cb-alloc-"))
    lines = []
    for planner in ["6gn", "g2n2", "gsp", "train"]:
        for rep in range(a.reps):
            got = {}
            for which, binary in [("old", a.old), ("new", a.new)]:
                out = work / f"{planner}-{which}-{rep}"
                if planner == "train":
                    out.mkdir()
                    cmd = [binary, "train", "g2n2", "--data", "data/train-blocks", "--max-arrangements", "100", "--epochs", "1", "--encoder", "weights/next/autoencoder.safetensors", "--out", str(out / "g2n2.safetensors"), "--report-dir", str(out), "--jobs", "1"]
                else:
                    cmd = [binary, "run", "--planner", planner, "--scenario", "block-dense", "--trials", "2", "--seed", "5", "--jobs", "1", "--save-candidates", "--out", str(out)]
                m = run(cmd, work / f"{planner}-{which}-{rep}.log")
                if planner != "train":
                    m["plan"] = [float(r["plan_ms"]) / 1000 for r in trial_rows(out)[1]]
                got[which] = (out, m)
                print(planner, which, rep, {k: v for k, v in m.items()}, flush=True)
            (o, mo), (n, mn) = got["old"], got["new"]
            if planner == "train":
                same = (o / "g2n2.safetensors").read_bytes() == (n / "g2n2.safetensors").read_bytes()
            else:
                same = same_run(o, n)
            plan = lambda m: " / ".join(f"{x:.1f}" for x in m.get("plan", [])) or "–"
            cpu = lambda m: m["user"] + m["sys"]
            lines.append(
                f"| {planner} | {rep + 1} | {'yes' if same else 'NO'} | {mo['user']:.1f} + {mo['sys']:.1f} | {mn['user']:.1f} + {mn['sys']:.1f} | {cpu(mn) / cpu(mo):.2f} "
                f"| {mo['faults'] / 1e3:.0f}k / {mn['faults'] / 1e3:.0f}k | {mo['rss']:.0f} / {mn['rss']:.0f} | {mo['wall']:.0f} / {mn['wall']:.0f} | {plan(mo)} -> {plan(mn)} |"
            )
    head = [
        "# Two builds on the same workloads (benchmarks/allocator_compare.py)",
        "",
        f"`python3 benchmarks/allocator_compare.py --old {a.old} --new {a.new} --reps {a.reps}`; dev split, seed 5,",
        "one worker and one thread, old then new. `run` workloads: block-dense, 2 trials; `train`: g2n2 on",
        "100 arrangements, one epoch. Same: every candidates file and trials.csv up to the timings",
        "(`run`), the weights file (`train`). CPU: user + kernel seconds of the process.",
        "",
        "| workload | rep | same | old CPU s | new CPU s | new / old CPU | page faults old / new | peak MiB old / new | wall s old / new | plan s per trial, old -> new |",
        "|---|---:|---|---:|---:|---:|---:|---:|---:|---|",
    ]
    Path(a.out).write_text("\n".join(head + lines) + "\n")
    print("\n".join(head + lines))


if __name__ == "__main__":
    main()
