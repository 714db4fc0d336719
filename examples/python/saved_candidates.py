#!/usr/bin/env python3
"""Replays saved candidates: for trial I, replies the candidates a built-in planner saved in
DIR/trial_IIII.csv (``--save-candidates``), in rank order, every number parsed from the CSV
text so that it round-trips bit for bit. A trial without a file is an error reply.

    python3 examples/python/saved_candidates.py OUT/candidates
"""
import csv
import os
import sys

try:
    import clutterbench_client as cc
except ImportError:  # run from a checkout without `pip install ./python`
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, os.pardir, "python"))
    import clutterbench_client as cc


def load(directory: str, trial: int):
    path = os.path.join(directory, f"trial_{trial:04d}.csv")
    with open(path, newline="") as f:  # a missing file raises: an error reply
        rows = list(csv.DictReader(f))
    rows.sort(key=lambda r: int(r["rank"]))
    return [
        cc.Candidate(
            position=[float(r["x"]), float(r["y"]), float(r["z"])],
            quaternion_wxyz=[float(r["qw"]), float(r["qx"]), float(r["qy"]), float(r["qz"])],
            width=float(r["width"]),
            instance=int(r["instance"]),
            score=float(r["score"]),
            sampler=r["sampler"] or None,
        )
        for r in rows
    ]


def main() -> None:
    if len(sys.argv) != 2:
        print("usage: saved_candidates.py DIR  (DIR holds trial_IIII.csv files)", file=sys.stderr)
        sys.exit(2)
    directory = sys.argv[1]
    cc.serve(lambda obs: load(directory, obs.trial), name="saved-candidates", version="1", settings={"dir": directory})


if __name__ == "__main__":
    main()
