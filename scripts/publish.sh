#!/usr/bin/env bash
# `make publish`: copy finished suites from out/<suite>/ to results/<suite>/, the only way the
# committed suite results change. Refuses a suite that is unfinished (no table.md: the suite
# writes its tables after its last trial), or whose runs were made by uncommitted code, by a
# commit whose code differs from HEAD's, or with weights that are not committed
# (scripts/publish-check.py). Keeps two trial pictures a cell (the full galleries:
# `make galleries`). Commit results/<suite>/ afterwards.
#   SUITES (default "paper-sim ablation"), OUT (default out).
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=target/release/clutterbench
SUITES="${SUITES:-paper-sim ablation}"
OUT="${OUT:-out}"
for s in $SUITES; do
  src="$OUT/$s"
  [ -f "$src/table.md" ] || { echo "$src: not a finished suite (no table.md); run SUITES=$s make bench first" >&2; exit 1; }
  python3 scripts/publish-check.py "$src/runs" || exit 1
  order=$(python3 -c 'import sys, tomllib; s = tomllib.load(open(sys.argv[1], "rb")); print(",".join(p.get("label", p["spec"].split(":")[0]) for p in s["planners"]))' "$src/suite.toml")
  # The earlier publication steps aside (restored if anything below fails), so the page is
  # built in the published folder itself and names its run folders as they will stay.
  dst="results/$s" old="results/$s.old"
  rm -rf "$old"
  [ ! -d "$dst" ] || mv "$dst" "$old"
  # Two trial pictures a cell, not the suite's full galleries: the page is rebuilt with
  # --per-cell 2 so it shows only what is committed (`make galleries` rebuilds the full ones
  # into out/galleries/ from the recorded seeds).
  if ! { cp -r "$src" "$dst" && rm -rf "$dst/cells" &&
         "$BIN" report --runs "$dst/runs" --out "$dst" --per-cell 2 --order "$order" --jobs "$(nproc)" --title "clutterbench suite $s"; }; then
    rm -rf "$dst"
    [ ! -d "$old" ] || mv "$old" "$dst"
    echo "publish: copying or reporting $src failed; $dst is as it was" >&2
    exit 1
  fi
  rm -rf "$old"
  echo "published $src -> results/$s (git add results/$s && git commit; full galleries: make galleries)"
done
