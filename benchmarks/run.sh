#!/usr/bin/env bash
# `make bench`: the main job. Measures simulator speed, renders one scene per scenario, runs
# every planner suite on the six scenarios, and writes the result tables. Every figure under
# results/ comes from this script. Resumable: finished trials in results/runs and a finished
# sample-quality study are kept; delete a folder under results/ to recompute it.
#   TRIALS (default 20) and JOBS (default: all cores) may be set to change the run size.
# The planner suites run into their own folder, RUNS (default out/bench/runs, ignored by git):
# they resume only their own earlier trials, and the committed results/runs (made by
# scripts/paper-runs.sh at recorded commits) are never resumed into or changed.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=target/release/clutterbench
TRIALS="${TRIALS:-20}"
JOBS="${JOBS:-$(nproc)}"
SCENARIOS="block-normal block-medium block-dense novel-single novel-medium novel-dense"
PLANNERS="random oracle"
RUNS="${RUNS:-out/bench/runs}"

echo "== simulator, perception and network speed (results/bench/)"
cargo bench --bench sim_speed
cargo bench --bench nn_speed | tee results/bench/nn_speed.txt
cargo bench --bench train_speed | tee results/bench/train_speed.txt
cargo bench --bench collect_speed -- 8 "$JOBS"

echo "== perception speed and collision-check quality (results/bench/perception_*.csv)"
cargo bench --bench perception_speed
cargo bench --bench rehearsal_speed
cargo run --release --example scripted_grasp -- 1 6 > results/bench/scripted_grasp.csv

echo "== one scene per scenario (results/scenes/)"
for s in $SCENARIOS; do
  "$BIN" scene --scenario "$s" --seed 1 --out "results/scenes/$s"
done

echo "== suites: $PLANNERS x $SCENARIOS, $TRIALS trials each ($RUNS/)"
for p in $PLANNERS; do
  for s in $SCENARIOS; do
    "$BIN" run --planner "$p" --scenario "$s" --trials "$TRIALS" --seed 1 --jobs "$JOBS" --out "$RUNS/$p/$s"
  done
done

echo "== candidates and collision flags of one scene (results/inspect/), sample quality (results/sample_quality/)"
"$BIN" inspect --scenario block-dense --seed 1 --out results/inspect/block-dense
[ -f results/sample_quality/block-dense/summary.csv ] ||
  "$BIN" sample-quality --scenario block-dense --scenes 5 --seed 1 --candidates 10 --jobs "$JOBS" --out results/sample_quality/block-dense

echo "== tables ($RUNS/../tables/, results/bench/trial_breakdown.md)"
"$BIN" table --runs "$RUNS" --out "$RUNS/../tables" --name baselines --order "$(echo $PLANNERS | tr ' ' ,)"
python3 benchmarks/trial_breakdown.py
