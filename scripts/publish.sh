#!/usr/bin/env bash
# `make publish`: copy finished suites from out/<suite>/ to results/<suite>/, the only way the
# committed suite results change. Refuses a suite that is unfinished (no table.md: the suite
# writes its tables after its last trial) or whose runs were made by code other than this
# checkout's HEAD, or by uncommitted code. Keeps two trial pictures a cell (the full galleries:
# `make galleries`). Commit results/<suite>/ afterwards.
#   SUITES (default "paper-sim ablation"), OUT (default out).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=target/release/clutterbench
SUITES="${SUITES:-paper-sim ablation}"
OUT="${OUT:-out}"
head=$(git rev-parse HEAD)
for s in $SUITES; do
  src="$OUT/$s"
  [ -f "$src/table.md" ] || { echo "$src: not a finished suite (no table.md); run SUITES=$s make bench first" >&2; exit 1; }
  while IFS= read -r f; do
    python3 - "$f" "$head" <<'PY' || exit 1
import json, sys
path, head = sys.argv[1], sys.argv[2]
m = json.load(open(path))
if m.get("commit") != head or m.get("dirty") is not False:
    sys.exit(f"{path}: made by commit {m.get('commit')} (dirty: {m.get('dirty')}), not this checkout's HEAD {head}; rerun the suite with the committed code")
PY
  done < <(find "$src/runs" -name run.json)
  rm -rf "results/$s.tmp" && cp -r "$src" "results/$s.tmp"
  # Two trial pictures a cell, not the suite's full galleries: the page is rebuilt with
  # --per-cell 2 so it shows only what is committed (`make galleries` rebuilds the full ones
  # into out/galleries/ from the recorded seeds).
  rm -rf "results/$s.tmp/cells"
  order=$(python3 -c 'import sys, tomllib; s = tomllib.load(open(sys.argv[1], "rb")); print(",".join(p.get("label", p["spec"].split(":")[0]) for p in s["planners"]))' "$src/suite.toml")
  "$BIN" report --runs "results/$s.tmp/runs" --out "results/$s.tmp" --per-cell 2 --order "$order" --jobs "$(nproc)" --title "clutterbench suite $s"
  rm -rf "results/$s" && mv "results/$s.tmp" "results/$s"
  echo "published $src -> results/$s (git add results/$s && git commit; full galleries: make galleries)"
done
