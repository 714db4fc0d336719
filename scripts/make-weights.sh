#!/usr/bin/env bash
# `make weights`: the grasp datasets and every network's weights, from scratch, in the paper's
# two rounds: scorers trained on uniform and ground-truth-normal candidates, then a bootstrap
# collection sampled on the trained shape completion and a second round on both datasets;
# and the 6gn baseline's networks on a household object set, as the paper's 6-DoF GraspNet
# was trained on household objects (its evaluator with hard negatives, as 6-DoF GraspNet's).
# Every network trains until its validation plateaus (the paper's rule: up to 80 epochs,
# stopping after 3 without improvement, the best epoch kept), not for a fixed few epochs.
#
# Each step resumes where a killed run stopped (collection per arrangement, training per
# epoch) and skips what is already there: delete a data/ folder or a weights file to redo a
# step. WEIGHTS (default weights/next/, the folder the planners load) is where the weights go,
# REPORTS (default results/training/next) where their learning curves and logs go;
# ARRANGEMENTS (3000),
# BOOT_ARRANGEMENTS (500, the first round's 200 of 1,185 scaled to 3,000) and
# HOUSEHOLD_ARRANGEMENTS (1500) change the datasets' sizes; BIN (default target/release/clutterbench)
# is the binary, a copy of it for a run of many hours that outlasts rebuilds.
#
# On 2 cores two trainings run side by side with one thread each (RAYON_NUM_THREADS=1):
# candle's elementwise ops spin in thread barriers, so two one-thread trainings get more
# done than one on two threads. Weights are reproducible for a given thread count (gemm's
# summation order depends on it).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN="${BIN:-target/release/clutterbench}"
W="${WEIGHTS:-weights/next}"
REP="${REPORTS:-results/training/next}"
ARRANGEMENTS="${ARRANGEMENTS:-3000}"
BOOT_ARRANGEMENTS="${BOOT_ARRANGEMENTS:-500}"
HOUSEHOLD_ARRANGEMENTS="${HOUSEHOLD_ARRANGEMENTS:-1500}"
DATA=data/train-blocks
BOOT=data/train-blocks-bootstrap
HOUSE=data/train-household
PLATEAU=(--epochs 80 --patience 3)

collect() {
  "$BIN" collect --out "$@" --jobs "$(nproc)"
}

# train NET OUT_DIR REPORT_DIR [ARGS...]: one training, one thread, skipped when its weights
# exist. A lock per weights file keeps a second copy of this script (a resubmit, another
# terminal) from training the same network at once; the log is appended to, so a resumed
# training keeps the epochs it printed before it was killed.
train() {
  local net=$1 out=$2 report=$3
  shift 3
  if [ -f "$out/$net.safetensors" ]; then
    echo "== $net: $out/$net.safetensors exists (delete it to retrain)"
    return
  fi
  echo "== train $net -> $out"
  mkdir -p "$out" "$report/$net"
  local rc=0
  flock -n -E 75 "$out/$net.lock" env RAYON_NUM_THREADS=1 "$BIN" train "$net" --out "$out/$net.safetensors" --report-dir "$report/$net" --jobs 1 --encoder "$W/autoencoder.safetensors" "$@" >> "$report/$net/train.log" 2>&1 || rc=$?
  if [ "$rc" -eq 75 ]; then
    echo "== $net: another process is training it (it holds $out/$net.lock)" >&2
    return 1
  elif [ "$rc" -ne 0 ]; then
    tail -n 20 "$report/$net/train.log"
    return 1
  fi
  rm -f "$out/$net.lock"
  tail -n 3 "$report/$net/train.log"
}

# The datasets come first (the bootstrap round samples on the trained shape completion), then
# the scorers train in two lanes of about equal length, one thread each. A scorer's round 2
# starts from its round-1 weights ($W/round1/, not committed), so both rounds of a network
# run in the same lane, one after the other.
echo "== dataset: $ARRANGEMENTS arrangements x 32 attempts ($DATA)"
collect "$DATA" --arrangements "$ARRANGEMENTS"
"$BIN" dataset-stats "$DATA"

