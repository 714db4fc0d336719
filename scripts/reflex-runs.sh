#!/usr/bin/env bash
# The execution-realism issue's measurement: random, oracle, gsp and g2n2 on block-normal,
# block-dense and novel-dense, 101 paired trials (seed 1, the published cells' trials) with
# the collision reflex, the speed-limited finger drive and piles at rest, today's weights
# (trained on labels made without the reflex). Into results/reflex/runs/<planner>/<scenario>/,
# never mixed with the published runs of the old execution (results/paper-sim); then the table
# and the before/after comparison (results/reflex/before-after.md). Every run resumes where
# it stopped. PLANNERS and SCENARIOS (space separated) narrow it; JOBS sets the workers.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN="${BIN:-target/release/clutterbench}"
JOBS="${JOBS:-$(nproc)}"
SCENARIOS="${SCENARIOS:-block-normal block-dense novel-dense}"
PLANNERS="${PLANNERS:-gsp g2n2 random oracle}"
for p in $PLANNERS; do
  for s in $SCENARIOS; do
    "$BIN" run --planner "$p" --scenario "$s" --trials 101 --seed 1 --jobs "$JOBS" --out "results/reflex/runs/$p/$s"
  done
done
"$BIN" table --runs results/reflex/runs --out results/reflex --name reflex --order random,oracle,gsp,g2n2
python3 scripts/reflex-compare.py results/paper-sim/runs results/reflex/runs > results/reflex/before-after.md
