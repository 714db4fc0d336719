#!/usr/bin/env python3
"""Faults survived, measured: kill -9 campaigns over run, suite, collect, train and merge.

    python3 benchmarks/kill_campaign.py [--bin BIN] [--kills 20] [--seed 1] [--out FILE] [--only NAME,...]

For each command: one uninterrupted reference run into its own folder (its wall time T), then
the same command into a second folder, killed with SIGKILL at a random moment (uniform in
[0.1 s, max(0.5 s, 1.5 T / KILLS)] after it starts, so the kills spread over the whole job)
until KILLS kills have landed while it was running, then run once more to the end. The outputs are compared with the reference:
  run, suite: every trial row exactly once, and every column but the timings (*_ms) equal;
  collect:    every arrangement and attempt exactly once, records equal (timing file left out);
  train:      the weights file byte for byte, and the learning curve but its timing columns;
  merge:      every merged file byte for byte (merge copies the shards' rows).
Writes a Markdown table to --out (default results/bench/kill_campaign.md); exits 1 if any
output differs. Tiny configurations (160x120 images, a few trials), dev split seeds, so a
campaign takes minutes. The kill times come from --seed, so a failing campaign can be rerun.
"""
import argparse
import csv
import filecmp
import hashlib
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SMALL = ["--width", "160", "--height", "120"]
SUITE = """trials = 6
split = "dev"
seed = 4
candidates = 20
noise = "none"
width = 160
height = 120
scenarios = ["block-normal"]

[[planners]]
spec = "random"

[[planners]]
spec = "gsp"
"""


