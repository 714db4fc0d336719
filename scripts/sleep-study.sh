#!/usr/bin/env bash
# The speed issue's sleeping study: benchmarks/suites/sleep-study.toml (every paper-sim planner,
# all six scenarios, 630 trials on the dev split) without and with MuJoCo's sleeping in
# settling and execution, into results/speed/sleeping/{off,on}/; then
# results/speed/sleeping/summary.md (scripts/sleep-agreement.py: agreement of outcomes and of
# the executed grasps, the discordant pairs and their exact binomial test, the decision rule).
# Both suites resume where they stopped. JOBS sets the workers, BIN the binary.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN="${BIN:-target/release/clutterbench}"
JOBS="${JOBS:-$(nproc)}"
OUT=results/speed/sleeping
mkdir -p "$OUT"
# The "on" suite is the same file with one key more (top-level keys go before the tables).
{ echo "sleep = true"; cat benchmarks/suites/sleep-study.toml; } > "$OUT/sleep-study-on.toml"
"$BIN" suite benchmarks/suites/sleep-study.toml --out "$OUT/off" --jobs "$JOBS"
"$BIN" suite "$OUT/sleep-study-on.toml" --out "$OUT/on" --jobs "$JOBS"
python3 scripts/sleep-agreement.py "$OUT/off/runs" "$OUT/on/runs" > "$OUT/summary.md"
cat "$OUT/summary.md"
