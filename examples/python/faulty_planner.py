#!/usr/bin/env python3
"""A planner that misbehaves on purpose, for the harness's fault tests. MODE:
  crash-second      serves the centroid heuristic, but exits with code 3 on the second plan
                    message this process receives (the harness restarts it after a fault)
  hang              never replies to a plan
  garbage           replies `this is not json` to every plan
  nan               replies one candidate whose position has a NaN
  bad-quaternion    replies one candidate with quaternion [2, 0, 0, 0]
  unknown-instance  replies one candidate aimed at instance 999
  bad-hello         answers the hello with protocol 99
"""
import os
import sys
import time

try:
    import clutterbench_client as cc
except ImportError:  # run from a checkout without `pip install ./python`
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, os.pardir, "python"))
    import clutterbench_client as cc

from centroid_planner import plan as centroid  # this script's folder is on sys.path

MODES = ("crash-second", "hang", "garbage", "nan", "bad-quaternion", "unknown-instance", "bad-hello")


def one(obs, position=None, quaternion=(1.0, 0.0, 0.0, 0.0), instance=None):
    """One otherwise plausible top-down-ish candidate with the given faults."""
    inst = obs.target_instances[0] if instance is None else instance
    pos = [0.0, 0.0, obs.table_height + 0.05] if position is None else position
    return [cc.Candidate(pos, list(quaternion), 0.04, inst, 1.0, "faulty")]


def raw_loop(mode):
    """The modes that break the framing itself, on the package's reader and writer."""
    out, inp = sys.stdout.buffer, sys.stdin.buffer
    cc.read_message(inp)  # the harness's hello
    if mode == "bad-hello":
        cc.write_message(out, {"type": "hello", "protocol": 99, "name": "faulty", "version": "1", "settings": {}})
    else:
        cc.write_message(out, {"type": "hello", "protocol": 1, "name": "faulty", "version": "1", "settings": {"mode": mode}})
    while True:
        try:
            header, _ = cc.read_message(inp)
        except cc.EndOfStream:
            return
        if header.get("type") == "bye":
            return
        if mode == "garbage" and header.get("type") == "plan":
            out.write(b"this is not json\n")
            out.flush()


def main():
    if len(sys.argv) != 2 or sys.argv[1] not in MODES:
        print(f"usage: faulty_planner.py MODE, MODE one of {', '.join(MODES)}", file=sys.stderr)
        sys.exit(2)
    mode = sys.argv[1]
    if mode in ("garbage", "bad-hello"):
        return raw_loop(mode)
    plans = [0]

    def plan(obs):
        plans[0] += 1
        if mode == "crash-second":
            if plans[0] == 2:
                print("faulty_planner: crash-second: exiting with code 3", file=sys.stderr, flush=True)
                sys.exit(3)
            return centroid(obs)
        if mode == "hang":
            while True:
                time.sleep(3600)
        if mode == "nan":
            return one(obs, position=[float("nan"), 0.0, 0.1])
        if mode == "bad-quaternion":
            return one(obs, quaternion=(2.0, 0.0, 0.0, 0.0))
        return one(obs, instance=999)  # unknown-instance

    cc.serve(plan, name="faulty", version="1", settings={"mode": mode})


if __name__ == "__main__":
    main()
