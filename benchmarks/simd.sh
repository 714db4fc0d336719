#!/usr/bin/env bash
# gemm's AVX-512 kernels (`--features avx512`) against its AVX2 ones (the default build), in
# one run on one machine: the 6gn networks (benchmarks/graspnet_speed.rs: evaluator forward,
# evaluator and sampler training steps, and a reference matrix product), then whole plans of
# the planners that run networks on dev-split trials (`clutterbench run`, planning time from
# trials.csv), each build in turn, ROUNDS times, with one thread. Ratios: AVX-512 over AVX2
# (above 1: faster). Writes results/bench/simd.md. The kernels round differently, so their
# plans may differ; whether that matters is scripts/simd-study.sh's question, not this one's.
# Needs an AVX-512 CPU. ROUNDS (default 2), TRIALS (default 3 a cell).
set -euo pipefail
cd "$(dirname "$0")/.."
ROUNDS="${ROUNDS:-2}"
TRIALS="${TRIALS:-3}"
OUT=results/bench/simd.md
grep -qw avx512f /proc/cpuinfo || { echo "simd: this CPU has no AVX-512, so both builds run the AVX2 kernels" >&2; exit 1; }
[ -f third_party/mujoco/lib/libmujoco.so ] || ./scripts/fetch-mujoco.sh
cargo build --release
cargo build --release --features avx512 --target-dir target-avx512
cargo bench --bench graspnet_speed --no-run
cargo bench --bench graspnet_speed --no-run --features avx512 --target-dir target-avx512
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for r in $(seq "$ROUNDS"); do
  for b in avx2 avx512; do
    if [ "$b" = avx2 ]; then dir=target; feat=(); else dir=target-avx512; feat=(--features avx512); fi
    RAYON_NUM_THREADS=1 cargo bench -q --bench graspnet_speed "${feat[@]}" --target-dir "$dir" -- 8 3 > "$tmp/graspnet-$b-$r.txt"
    for p in 6gn:refine=10 6gn:refine=0 g2n2 gsp; do
      for s in block-dense novel-dense; do
        RAYON_NUM_THREADS=1 "$dir/release/clutterbench" run --planner "$p" --scenario "$s" --trials "$TRIALS" --seed 5 --sleep-execution --out "$tmp/run-$b-$r/$p/$s" > /dev/null
      done
    done
  done
done
python3 - "$tmp" "$ROUNDS" > "$OUT" <<'PY'
import csv, re, sys
from pathlib import Path
tmp, rounds = Path(sys.argv[1]), int(sys.argv[2])
def rates(b):
    out = {}
    for r in range(1, rounds + 1):
        for line in open(tmp / f"graspnet-{b}-{r}.txt"):
            m = re.match(r"(reference matmul|evaluator forward|evaluator training step|sampler training step): ([\d.]+)", line)
            if m:
                out.setdefault(m[1], []).append(float(m[2]))
    return out
def plans(b):
    out = {}
    for r in range(1, rounds + 1):
        for f in (tmp / f"run-{b}-{r}").glob("*/*/trials.csv"):
            for row in csv.DictReader(open(f)):
                out.setdefault((f.parts[-3], f.parts[-2]), []).append(float(row["plan_ms"]) / 1e3)
    return out
a, b = rates("avx2"), rates("avx512")
print("# gemm's AVX-512 kernels against its AVX2 ones (benchmarks/simd.sh)\n")
print(f"One thread, {rounds} rounds alternating the builds; best rate of the rounds. Ratio: AVX-512 / AVX2.\n")
print("| what | unit | AVX2 | AVX-512 | ratio |\n|---|---|---:|---:|---:|")
for k in a:
    unit = "GFLOP/s" if k == "reference matmul" else "samples/s"
    print(f"| {k} | {unit} | {max(a[k]):.1f} | {max(b[k]):.1f} | {max(b[k]) / max(a[k]):.2f} |")
pa, pb = plans("avx2"), plans("avx512")
print(f"\nPlanning, mean seconds a trial over the rounds (dev split, seed 5, the first trials of each cell). Ratio: AVX2 / AVX-512 (speed-up).\n")
print("| planner | scenario | trials | AVX2 s | AVX-512 s | speed-up |\n|---|---|---:|---:|---:|---:|")
for key in sorted(pa):
    x, y = pa[key], pb.get(key, [])
    if y:
        print(f"| {key[0]} | {key[1]} | {len(x)} | {sum(x) / len(x):.2f} | {sum(y) / len(y):.2f} | {sum(x) / sum(y) * len(y) / len(x):.2f} |")
PY
cat "$OUT"
