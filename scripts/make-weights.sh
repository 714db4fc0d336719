#!/usr/bin/env bash
# `make weights`: the grasp dataset and every network's weights, from scratch. Each step
# resumes where a killed run stopped (collection per arrangement, training per epoch) and
# skips what is already there: delete data/train-blocks or weights/<net>.safetensors to
# redo a step. ARRANGEMENTS (default 3000) changes the dataset's size.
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

echo "== dataset: $ARRANGEMENTS arrangements x 32 attempts ($DATA)"
"$BIN" collect --out "$DATA" --arrangements "$ARRANGEMENTS" --jobs "$(nproc)"
"$BIN" dataset-stats "$DATA"

train() {
  local net=$1
  shift
  if [ -f "weights/$net.safetensors" ]; then
    echo "== $net: weights/$net.safetensors exists (delete it to retrain)"
    return
  fi
  echo "== train $net"
  mkdir -p "results/training/$net"
  RAYON_NUM_THREADS=1 "$BIN" train "$net" --data "$DATA" --jobs 1 "$@" > "results/training/$net/train.log" 2>&1 \
    || { cat "results/training/$net/train.log"; return 1; }
  tail -n 3 "results/training/$net/train.log"
}
mkdir -p weights

# The autoencoder first: its frozen encoder gives the graph networks their node features.
# It and shape completion learn from the first 600 arrangements (thinned), which is plenty
# for reconstruction and keeps them to minutes.
train autoencoder --max-arrangements 600 --max-examples 16000 --epochs 5 --patience 2 --batch-size 32
train shape-completion --max-arrangements 600 --max-examples 10000 --epochs 5 --patience 2 --batch-size 32 &
sc=$!
train gsp --epochs 10 --patience 3
wait "$sc"
# The graph networks share one budget (6 epochs, patience 2) so the ablations compare fairly.
train g2n2 --epochs 6 --patience 2 &
g2n2=$!
for net in g2n2-nomsg g2n2-gcn g2n2-fcn; do
  train "$net" --epochs 6 --patience 2
done
wait "$g2n2"

echo "== held-out evaluation (results/training/heldout.csv)"
"$BIN" evaluate --data "$DATA" --jobs "$(nproc)"
