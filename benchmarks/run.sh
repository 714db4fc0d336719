#!/usr/bin/env bash
# `make bench`: the main job. Measures simulator speed, renders one scene per scenario, runs
# every planner suite on the six scenarios, and writes the result tables. Every figure under
# results/ comes from this script. Resumable: finished trials in results/runs are kept.
#   TRIALS (default 20) and JOBS (default: all cores) may be set to change the run size.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=target/release/clutterbench
TRIALS="${TRIALS:-20}"
JOBS="${JOBS:-$(nproc)}"
SCENARIOS="block-normal block-medium block-dense novel-single novel-medium novel-dense"
PLANNERS="random oracle"

echo "== simulator speed (results/bench/sim_speed.csv)"
cargo bench --bench sim_speed

echo "== perception speed and collision-check quality (results/bench/perception_*.csv)"
cargo bench --bench perception_speed

echo "== one scene per scenario (results/scenes/)"
for s in $SCENARIOS; do
  "$BIN" scene --scenario "$s" --seed 1 --out "results/scenes/$s"
done

echo "== suites: $PLANNERS x $SCENARIOS, $TRIALS trials each (results/runs/)"
for p in $PLANNERS; do
  for s in $SCENARIOS; do
    "$BIN" run --planner "$p" --scenario "$s" --trials "$TRIALS" --seed 1 --jobs "$JOBS" --out "results/runs/$p/$s"
  done
done

echo "== tables (results/tables/, results/bench/trial_breakdown.md)"
"$BIN" table --runs results/runs --out results/tables --name baselines --order "$(echo $PLANNERS | tr ' ' ,)"
python3 benchmarks/trial_breakdown.py
