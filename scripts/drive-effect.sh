#!/usr/bin/env bash
# results/reflex/drive-effect.md: the reflex cells of the final finger drive (results/reflex/runs)
# against the same cells made with the two earlier drives, both committed: 5821dfb (no squeeze
# lock: fingers held only by the speed band while squeezing) and 5afcaba (the squeeze lock
# before its release fix of bf6faa6). Same trial seeds; scripts/reflex-compare.py per pair.
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
out=results/reflex/drive-effect.md
{
  echo "# The finger drive's last two changes, cell by cell"
  echo
  echo "Made by \`scripts/drive-effect.sh\`. \"After\" is always \`results/reflex/runs\` (build of bf6faa6: the squeeze lock, released only from its second locked step on). Cells the earlier build did not run are left out."
  for c in 5821dfb 5afcaba; do
    mkdir -p "$tmp/$c"
    git archive "$c" results/reflex/runs | tar -x -C "$tmp/$c"
    echo
    case $c in
      5821dfb) echo "## Before: 5821dfb (build of 47e6985, no squeeze lock)";;
      5afcaba) echo "## Before: 5afcaba (build of cf33839, squeeze lock released on its first step's force)";;
    esac
    echo
    python3 scripts/reflex-compare.py "$tmp/$c/results/reflex/runs" results/reflex/runs | sed -n '/^| planner | scenario | trials/,/^$/p'
  done
} > "$out"
echo "wrote $out"
