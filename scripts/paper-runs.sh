#!/usr/bin/env bash
# The 101-trial runs of the planners issue (results/runs/<planner>/<scenario>/, seed 1):
# random, oracle, gsp, 6gn, gsp-as and g2n2 on the six scenarios, and on block-dense the four
# ablations and 6gn without refinement (6gn-norefine), with the committed weights. Every run
# resumes where it stopped. PLANNERS and SCENARIOS (space separated) narrow it; JOBS (default:
# all cores) sets the workers.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN="${BIN:-target/release/clutterbench}"
JOBS="${JOBS:-$(nproc)}"
ALL_SCENARIOS="block-dense block-normal block-medium novel-single novel-medium novel-dense"
SCENARIOS="${SCENARIOS:-$ALL_SCENARIOS}"
PLANNERS="${PLANNERS:-g2n2 gsp gsp-as g2n2-nosc g2n2-nomsg g2n2-fcn g2n2-gcn random oracle 6gn 6gn-norefine}"
for s in $SCENARIOS; do
  for p in $PLANNERS; do
    # The ablations are compared on block-dense only, as in the paper.
    case "$p" in g2n2-* | 6gn-norefine) [ "$s" = block-dense ] || continue ;; esac
    # 6gn refines the trial's 10 best samples (README: 6gn's deviations); 6gn-norefine none.
    spec="$p" label=(); [ "$p" = 6gn ] && spec="6gn:refine=10"
    [ "$p" = 6gn-norefine ] && spec="6gn:refine=0" label=(--label 6gn-norefine)
    "$BIN" run --planner "$spec" "${label[@]}" --scenario "$s" --trials 101 --seed 1 --jobs "$JOBS" --out "results/runs/$p/$s"
  done
done
"$BIN" table --runs results/runs --out results/tables --name paper-runs --order random,oracle,gsp,6gn,6gn-norefine,gsp-as,g2n2,g2n2-nosc,g2n2-nomsg,g2n2-fcn,g2n2-gcn
