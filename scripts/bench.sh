#!/usr/bin/env bash
# `make bench` (the main job) and `make bench-quick`: run suites of benchmarks/suites/ into
# out/<suite>/ (ignored by git) with the committed code and weights, and report each suite's
# wall time. A suite resumes only its own earlier trials (its run.json files name the code;
# a folder made by other code is refused, see `clutterbench suite --force-resume`). The
# committed results/ change only through `make publish`. After each suite its time split
# (settle / plan / execute per planner) is printed and written to OUT/<suite>/time-split.md.
#   SUITES (default "paper-sim ablation"), JOBS (default: all cores), OUT (default out).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=target/release/clutterbench
SUITES="${SUITES:-paper-sim ablation}"
JOBS="${JOBS:-$(nproc)}"
OUT="${OUT:-out}"
for s in $SUITES; do
  file="benchmarks/suites/$s.toml"
  [ -f "$file" ] || { echo "no suite file $file (SUITES names files of benchmarks/suites/)" >&2; exit 2; }
  echo "== suite $s -> $OUT/$s"
  start=$(date +%s)
  "$BIN" suite "$file" --out "$OUT/$s" --jobs "$JOBS"
  echo "== suite $s: $(( $(date +%s) - start )) s wall on $JOBS workers; tables in $OUT/$s/table.md"
  # Where the time went: settle / plan / execute per planner (worker-hours) and per cell.
  python3 benchmarks/trial_breakdown.py "$OUT/$s/runs" --out "$OUT/$s/time-split.md"
done
