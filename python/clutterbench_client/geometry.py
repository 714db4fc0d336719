"""Rotations, the TCP frame and back-projection.

The TCP frame (what a candidate's pose is): its origin is 0.1034 m along the hand's z
axis from the ``panda_hand`` body; +z is the approach direction (from the hand towards the
object), +y the axis the fingers close along, x = y x z (right-handed).
"""
from __future__ import annotations

from typing import Optional

import numpy as np

__all__ = ["quat_wxyz_to_matrix", "matrix_to_quat_wxyz", "tcp_pose", "backproject", "TCP_OFFSET"]

#: Distance of the TCP from the ``panda_hand`` body along the hand's z axis, metres.
TCP_OFFSET = 0.1034


def quat_wxyz_to_matrix(q) -> np.ndarray:
    """The 3x3 rotation matrix of quaternion ``q = [w, x, y, z]`` (normalised first)."""
    q = np.asarray(q, dtype=np.float64).reshape(4)
    n = np.linalg.norm(q)
    if not np.isfinite(n) or n == 0.0:
        raise ValueError(f"quaternion {q.tolist()} has no direction")
    w, x, y, z = q / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def matrix_to_quat_wxyz(R) -> np.ndarray:
    """The unit quaternion ``[w, x, y, z]`` (with ``w >= 0``) of rotation matrix ``R``
    (3x3, or the rotation block of a 4x4 pose). Shepperd's method: it divides by the
    largest of the four candidate components, so it is accurate for every rotation,
    180 degree turns included."""
    R = np.asarray(R, dtype=np.float64)
    if R.shape == (4, 4):
        R = R[:3, :3]
    if R.shape != (3, 3):
        raise ValueError(f"expected a 3x3 rotation matrix, got shape {R.shape}")
    m00, m01, m02 = R[0]
    m10, m11, m12 = R[1]
    m20, m21, m22 = R[2]
    trace = m00 + m11 + m22
    if trace >= max(m00, m11, m22):
        s = 2.0 * np.sqrt(max(1.0 + trace, 0.0))
        q = [0.25 * s, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s]
    elif m00 >= m11 and m00 >= m22:
        s = 2.0 * np.sqrt(max(1.0 + m00 - m11 - m22, 0.0))
        q = [(m21 - m12) / s, 0.25 * s, (m01 + m10) / s, (m02 + m20) / s]
    elif m11 >= m22:
        s = 2.0 * np.sqrt(max(1.0 - m00 + m11 - m22, 0.0))
        q = [(m02 - m20) / s, (m01 + m10) / s, 0.25 * s, (m12 + m21) / s]
    else:
        s = 2.0 * np.sqrt(max(1.0 - m00 - m11 + m22, 0.0))
        q = [(m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, 0.25 * s]
    q = np.array(q, dtype=np.float64)
    q /= np.linalg.norm(q)
    if q[0] < 0.0:
        q = -q
    return q


def tcp_pose(position, approach, closing) -> np.ndarray:
    """The 4x4 ``world_from_tcp`` pose of a grasp at ``position`` (the TCP, world frame):
    +z = ``approach`` normalised (from the hand towards the object), +y = ``closing`` made
    orthogonal to z and normalised (the fingers' closing axis), x = y x z. Raises
    ``ValueError`` when ``approach`` is zero or ``closing`` is (nearly) parallel to it."""
    z = np.asarray(approach, dtype=np.float64).reshape(3)
    nz = np.linalg.norm(z)
    if not np.isfinite(nz) or nz < 1e-12:
        raise ValueError(f"approach {z.tolist()} has no direction")
    z = z / nz
    c = np.asarray(closing, dtype=np.float64).reshape(3)
    y = c - np.dot(c, z) * z
    ny = np.linalg.norm(y)
    if not np.isfinite(ny) or ny < 1e-9 * max(np.linalg.norm(c), 1e-300):
        raise ValueError(f"closing axis {c.tolist()} is parallel to the approach {z.tolist()}")
    y = y / ny
    x = np.cross(y, z)
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2] = x, y, z
    T[:3, 3] = np.asarray(position, dtype=np.float64).reshape(3)
    return T


def backproject(depth, intrinsics, world_from_camera, mask: Optional[np.ndarray] = None, pixel_offset: float = 0.5) -> np.ndarray:
    """World-frame points (``N x 3`` float64, row-major pixel order) of the pixels with
    depth > 0 (and, given a boolean ``mask`` of the image's shape, with ``mask`` true; e.g.
    ``mask=obs.instance_mask == 2``).

    Pinhole model in the OpenCV camera frame (x right, y down, z along the optical axis),
    with ``u`` the column and ``v`` the row: ``x = (u + pixel_offset - cx) / fx * z``,
    ``y = (v + pixel_offset - cy) / fy * z``. The default ``pixel_offset=0.5`` casts
    through the pixel's centre, as the harness does when it makes the ``cloud_<id>``
    arrays (``Intrinsics::ray`` in crates/geometry/src/observation.rs), so the points match those clouds
    (to rounding); ``pixel_offset=0.0`` gives the textbook ``(u - cx) * z / fx``."""
    d = np.asarray(depth)
    if d.ndim != 2:
        raise ValueError(f"depth must be H x W, got shape {d.shape}")
    h, w = d.shape
    if (int(intrinsics.height), int(intrinsics.width)) != (h, w):
        raise ValueError(f"depth is {h}x{w} but the intrinsics say {intrinsics.height}x{intrinsics.width}")
    valid = d > 0
    if mask is not None:
        m = np.asarray(mask, dtype=bool)
        if m.shape != d.shape:
            raise ValueError(f"mask shape {m.shape} is not the depth's {d.shape}")
        valid &= m
    v, u = np.nonzero(valid)
    z = d[v, u].astype(np.float64)
    x = (u + pixel_offset - float(intrinsics.cx)) / float(intrinsics.fx) * z
    y = (v + pixel_offset - float(intrinsics.cy)) / float(intrinsics.fy) * z
    cam = np.stack([x, y, z], axis=1)
    T = np.asarray(world_from_camera, dtype=np.float64)
    return cam @ T[:3, :3].T + T[:3, 3]
