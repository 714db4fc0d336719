#!/usr/bin/env bash
# `make galleries`: the full report of every published suite, rebuilt from its recorded trials
# into out/galleries/<suite>/index.html (12 trial pictures per cell, failures first). The
# pictures are deterministic (each scene is rebuilt from its recorded seed), so results/ keeps
# only two a cell (`make publish`) and the history does not grow by megabytes a publication.
#   SUITES (default: every results/<suite>/ with a suite.toml), PER_CELL (12), JOBS (all cores).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=target/release/clutterbench
JOBS="${JOBS:-$(nproc)}"
PER_CELL="${PER_CELL:-12}"
SUITES="${SUITES:-$(for f in results/*/suite.toml; do basename "$(dirname "$f")"; done)}"
for s in $SUITES; do
  [ -d "results/$s/runs" ] || { echo "results/$s has no runs/: not a published suite" >&2; exit 1; }
  order=$(python3 -c 'import sys, tomllib; s = tomllib.load(open(sys.argv[1], "rb")); print(",".join(p.get("label", p["spec"].split(":")[0]) for p in s["planners"]))' "results/$s/suite.toml")
  "$BIN" report --runs "results/$s/runs" --out "out/galleries/$s" --per-cell "$PER_CELL" --order "$order" --jobs "$JOBS" --title "clutterbench suite $s (full galleries)"
done
