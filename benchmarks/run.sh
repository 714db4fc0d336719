#!/usr/bin/env bash
# `make speed`: the parts' speed and quality. Measures simulator, perception and network
# speed, renders one scene per scenario, inspects one scene's candidates, and measures the
# samplers' success in simulation (results/bench/, results/scenes/, results/inspect/,
# results/sample_quality/). A finished sample-quality study is kept; delete its folder to
# recompute it. JOBS (default: all cores). The planner suites are `make bench`.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=target/release/clutterbench
JOBS="${JOBS:-$(nproc)}"
SCENARIOS="block-normal block-medium block-dense novel-single novel-medium novel-dense"

echo "== simulator, perception and network speed (results/bench/)"
cargo bench --bench sim_speed
cargo bench --bench nn_speed | tee results/bench/nn_speed.txt
cargo bench --bench train_speed | tee results/bench/train_speed.txt
RAYON_NUM_THREADS=1 cargo bench --bench graspnet_speed -- 8 3 | tee results/bench/graspnet_speed.txt
cargo bench --bench collect_speed -- 8 "$JOBS"

echo "== perception speed and collision-check quality (results/bench/perception_*.csv)"
cargo bench --bench perception_speed
cargo bench --bench rehearsal_speed
cargo bench --bench scene_cache_speed
cargo run --release --example scripted_grasp -- 1 6 > results/bench/scripted_grasp.csv

echo "== one scene per scenario (results/scenes/)"
for s in $SCENARIOS; do
  "$BIN" scene --scenario "$s" --seed 1 --out "results/scenes/$s"
done

echo "== candidates and collision flags of one scene (results/inspect/), sample quality (results/sample_quality/)"
"$BIN" inspect --scenario block-dense --seed 1 --out results/inspect/block-dense
[ -f results/sample_quality/block-dense/summary.csv ] ||
  "$BIN" sample-quality --scenario block-dense --scenes 5 --seed 1 --candidates 10 --jobs "$JOBS" --out results/sample_quality/block-dense

echo "== trial time breakdown of the published paper-sim runs (results/bench/trial_breakdown.md)"
python3 benchmarks/trial_breakdown.py results/paper-sim/runs --out results/bench/trial_breakdown.md