def run_to_end(cmd, log):
    t0 = time.time()
    r = subprocess.run(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit(f"failed (exit {r.returncode}): {' '.join(map(str, cmd))}; see {log.name}")
    return time.time() - t0


def campaign(cmd, t_ref, kills, rng, log):
    """Kills `cmd` at random moments until `kills` kills landed; then runs it to the end."""
    landed = starts = 0
    while landed < kills and starts < 6 * kills:
        starts += 1
        p = subprocess.Popen(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
        delay = rng.uniform(0.1, max(0.5, 1.5 * t_ref / kills))
        try:
            p.wait(timeout=delay)
        except subprocess.TimeoutExpired:
            p.send_signal(signal.SIGKILL)
            p.wait()
            landed += 1
            continue
        if p.returncode != 0:
            sys.exit(f"a restart after a kill failed (exit {p.returncode}): {' '.join(map(str, cmd))}; see {log.name}")
    run_to_end(cmd, log)
    return landed, starts + 1


def trial_rows(folder):
    """{(run folder, trial): row without timings} for every trials.csv below folder; counts duplicates."""
    rows, dups = {}, 0
    for f in sorted(Path(folder).rglob("trials.csv")):
        rel = str(f.parent.relative_to(folder))
        for r in csv.DictReader(open(f)):
            key = (rel, r["trial"])
            dups += key in rows
            rows[key] = {k: v for k, v in r.items() if not k.endswith("_ms")}
    return rows, dups


def compare_trials(ref, got):
    a, da = trial_rows(ref)
    b, db = trial_rows(got)
    diffs = [k for k in a if a[k] != b.get(k)] + [k for k in b if k not in a]
    return len(b), db, len(diffs)


def compare_collect(ref, got):
    def read(d):
        arr = [json.loads(l) for l in open(d / "arrangements.jsonl")]
        cands = list(csv.DictReader(open(d / "candidates.csv")))
        return arr, cands

    (aa, ac), (ba, bc) = read(ref), read(got)
    dups = len(ba) - len({x["index"] for x in ba}) + len(bc) - len({(r["arrangement"], r["attempt"]) for r in bc})
    key_a = sorted(aa, key=lambda x: x["index"]) == sorted(ba, key=lambda x: x["index"])
    key_c = sorted(ac, key=lambda r: (int(r["arrangement"]), int(r["attempt"]))) == sorted(bc, key=lambda r: (int(r["arrangement"]), int(r["attempt"])))
    return len(ba) + len(bc), dups, int(not key_a) + int(not key_c)


def compare_train(ref, got):
    wa, wb = ref / "w.safetensors", got / "w.safetensors"
    same_w = hashlib.sha256(wa.read_bytes()).digest() == hashlib.sha256(wb.read_bytes()).digest()

    def curve(d):
        rows = list(csv.DictReader(open(d / "report" / "curve.csv")))
        return [{k: v for k, v in r.items() if not (k.endswith("_s") or k.endswith("seconds") or "time" in k)} for r in rows]

    ca, cb = curve(ref), curve(got)
    epochs = [r.get("epoch") for r in cb]
    return len(cb), len(epochs) - len(set(epochs)), int(not same_w) + int(ca != cb)


def compare_merge(ref, got):
    files = [p.relative_to(ref) for p in ref.rglob("*") if p.is_file() and p.suffix in (".csv", ".md", ".tex", ".json", ".log", ".toml")]

    def same(f):
        # Tables name the run folders they read (table-details.md's provenance): the two
        # destinations' own paths are the one difference allowed.
        if not (got / f).exists():
            return False
        if filecmp.cmp(ref / f, got / f, shallow=False):
            return True
        a, b = (ref / f).read_text(), (got / f).read_text()
        return a.replace(str(ref), "DIR") == b.replace(str(got), "DIR")

    diffs = sum(1 for f in files if not same(f))
    extra = sum(1 for p in got.rglob("*") if p.is_file() and not (ref / p.relative_to(got)).exists() and p.suffix != ".png")
    return len(files), 0, diffs + extra


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=str(ROOT / "target/release/clutterbench"))
    ap.add_argument("--kills", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default=str(ROOT / "results/bench/kill_campaign.md"))
    ap.add_argument("--only", default="run,suite,collect,train,merge")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    work = Path(tempfile.mkdtemp(prefix="cb-kill-"))
    log = open(work / "campaign.log", "w")
    # A copy of the binary: a rebuild during the campaign must not change what is killed.
    b = str(work / "clutterbench")
    shutil.copy2(a.bin, b)
    suite_file = work / "tiny.toml"
    suite_file.write_text(SUITE)
    data = work / "data"
    only = a.only.split(",")
    # The training data and the shards to merge are made once, before any campaign.
    if "train" in only:
        run_to_end([b, "collect", "--out", str(data), "--arrangements", "10", "--attempts", "6", "--objects-per-scene", "10-12", "--seed", "11", *SMALL], log)
    if "merge" in only:
        for k in ["1/2", "2/2"]:
            run_to_end([b, "suite", str(suite_file), "--out", str(work / f"shard{k[0]}"), "--shard", k], log)

    commands = {
        "run": (lambda d: [b, "run", "--planner", "random", "--scenario", "block-normal", "--trials", "12", "--seed", "3", *SMALL, "--out", str(d)], compare_trials),
        "suite": (lambda d: [b, "suite", str(suite_file), "--out", str(d), "--jobs", "2"], compare_trials),
        "collect": (lambda d: [b, "collect", "--out", str(d), "--arrangements", "20", "--attempts", "4", "--objects-per-scene", "10-12", "--seed", "9", *SMALL], compare_collect),
        "train": (lambda d: [b, "train", "gsp", "--data", str(data), "--out", str(d / "w.safetensors"), "--report-dir", str(d / "report"), "--epochs", "6", "--patience", "6", "--batch-size", "4", "--val-fraction", "0.3", *SMALL], compare_train),
        "merge": (lambda d: [b, "merge", str(work / "shard1"), str(work / "shard2"), "--out", str(d)], compare_merge),
    }
    lines = [
        "# kill -9 campaign (benchmarks/kill_campaign.py)",
        "",
        f"`python3 benchmarks/kill_campaign.py --kills {a.kills} --seed {a.seed}`: each command killed with SIGKILL at random moments, then run to the end; its outputs against one uninterrupted run.",
        "",
        f"Code: commit {subprocess.run(['git', 'rev-parse', '--short', 'HEAD'], cwd=ROOT, capture_output=True, text=True).stdout.strip()} (the binary given, copied before the first case).",
        "",
        "| command | reference s | kills landed | starts | records | duplicates | differing | result |",
        "|---|---:|---:|---:|---:|---:|---:|---|",
    ]
    failed = False
    for name in only:
        make, compare = commands[name]
        ref, got = work / f"{name}-ref", work / f"{name}-killed"
        t_ref = run_to_end(make(ref), log)
        landed, starts = campaign(make(got), t_ref, a.kills, rng, log)
        n, dups, diffs = compare(ref, got)
        ok = dups == 0 and diffs == 0 and landed >= a.kills
        failed |= not ok
        lines.append(f"| {name} | {t_ref:.1f} | {landed} | {starts} | {n} | {dups} | {diffs} | {'identical' if ok else 'DIFFERS'} |")
        print(lines[-1], flush=True)
    lines += ["", "records: trial rows (run, suite), arrangements + attempts (collect), epochs (train), files (merge)."]
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    if failed:
        print(f"kept for inspection: {work}", file=sys.stderr)
        sys.exit(1)
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
