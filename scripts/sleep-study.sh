#!/usr/bin/env bash
# The speed issue's sleeping study: benchmarks/suites/sleep-study.toml (every paper-sim planner,
# all six scenarios, 630 trials on the dev split) run three times, into
# results/speed/sleeping/{off,on,execution}/: as written; with MuJoCo's sleeping in settling
# and execution (`sleep = true`: the piles settle differently, so the trials meet other
# scenes); and with sleeping in trial execution only (`sleep_execution = true`: the same
# settled scenes, so the same grasps). Then scripts/sleep-agreement.py (agreement of outcomes
# and of the executed grasps, the discordant pairs and their exact binomial test, the decision
# rule) of each against the first: results/speed/sleeping/summary.md (settling and execution)
# and summary-execution.md (execution only). The suites resume where they stopped. JOBS sets
# the workers, BIN the binary.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN="${BIN:-target/release/clutterbench}"
JOBS="${JOBS:-$(nproc)}"
OUT=results/speed/sleeping
mkdir -p "$OUT"
# The other suites are the same file with one key more (top-level keys go before the tables).
{ echo "sleep = true"; cat benchmarks/suites/sleep-study.toml; } > "$OUT/sleep-study-on.toml"
{ echo "sleep_execution = true"; cat benchmarks/suites/sleep-study.toml; } > "$OUT/sleep-study-execution.toml"
"$BIN" suite benchmarks/suites/sleep-study.toml --out "$OUT/off" --jobs "$JOBS"
"$BIN" suite "$OUT/sleep-study-on.toml" --out "$OUT/on" --jobs "$JOBS"
python3 scripts/sleep-agreement.py "$OUT/off/runs" "$OUT/on/runs" > "$OUT/summary.md"
cat "$OUT/summary.md"
"$BIN" suite "$OUT/sleep-study-execution.toml" --out "$OUT/execution" --jobs "$JOBS"
python3 scripts/sleep-agreement.py "$OUT/off/runs" "$OUT/execution/runs" > "$OUT/summary-execution.md"
cat "$OUT/summary-execution.md"
