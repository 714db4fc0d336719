#!/usr/bin/env python3
"""The bad-input table: the mistakes and faults a new user makes, each through the binary,
with its exit code, its message and what it wrote or left alone.

    python3 benchmarks/bad_inputs.py [--bin BIN] [--out results/bench/bad_inputs.md]

Every case runs in a fresh temporary folder on tiny runs (random planner, 160x120 images, dev
split). A case whose command exits 0 where a refusal was expected, or changes a file it must
not, is marked FAIL and the script exits 1. The tests in tests/ check the same behaviours;
this is the table a reader can rerun.
"""
import argparse
import hashlib
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SMALL = ["--width", "160", "--height", "120"]


def digest(folder):
    """sha256 of every file under folder (None when it does not exist)."""
    folder = Path(folder)
    if not folder.exists():
        return None
    h = hashlib.sha256()
    for p in sorted(folder.rglob("*")):
        if p.is_file():
            h.update(str(p.relative_to(folder)).encode())
            h.update(p.read_bytes())
    return h.hexdigest()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=str(ROOT / "target/release/clutterbench"))
    ap.add_argument("--out", default=str(ROOT / "results/bench/bad_inputs.md"))
    a = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="cb-bad-"))
    b = str(work / "clutterbench")
    shutil.copy2(a.bin, b)
    rows, failed = [], False

    def sh(args, **kw):
        return subprocess.run([b, *args], cwd=ROOT, capture_output=True, text=True, **kw)

    def run(out, *extra, trials="2", planner="random", scenario="block-normal"):
        return ["run", "--planner", planner, "--scenario", scenario, "--trials", trials, "--seed", "5", *SMALL, "--out", str(out), *extra]

    def case(what, args, guard, expect_fail=True, shown=None):
        """Runs args; records the exit code, the message's first error line, and whether
        `guard` (a folder) kept its bytes."""
        nonlocal failed
        before = digest(guard) if guard else None
        r = sh(args)
        after = digest(guard) if guard else None
        # The message: error/warning/note lines and their causes; else the last line of output.
        said = [l.strip() for l in r.stderr.splitlines() if l.strip() and not l.startswith(("Usage", "For more"))]
        msg = " / ".join(said) if said else (r.stdout.strip().splitlines() or [""])[-1]
        kept = "untouched" if before == after else "changed"
        ok = (r.returncode != 0) == expect_fail and (guard is None or before == after or not expect_fail)
        failed |= not ok
        cmd = shown or "clutterbench " + " ".join(x if not x.startswith(str(work)) else x.replace(str(work), "$T") for x in args)
        rows.append((what, cmd, r.returncode, msg.replace("|", "\\|").replace(str(work), "$T")[:400], kept if guard else "-", "ok" if ok else "FAIL"))
        print(rows[-1], flush=True)
        return r

    # 1. Two writers into one folder: the second is refused while the first runs.
    d = work / "two"
    first = subprocess.Popen([b, *run(d, trials="6")], cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for _ in range(100):
        if (d / "run.json").exists():
            break
        time.sleep(0.05)
    case("second run into a folder being written", run(d, trials="6"), None)
    first.wait()
    n = sum(1 for _ in open(d / "trials.csv")) - 1
    rows.append(("... the first run's rows afterwards", "(trials.csv)", 0, f"{n} rows, one header", "-", "ok" if n == 6 else "FAIL"))
    failed |= n != 6

    # 1b. A stale lock of a killed run is recovered.
    d = work / "stale"
    p = subprocess.Popen([b, *run(d, trials="6")], cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(1.5)
    p.kill()
    p.wait()
    case("resume after kill -9 (stale lock)", run(d, trials="6"), None, expect_fail=False)

    # 2. trials.csv without run.json.
    d = work / "orphan"
    d.mkdir()
    shutil.copy(work / "two" / "trials.csv", d / "trials.csv")
    case("folder with trials.csv, no run.json", run(d, planner="g2n2"), d)

    # 3. --force-resume across scenario / planner / split.
    d = work / "force"
    sh(run(d))
    case("--force-resume onto another scenario", run(d, "--force-resume", scenario="block-medium", trials="3"), d)
    case("--force-resume onto another planner", run(d, "--force-resume", planner="gsp", trials="3"), d)
    case("--force-resume onto another split", run(d, "--force-resume", "--split", "test", trials="3"), d)

    # 4. An edited object file refuses the resume.
    lib = work / "lib"
    shutil.copytree(ROOT / "objects", lib)
    d = work / "objects-edit"
    sh(run(d, "--objects", str(lib)))
    cube = lib / "blocks" / "cube.urdf"
    text = cube.read_text()
    mass = text.split('<mass value="')[1].split('"')[0]
    cube.write_text(text.replace(f'<mass value="{mass}"', f'<mass value="{float(mass) * 10}"'))
    case("resume after editing an object's URDF (mass x10)", run(d, "--objects", str(lib), trials="3"), d)

    # 5. merge of real shards into a run folder.
    suite = work / "tiny.toml"
    suite.write_text('trials = 2\nsplit = "dev"\nseed = 4\ncandidates = 20\nnoise = "none"\nwidth = 160\nheight = 120\nscenarios = ["block-normal"]\n\n[[planners]]\nspec = "random"\n')
    for k in ["1/2", "2/2"]:
        sh(["suite", str(suite), "--shard", k, "--out", str(work / f"shard{k[0]}")])
    case("merge into an existing run folder", ["merge", str(work / "shard1"), str(work / "shard2"), "--out", str(work / "two")], work / "two")

    # 6. --trials 0, a torn last row, table on a folder it cannot read.
    case("--trials 0", run(work / "zero", trials="0"), work / "zero")
    d = work / "torn"
    sh(run(d, trials="3"))
    with open(d / "trials.csv", "rb+") as f:
        f.seek(-20, 2)
        f.truncate()
    case("a torn last row (resume)", run(d, trials="3"), None, expect_fail=False)
    bad = work / "bad-table"
    shutil.copytree(work / "force", bad / "runs" / "x")
    (bad / "runs" / "x" / "summary.csv").write_text("not,a,summary\n1,2\n")
    case("table over an unreadable summary.csv", ["table", "--runs", str(bad / "runs"), "--out", str(bad / "tables")], bad)

    # 7. A user's set, as it arrives.
    case("custom scenario without --objects", ["scene", "--scenario", "custom-normal", "--seed", "3", "--out", str(work / "s1")], None)
    case("the user's set given to a paper scenario", ["scene", "--scenario", "block-normal", "--seed", "3", "--objects", str(lib / "blocks"), "--out", str(work / "s2")], None)
    case("--target-kind naming no kind", run(work / "tk", "--target-kind", "widget"), None)

    lines = [
        "# Bad input and faults (benchmarks/bad_inputs.py)",
        "",
        "`python3 benchmarks/bad_inputs.py`: each case through the binary; `$T` is the case's temporary folder.",
        "\"kept\": whether the folder the command must not harm has the same bytes afterwards.",
        "",
        f"Code: commit {subprocess.run(['git', 'rev-parse', '--short', 'HEAD'], cwd=ROOT, capture_output=True, text=True).stdout.strip()} (the binary given, copied before the first case).",
        "",
        "| case | command | exit | message | kept | result |",
        "|---|---|---:|---|---|---|",
    ]
    lines += [f"| {w} | `{c}` | {e} | {m} | {k} | {r} |" for w, c, e, m, k, r in rows]
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    if failed:
        print(f"kept for inspection: {work}", file=sys.stderr)
        sys.exit(1)
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
