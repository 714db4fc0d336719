#!/usr/bin/env python3
"""A heuristic external planner: top-down grasps at each seen target's centroid.

For every target instance with a cloud (largest cloud first): the TCP above the cloud's
centroid (x, y), at the top of the cloud minus 2 cm but no lower than 1.5 cm above the table,
approaching straight down (world -z), closing across the cloud's narrowest horizontal extent
(the minor axis of a PCA of its x, y points), then the same grasp with the closing axis
turned by 30, 60 and 90 degrees about the vertical. Width: the points' extent along the
closing axis + 1 cm, clipped to [0.01, 0.08]. Score 1 / (rank + 1) over the whole list.

    clutterbench ... --planner 'external:cmd=python3 examples/python/centroid_planner.py,name=centroid'
"""
import math
import os
import sys

try:
    import clutterbench_client as cc
except ImportError:  # run from a checkout without `pip install ./python`
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, os.pardir, "python"))
    import clutterbench_client as cc

import numpy as np

ANGLES_DEG = (0.0, 30.0, 60.0, 90.0)  # closing axis turned from the minor axis, best first
BELOW_TOP = 0.02  # TCP this far below the cloud's top ...
ABOVE_TABLE = 0.015  # ... but at least this far above the table
MARGIN = 0.01  # added to the extent along the closing axis
MIN_WIDTH, MAX_WIDTH = 0.01, 0.08
SETTINGS = {"angles_deg": list(ANGLES_DEG), "below_top": BELOW_TOP, "above_table": ABOVE_TABLE, "margin": MARGIN, "width": [MIN_WIDTH, MAX_WIDTH]}


def minor_axis_angle(xy: np.ndarray) -> float:
    """Angle (radians, in [-pi/2, pi/2)) of the direction of least spread of the points."""
    d = xy - xy.mean(axis=0)
    _, vecs = np.linalg.eigh(d.T @ d)  # eigenvalues ascending
    a = vecs[:, 0]
    return wrap_half_turn(math.atan2(a[1], a[0]))


def wrap_half_turn(theta: float) -> float:
    """``theta`` modulo pi, in [-pi/2, pi/2) (a closing axis and its reverse are one grasp)."""
    return (theta + math.pi / 2) % math.pi - math.pi / 2


def plan(obs: cc.Observation):
    targets = sorted(obs.visible_targets(), key=lambda i: (-len(obs.clouds[i]), i))
    per_target = min(len(ANGLES_DEG), max(1, obs.budget))
    out = []
    for inst in targets:
        pts = obs.clouds[inst]
        xy = pts[:, :2]
        cx, cy = xy.mean(axis=0)
        z = max(float(pts[:, 2].max()) - BELOW_TOP, obs.table_height + ABOVE_TABLE)
        base = minor_axis_angle(xy)
        for deg in ANGLES_DEG[:per_target]:
            theta = wrap_half_turn(base + math.radians(deg))
            closing = np.array([math.cos(theta), math.sin(theta), 0.0])
            along = xy @ closing[:2]
            width = float(np.clip(along.max() - along.min() + MARGIN, MIN_WIDTH, MAX_WIDTH))
            pose = cc.tcp_pose([cx, cy, z], [0.0, 0.0, -1.0], closing)
            out.append(cc.Candidate.from_pose(pose, width, inst, score=1.0 / (len(out) + 1), sampler="centroid"))
    return out


if __name__ == "__main__":
    cc.serve(plan, name="centroid", version="1", settings=SETTINGS)
