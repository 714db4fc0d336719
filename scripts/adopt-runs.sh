#!/usr/bin/env bash
# Seeds out/<suite>/ with the 101-trial runs of results/runs/ that the suite names, then runs
# the suite with --force-resume: every trial already there is kept (each run.json records
# the adopting commit, the commit it adopted from and how many trials it kept under
# adopted_by, and the differences under forced_resumes; each trials.csv row names the commit
# that computed it), any missing trial is computed, and the suite writes its tables and report.
# trials.csv files with fewer columns than this build writes are refused (rows would not line
# up): only runs made since the latest column can be adopted.
# Then it re-runs a sample of the suite's trials (shard 1/SAMPLE: trials 0, SAMPLE, ...) with
# this checkout's code into out/<suite>-check/ and compares every column but the timings with
# the adopted trials (scripts/compare-trials.py); it fails if any outcome or pose differs.
#   scripts/adopt-runs.sh SUITE [SAMPLE (default 60)]; then `SUITES=SUITE make publish`.
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=target/release/clutterbench
suite="${1:?usage: scripts/adopt-runs.sh SUITE [SAMPLE]}"
sample="${2:-60}"
JOBS="${JOBS:-$(nproc)}"
file="benchmarks/suites/$suite.toml"
[ -f "$file" ] || { echo "no suite file $file" >&2; exit 2; }
# (label, scenario) cells of the suite: labels default to the spec's planner name.
cells=$(python3 - "$file" <<'PY'
import sys, tomllib
s = tomllib.load(open(sys.argv[1], "rb"))
for p in s["planners"]:
    label = p.get("label", p["spec"].split(":")[0])
    for sc in s["scenarios"]:
        print(label, sc)
PY
)
while read -r label scen; do
  src="results/runs/$label/$scen" dst="out/$suite/runs/$label/$scen"
  if [ -f "$dst/trials.csv" ]; then continue; fi
  if [ -f "$src/trials.csv" ]; then
    mkdir -p "$(dirname "$dst")" && cp -r "$src" "$dst"
    echo "adopted $src ($(( $(wc -l < "$src/trials.csv") - 1 )) trials)"
  fi
done <<< "$cells"
start=$(date +%s)
"$BIN" suite "$file" --out "out/$suite" --jobs "$JOBS" --force-resume
echo "== suite $suite: $(( $(date +%s) - start )) s wall (adopted trials kept)"
rm -rf "out/$suite-check"
"$BIN" suite "$file" --out "out/$suite-check" --jobs "$JOBS" --shard "1/$sample"
python3 scripts/compare-trials.py "out/$suite-check/runs" "out/$suite/runs" | tee "out/$suite/adoption-check.txt"
