#!/usr/bin/env python3
"""May a suite's runs be published from this checkout? `make publish` asks this of every
run.json under RUNS. A run qualifies when
- it was built from committed code (`dirty` false), and that commit's code is this checkout's
  HEAD's: the paths build.rs's CODE_PATHS names (the ones that make a build dirty) are the same
  in both commits, so a commit of documentation, scripts or weights after the run does not
  force a rerun, and a change to the code does;
- every weights file it read (run.json's `weights`: file name -> sha256) is committed: some
  tracked *.safetensors file in HEAD, unmodified in the working tree, has that sha256. Weights
  are not code (they do not make a build dirty), so this is the check that the weights a
  published figure came from are the ones a clone gets.
Exits 1 naming the first run that fails and why, 0 when all qualify.

usage: scripts/publish-check.py RUNS
"""
import hashlib
import json
import re
import subprocess
import sys
from pathlib import Path


def git(*args):
    done = subprocess.run(["git", *args], capture_output=True, text=True)
    return done.returncode, done.stdout


def code_paths():
    """build.rs's CODE_PATHS, read from build.rs so the two lists cannot drift apart."""
    text = Path("build.rs").read_text()
    m = re.search(r"const CODE_PATHS: \[&str; \d+\] = \[(.*?)\];", text, re.S)
    if not m:
        sys.exit("build.rs: no CODE_PATHS list found (publish-check.py reads it)")
    return re.findall(r'"([^"]+)"', m.group(1))


def committed_weights():
    """sha256 -> path of every tracked *.safetensors file whose working copy is HEAD's."""
    _, tracked = git("ls-files", "-z", "--", "*.safetensors")
    _, modified = git("ls-files", "-z", "--modified", "--deleted", "--", "*.safetensors")
    changed = set(filter(None, modified.split("\0")))
    out = {}
    for path in filter(None, tracked.split("\0")):
        if path in changed:
            continue
        h = hashlib.sha256()
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
        out[h.hexdigest()] = path
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__.strip().splitlines()[-1])
    runs = Path(sys.argv[1])
    manifests = sorted(runs.rglob("run.json"))
    if not manifests:
        sys.exit(f"{runs}: no run.json below it")
    rc, head = git("rev-parse", "HEAD")
    if rc != 0:
        sys.exit("not a git checkout: publishing needs the commits the runs name")
    head = head.strip()
    paths = [p for p in code_paths() if Path(p).exists()]
    weights = None
    same_code = {}
    for path in manifests:
        m = json.loads(path.read_text())
        commit, dirty = m.get("commit"), m.get("dirty")
        if dirty is not False:
            sys.exit(f"{path}: made by a build with uncommitted code (dirty: {dirty}); rerun the suite with the committed code")
        if commit not in same_code:
            if git("cat-file", "-e", f"{commit}^{{commit}}")[0] != 0:
                sys.exit(f"{path}: made by commit {commit}, which this checkout does not have")
            same_code[commit] = git("diff", "--quiet", commit, head, "--", *paths)[0] == 0
        if not same_code[commit]:
            sys.exit(f"{path}: made by commit {commit}, whose code ({', '.join(paths)}) differs from HEAD {head}'s; rerun the suite with this checkout's code")
        for name, sha in (m.get("weights") or {}).items():
            if weights is None:
                weights = committed_weights()
            if sha not in weights:
                sys.exit(f"{path}: its weights {name} (sha256 {sha[:12]}...) are no committed, unmodified *.safetensors file of this checkout; commit them, or rerun with committed weights")
    print(f"{runs}: {len(manifests)} run folder(s), made by code identical to HEAD's ({', '.join(c[:8] for c in same_code)}), every weights file committed")


if __name__ == "__main__":
    main()
