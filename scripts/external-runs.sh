#!/usr/bin/env bash
# The external-planner protocol's published rows: the Python centroid heuristic
# (examples/python/centroid_planner.py) on block-normal and novel-single, 101 paired trials,
# seed 1, with the execution of results/reflex (collision reflex, locking spindle), into
# results/external/runs/centroid/<scenario>/, then its table. Resumes; JOBS sets the workers.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN="${BIN:-target/release/clutterbench}"
JOBS="${JOBS:-$(nproc)}"
scripts/python-env.sh > /dev/null   # the venv target/pyenv (its path as run.json records it)
PY=target/pyenv/bin/python
for s in block-normal novel-single; do
  "$BIN" run --planner "external:cmd=$PY examples/python/centroid_planner.py,name=centroid" --scenario "$s" --trials 101 --seed 1 --jobs "$JOBS" --out "results/external/runs/centroid/$s"
done
"$BIN" table --runs results/external/runs --out results/external --name centroid
