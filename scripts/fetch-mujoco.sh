#!/usr/bin/env bash
# Fetches MuJoCo 3.17.0's shared library and headers from the pinned PyPI wheel into
# third_party/mujoco (ignored by git). Idempotent: does nothing once the library is there.
# Needs pip and unzip; the wheel's sha256 is verified before anything is unpacked.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
dest="$root/third_party/mujoco"
version=3.17.0
wheel="mujoco-${version}-cp311-cp311-manylinux_2_27_x86_64.manylinux_2_28_x86_64.whl"
sha256=d66928d86a2d1b601bbaa4dc11db50214d17d5301bb8afd84721313b67ff0874

if [ -f "$dest/lib/libmujoco.so.$version" ] && [ -L "$dest/lib/libmujoco.so" ]; then
  exit 0
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
echo "fetch-mujoco: downloading $wheel from PyPI" >&2
python3 -m pip download --quiet --no-deps --only-binary=:all: \
  --python-version 3.11 --platform manylinux_2_28_x86_64 \
  "mujoco==$version" -d "$tmp"
[ -f "$tmp/$wheel" ] || { echo "fetch-mujoco: expected $wheel, got: $(ls "$tmp")" >&2; exit 1; }
echo "$sha256  $tmp/$wheel" | sha256sum -c --quiet - \
  || { echo "fetch-mujoco: sha256 mismatch for $wheel" >&2; exit 1; }
mkdir -p "$tmp/x"
python3 - "$tmp/$wheel" "$tmp/x" <<'PY'
import sys, zipfile
with zipfile.ZipFile(sys.argv[1]) as z:
    for n in z.namelist():
        if n.startswith("mujoco/include/") or n == "mujoco/libmujoco.so.3.17.0":
            z.extract(n, sys.argv[2])
PY
rm -rf "$dest"
mkdir -p "$dest/lib"
mv "$tmp/x/mujoco/libmujoco.so.$version" "$dest/lib/"
mv "$tmp/x/mujoco/include" "$dest/include"
ln -s "libmujoco.so.$version" "$dest/lib/libmujoco.so"
ln -s "libmujoco.so.$version" "$dest/lib/libmujoco.so.3"
echo "fetch-mujoco: MuJoCo $version in $dest" >&2
