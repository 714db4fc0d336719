#!/usr/bin/env bash
# The speed issue's oracle measurement: the oracle rehearsing without and with MuJoCo's
# sleeping (oracle:sleep=0, oracle:sleep=1), 20 trials of every scenario on seed 2 (never the
# published seed 1), into results/speed/oracle-sleep/runs/{sleep0,sleep1}/<scenario>/; then
# results/speed/oracle-sleep/summary.md (success and planning time per scenario, before and
# after). Every run resumes where it stopped. JOBS sets the workers.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN="${BIN:-target/release/clutterbench}"
JOBS="${JOBS:-$(nproc)}"
OUT=results/speed/oracle-sleep
for s in block-normal block-medium block-dense novel-single novel-medium novel-dense; do
  "$BIN" run --planner oracle:sleep=0 --label oracle-nosleep --scenario "$s" --trials 20 --seed 2 --jobs "$JOBS" --out "$OUT/runs/sleep0/$s"
  "$BIN" run --planner oracle:sleep=1 --label oracle --scenario "$s" --trials 20 --seed 2 --jobs "$JOBS" --out "$OUT/runs/sleep1/$s"
done
python3 scripts/oracle-sleep-summary.py "$OUT/runs" > "$OUT/summary.md"
