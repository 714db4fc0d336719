#!/usr/bin/env bash
# `make publish`: copy finished suites from out/<suite>/ to results/<suite>/, the only way the
# committed suite results change. Refuses a suite that is unfinished (no table.md: the suite
# writes its tables after its last trial), or whose runs were made by uncommitted code, by a
# commit whose code differs from HEAD's, or with weights that are not committed
# (scripts/publish-check.py). Keeps two trial pictures a cell (the full galleries:
# `make galleries`). Commit results/<suite>/ afterwards.
#   SUITES (default "paper-sim ablation"), OUT (default out).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=target/release/clutterbench
SUITES="${SUITES:-paper-sim ablation}"
OUT="${OUT:-out}"
for s in $SUITES; do
  src="$OUT/$s"
  [ -f "$src/table.md" ] || { echo "$src: not a finished suite (no table.md); run SUITES=$s make bench first" >&2; exit 1; }
  python3 scripts/publish-check.py "$src/runs" || exit 1
  rm -rf "results/$s.tmp" && cp -r "$src" "results/$s.tmp"
  # Two trial pictures a cell, not the suite's full galleries: the page is rebuilt with
  # --per-cell 2 so it shows only what is committed (`make galleries` rebuilds the full ones
  # into out/galleries/ from the recorded seeds).
  rm -rf "results/$s.tmp/cells"
  order=$(python3 -c 'import sys, tomllib; s = tomllib.load(open(sys.argv[1], "rb")); print(",".join(p.get("label", p["spec"].split(":")[0]) for p in s["planners"]))' "$src/suite.toml")
  "$BIN" report --runs "results/$s.tmp/runs" --out "results/$s.tmp" --per-cell 2 --order "$order" --jobs "$(nproc)" --title "clutterbench suite $s"
  rm -rf "results/$s" && mv "results/$s.tmp" "results/$s"
  # The page names the run folders it was built from: the published ones, not the staging copy.
  sed -i "s#results/$s\.tmp/#results/$s/#g" "results/$s/index.html"
  echo "published $src -> results/$s (git add results/$s && git commit; full galleries: make galleries)"
done
