#!/usr/bin/env bash
# A Python environment for external planners (docs/planner-protocol.md): a venv at
# target/pyenv with numpy and ./python (clutterbench_client) installed. Prints the venv's
# python on stdout as its last line, e.g.
#   PY=$(./scripts/python-env.sh | tail -n1)
#   clutterbench ... --planner "external:cmd=$PY examples/python/centroid_planner.py"
# Idempotent: quick when the venv already imports numpy and the current clutterbench_client
# (the package is reinstalled when the sources in python/ change). Needs PyPI the first time.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
VENV="$ROOT/target/pyenv"
PY="$VENV/bin/python"
STAMP="$VENV/.clutterbench_client.sha256"

sources_hash() {
  # pyproject + every module of the package, in a stable order.
  find python/pyproject.toml python/clutterbench_client -name '*.py' -o -name 'pyproject.toml' | LC_ALL=C sort | xargs sha256sum | sha256sum | cut -d' ' -f1
}

venv_works() { [ -x "$PY" ] && "$PY" -c 'import sys' >/dev/null 2>&1; }
has_numpy() { "$PY" -c 'import numpy' >/dev/null 2>&1; }
has_build_tools() { "$PY" -c 'import setuptools, wheel' >/dev/null 2>&1; }
has_client() {
  [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$(sources_hash)" ] &&
    (cd / && "$PY" -c 'import clutterbench_client') >/dev/null 2>&1
}

if venv_works && has_numpy && has_client; then
  echo "$PY"
  exit 0
fi

if ! venv_works; then
  rm -rf "$VENV"
  mkdir -p "$ROOT/target"
  if ! python3 -c 'import ensurepip' >/dev/null 2>&1 || ! python3 -m venv "$VENV" >&2; then
    rm -rf "$VENV"
    echo "error: 'python3 -m venv' cannot make a venv with pip (ensurepip is missing)." >&2
    echo "On Debian/Ubuntu install the python3-venv package (e.g. apt-get install python3-venv" >&2
    echo "or python3.X-venv for your python3 version), then run $0 again." >&2
    exit 1
  fi
fi

if ! has_numpy || ! has_build_tools; then
  # setuptools and wheel too, so that reinstalling ./python later needs no network.
  echo "installing numpy, setuptools and wheel into $VENV" >&2
  "$PY" -m pip install --quiet --disable-pip-version-check numpy 'setuptools>=61' wheel >&2
fi
echo "installing ./python (clutterbench_client) into $VENV" >&2
"$PY" -m pip install --quiet --disable-pip-version-check --no-build-isolation --force-reinstall --no-deps ./python >&2
sources_hash >"$STAMP"
(cd / && "$PY" -c 'import numpy, clutterbench_client') >&2 || { echo "error: the venv at $VENV cannot import numpy and clutterbench_client" >&2; exit 1; }
echo "$PY"
