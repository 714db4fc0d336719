#!/usr/bin/env python3
"""Per-tensor statistics of two safetensors files of one network, side by side: mean and RMS
of each, and the ratio of the RMS (B / A). Plain Python (no numpy), f32 tensors only.

    python3 scripts/compare-weights.py A.safetensors B.safetensors

Used on round-2 g2n2's checkpoint to compare its collapsed fifth epoch with the kept third
(weights/next/README.md)."""
import array
import json
import math
import struct
import sys


def load(path):
    data = open(path, "rb").read()
    n = struct.unpack("<Q", data[:8])[0]
    header = json.loads(data[8 : 8 + n])
    out = {}
    for name, meta in header.items():
        if name == "__metadata__":
            continue
        if meta["dtype"] != "F32":
            sys.exit(f"{path}: {name} is {meta['dtype']}, only F32 is read")
        start, end = meta["data_offsets"]
        values = array.array("f")
        values.frombytes(data[8 + n + start : 8 + n + end])
        out[name] = (meta["shape"], values)
    return out


def stats(values):
    k = max(len(values), 1)
    return sum(values) / k, math.sqrt(sum(x * x for x in values) / k)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: compare-weights.py A.safetensors B.safetensors")
    a, b = load(sys.argv[1]), load(sys.argv[2])
    if a.keys() != b.keys():
        sys.exit(f"the files hold different tensors: only in A {sorted(a.keys() - b.keys())}, only in B {sorted(b.keys() - a.keys())}")
    print("| tensor | shape | A mean | A rms | B mean | B rms | B/A rms |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for name in sorted(a):
        (ma, ra), (mb, rb) = stats(a[name][1]), stats(b[name][1])
        ratio = rb / ra if ra > 0 else float("nan")
        print(f"| {name} | {a[name][0]} | {ma:+.4f} | {ra:.4f} | {mb:+.4f} | {rb:.4f} | {ratio:.3f} |")


if __name__ == "__main__":
    main()
