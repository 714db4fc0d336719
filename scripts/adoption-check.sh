#!/usr/bin/env bash
# Behaviour unchanged across a refactor: trials 0 and 60 of every cell of the published suites
# (shard 1/60 of benchmarks/suites/paper-sim.toml and ablation.toml, the suites of
# results/paper-sim and results/ablation: trial i is in shard i mod 60 + 1)
# run by the old build in a checkout of the old commit and by the new build here, then every
# column but timings and the commit compared (scripts/compare-trials.py).
#   scripts/adoption-check.sh OLD_BIN OLD_CHECKOUT NEW_BIN OUT [JOBS]
# OLD_CHECKOUT: a checkout (git worktree add DIR COMMIT) of the commit OLD_BIN was built from,
# so the old build reads its own weights, objects and MJCF. Writes OUT/{old,new}/SUITE/ and
# OUT/adoption-check.txt.
set -euo pipefail
old_bin=$1 old_dir=$2 new_bin=$3 out=$4 jobs=${5:-1}
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
for suite in paper-sim ablation; do
  file="$root/benchmarks/suites/$suite.toml"
  (cd "$old_dir" && "$old_bin" suite "$file" --shard 1/60 --out "$out/old/$suite" --jobs "$jobs")
  (cd "$root" && "$new_bin" suite "$file" --shard 1/60 --out "$out/new/$suite" --jobs "$jobs")
done
{
  for suite in paper-sim ablation; do
    echo "$suite: $(python3 "$root/scripts/compare-trials.py" "$out/new/$suite/runs" "$out/old/$suite/runs" | tail -1)"
  done
} | tee "$out/adoption-check.txt"
python3 "$root/scripts/compare-trials.py" "$out/new/paper-sim/runs" "$out/old/paper-sim/runs" >/dev/null
python3 "$root/scripts/compare-trials.py" "$out/new/ablation/runs" "$out/old/ablation/runs" >/dev/null