# The autoencoder and shape completion learn from the first 600 arrangements (thinned),
# plenty for reconstruction; the autoencoder's frozen encoder gives the graph networks their
# node features, the shape completion is the bootstrap round's sampler.
train autoencoder "$W" "$REP" --data "$DATA" --max-arrangements 600 --max-examples 16000 "${PLATEAU[@]}" --batch-size 32 &
ae=$!
train shape-completion "$W" "$REP" --data "$DATA" --max-arrangements 600 --max-examples 10000 "${PLATEAU[@]}" --batch-size 32
wait "$ae"

# The paper's bootstrap: new arrangements whose candidates are sampled on the trained shape
# completion's output (the distribution the g2n2 planner ranks).
echo "== bootstrap dataset: $BOOT_ARRANGEMENTS arrangements x 32 attempts on normal_completed ($BOOT)"
collect "$BOOT" --seed 2 --arrangements "$BOOT_ARRANGEMENTS" --samplers normal_completed=1 --completion "$W/shape-completion.safetensors"
"$BIN" dataset-stats "$BOOT"

# The 6gn baseline's data: the household set (objects/household: 16 kinds disjoint from the
# novel test kinds), 8-24 objects a scene as the novel scenarios drop.
echo "== household dataset: $HOUSEHOLD_ARRANGEMENTS arrangements x 32 attempts ($HOUSE)"
collect "$HOUSE" --seed 3 --arrangements "$HOUSEHOLD_ARRANGEMENTS" --objects objects/household --objects-per-scene 8-24
"$BIN" dataset-stats "$HOUSE"

R1="$W/round1"
both=(--data "$DATA" --data "$BOOT")
# scorer NET: round 1 on the uniform and ground-truth normal candidates, then round 2 from
# those weights on both folders; round 1 is skipped when the final weights exist.
scorer() {
  local net=$1
  if [ ! -f "$W/$net.safetensors" ]; then
    train "$net" "$R1" "$REP/round1" --data "$DATA" "${PLATEAU[@]}" || return 1
  fi
  train "$net" "$W" "$REP" "${both[@]}" --init "$R1/$net.safetensors" "${PLATEAU[@]}"
}
# The evaluator learns from every attempt plus two perturbed copies of each training success
# kept as hard negatives when the cloud shows they collide or hold nothing; the sampler from
# every success, its KL weight warming up over the first 300 steps.
house=(--data "$HOUSE" --objects objects/household)
sixdof() {
  train 6gn-evaluator "$W" "$REP" "${house[@]}" --hard-negatives 2 "${PLATEAU[@]}" --batch-size 16 --lr 0.0005 || return 1
  train 6gn-sampler "$W" "$REP" "${house[@]}" "${PLATEAU[@]}" --batch-size 16 --lr 0.001 --kl-warmup-steps 300
}

# Lane A: g2n2 (the longest), then its three ablations, which train 3-25x faster than it
# (one thread: g2n2 about 80 samples/s, nomsg 255, gcn 490, fcn 1,950); lane B: gsp and the
# 6gn pair (PointNet++ on 1,024 points a grasp: 25-63 samples/s).
( scorer g2n2 && scorer g2n2-fcn && scorer g2n2-gcn && scorer g2n2-nomsg ) &
lane_a=$!
( scorer gsp && sixdof ) &
lane_b=$!
fail=0
wait "$lane_a" || fail=1
wait "$lane_b" || fail=1
[ "$fail" -eq 0 ] || { echo "make-weights: a training failed (its log is printed above)" >&2; exit 1; }

echo "== held-out evaluation ($REP/heldout.csv)"
"$BIN" evaluate "${both[@]}" --encoder "$W/autoencoder.safetensors" --weights-dir "$W" --jobs "$(nproc)" --out "$REP/heldout.csv"
echo "== 6gn held-out evaluation ($REP/6gn-heldout.csv)"
RAYON_NUM_THREADS=1 "$BIN" evaluate-6gn "${house[@]}" --sampler "$W/6gn-sampler.safetensors" --evaluator "$W/6gn-evaluator.safetensors" --max-clouds 30 --samples 100 --refine-clouds 10 --out "$REP/6gn-heldout.csv"
