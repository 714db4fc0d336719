#!/usr/bin/env bash
# The speed issue's matrix-kernel study: do gemm's AVX-512 kernels (`--features avx512`, about
# twice the AVX2 kernels' multiply-adds a second on AVX-512 cores: benchmarks/simd.sh) change
# what the benchmark measures? They round differently, so the networks' outputs differ in
# their last bits. benchmarks/suites/simd-study.toml (the planners that run networks, on the
# sleeping study's 450 trials of theirs) is run with a build that has them, into
# results/speed/simd/avx512, and paired with the committed AVX2 runs of
# results/speed/sleeping/execution (made by 39a1ca7; the planners and networks have not
# changed since) by scripts/simd-agreement.py -> results/speed/simd/summary.md, under the
# sleeping study's rule. The suite resumes where it stopped. JOBS sets the workers. Needs an
# AVX-512 CPU (it says so and stops otherwise). BIN: an AVX-512 build already made (skips the
# build into target-avx512/).
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS="${JOBS:-$(nproc)}"
OUT=results/speed/simd
grep -qw avx512f /proc/cpuinfo || { echo "simd-study: this CPU has no AVX-512, so both builds run the AVX2 kernels" >&2; exit 1; }
[ -f third_party/mujoco/lib/libmujoco.so ] || ./scripts/fetch-mujoco.sh
if [ -z "${BIN:-}" ]; then
  cargo build --release --features avx512 --target-dir target-avx512
  BIN=target-avx512/release/clutterbench
fi
mkdir -p "$OUT"
"$BIN" suite benchmarks/suites/simd-study.toml --out "$OUT/avx512" --jobs "$JOBS"
python3 scripts/simd-agreement.py results/speed/sleeping/execution/runs "$OUT/avx512/runs" > "$OUT/summary.md"
cat "$OUT/summary.md"
