#!/usr/bin/env bash
# `make weights`: the grasp datasets and every network's weights, from scratch, in the paper's
# two rounds: scorers trained on uniform and ground-truth-normal candidates, then a bootstrap
# collection sampled on the trained shape completion and a second round on both datasets.
# Each step resumes where a killed run stopped (collection per arrangement, training per
# epoch) and skips what is already there: delete a data/ folder or weights/<net>.safetensors
# to redo a step. ARRANGEMENTS (default 3000) and BOOT_ARRANGEMENTS change the datasets' sizes.
#
# The training commands are the ones that made the committed weights. On 2 cores two
# trainings run side by side with one thread each (RAYON_NUM_THREADS=1): candle's elementwise
# ops spin in thread barriers, so two one-thread trainings get more done than one on two
# threads. Weights are reproducible for a given thread count (gemm's summation order
# depends on it).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=target/release/clutterbench
ARRANGEMENTS="${ARRANGEMENTS:-3000}"
DATA=data/train-blocks
BOOT=data/train-blocks-bootstrap
BOOT_ARRANGEMENTS="${BOOT_ARRANGEMENTS:-200}"

# The committed weights were trained on the committed datasets (a collection stopped at 1,185
# of its 3,000 arrangements, and the bootstrap): while every final weights file is there, the
# datasets are left as they are, so the weights keep matching them.
final_weights_exist() {
  for net in autoencoder shape-completion gsp g2n2 g2n2-nomsg g2n2-fcn g2n2-gcn; do
    [ -f "weights/$net.safetensors" ] || return 1
  done
}
collect() {
  if final_weights_exist; then
    echo "== $1: every final weights file exists, the dataset is kept as it is (delete weights/ to redo everything)"
    return
  fi
  "$BIN" collect --out "$@" --jobs "$(nproc)"
}

echo "== dataset: $ARRANGEMENTS arrangements x 32 attempts ($DATA)"
collect "$DATA" --arrangements "$ARRANGEMENTS"
"$BIN" dataset-stats "$DATA"

# train NET OUT_DIR REPORT_DIR [ARGS...]: one training, one thread, skipped when its weights exist.
train() {
  local net=$1 out=$2 report=$3
  shift 3
  if [ -f "$out/$net.safetensors" ]; then
    echo "== $net: $out/$net.safetensors exists (delete it to retrain)"
    return
  fi
  echo "== train $net -> $out"
  mkdir -p "$out" "$report/$net"
  RAYON_NUM_THREADS=1 "$BIN" train "$net" --out "$out/$net.safetensors" --report-dir "$report/$net" --jobs 1 "$@" > "$report/$net/train.log" 2>&1 \
    || { cat "$report/$net/train.log"; return 1; }
  tail -n 3 "$report/$net/train.log"
}

# Round 1: every scorer on the uniform and ground-truth normal candidates (weights/round1/,
# not committed: the committed round-1 weights are in the history at 8d816fb). Skipped for a
# network whose final weights exist.
R1=weights/round1
round1() {
  local net=$1
  shift
  if [ -f "weights/$net.safetensors" ]; then
    echo "== $net: final weights exist, round 1 not needed"
    return
  fi
  train "$net" "$R1" results/training/round1 "$@"
}
# The autoencoder first: its frozen encoder gives the graph networks their node features.
# It and shape completion learn from the first 600 arrangements (thinned), which is plenty
# for reconstruction and keeps them to minutes.
train autoencoder weights results/training --data "$DATA" --max-arrangements 600 --max-examples 16000 --epochs 5 --patience 2 --batch-size 32
train shape-completion weights results/training --data "$DATA" --max-arrangements 600 --max-examples 10000 --epochs 14 --patience 3 --batch-size 32 &
sc=$!
round1 gsp --data "$DATA" --epochs 10 --patience 3
# The graph networks share one budget (6 epochs, patience 2) so the ablations compare fairly.
round1 g2n2 --data "$DATA" --epochs 6 --patience 2 &
g2n2=$!
for net in g2n2-nomsg g2n2-gcn g2n2-fcn; do
  round1 "$net" --data "$DATA" --epochs 6 --patience 2
done
wait "$g2n2" "$sc"

# Round 2, the paper's bootstrap: new arrangements whose candidates are sampled on the
# trained shape completion's output (the distribution the g2n2 planner ranks), then every
# scorer continues from its round-1 weights on both folders.
echo "== bootstrap dataset: $BOOT_ARRANGEMENTS arrangements x 32 attempts on normal_completed ($BOOT)"
collect "$BOOT" --seed 2 --arrangements "$BOOT_ARRANGEMENTS" --samplers normal_completed=1 --completion weights/shape-completion.safetensors
"$BIN" dataset-stats "$BOOT"
both=(--data "$DATA" --data "$BOOT")
train g2n2 weights results/training "${both[@]}" --init "$R1/g2n2.safetensors" --epochs 2 --patience 2 &
g2n2=$!
for net in gsp g2n2-nomsg g2n2-gcn g2n2-fcn; do
  train "$net" weights results/training "${both[@]}" --init "$R1/$net.safetensors" --epochs 2 --patience 2
done
wait "$g2n2"

echo "== held-out evaluation (results/training/heldout.csv)"
"$BIN" evaluate "${both[@]}" --jobs "$(nproc)" --out results/training/heldout.csv

# The 6gn baseline's networks on both folders (an epoch on all attempts is hours per network
# here; see the README's 6gn deviations), side by side on one thread each: the evaluator one
# epoch on every fourth-or-so attempt; the sampler one epoch on every success of every
# arrangement, its KL weight warming up over the first 300 steps (thinning the attempts
# instead left about one success per cloud, and the decoder learnt the grasp from the cloud
# alone).
train 6gn-evaluator weights results/training "${both[@]}" --max-examples 12000 --epochs 1 --patience 1 --batch-size 16 --lr 0.0005 &
ev=$!
train 6gn-sampler weights results/training "${both[@]}" --epochs 1 --patience 1 --batch-size 16 --lr 0.001 --kl-warmup-steps 300
wait "$ev"
echo "== 6gn held-out evaluation (results/training/6gn-heldout.csv)"
RAYON_NUM_THREADS=1 "$BIN" evaluate-6gn "${both[@]}" --max-clouds 30 --samples 100 --refine-clouds 1 --out results/training/6gn-heldout.csv
