"""Typed views of the protocol's messages: the observation a planner gets and the
candidates it returns."""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional

import numpy as np

from .framing import ProtocolError, read_message
from .geometry import matrix_to_quat_wxyz

__all__ = ["Intrinsics", "Observation", "Candidate", "load_observation"]


@dataclass
class Intrinsics:
    """Pinhole intrinsics in pixels (image x to the right, y downwards)."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float

    @classmethod
    def from_json(cls, d: Mapping[str, Any]) -> "Intrinsics":
        try:
            return cls(int(d["width"]), int(d["height"]), float(d["fx"]), float(d["fy"]), float(d["cx"]), float(d["cy"]))
        except (KeyError, TypeError, ValueError) as e:
            raise ProtocolError(f"bad intrinsics {d!r}: {type(e).__name__}: {e}") from None

    def to_json(self) -> Dict[str, Any]:
        return {"width": self.width, "height": self.height, "fx": self.fx, "fy": self.fy, "cx": self.cx, "cy": self.cy}


@dataclass
class Observation:
    """One trial's observation: what the built-in planners see (a ``plan`` message)."""

    protocol: int
    scenario: str
    trial: int
    seed: int
    budget: int
    table_height: float
    intrinsics: Intrinsics
    #: Camera pose (OpenCV frame: x right, y down, z forward) in the world, 4x4 float64.
    world_from_camera: np.ndarray
    #: Every instance of the target kind, visible or not; a candidate must aim at one.
    target_instances: List[int]
    #: The instances seen, one cloud each, sorted by id.
    cloud_instances: List[int]
    #: Depth along the optical axis, metres, float32 [H, W]; 0 = no return.
    depth: np.ndarray
    #: Colour image, uint8 [H, W, 3].
    rgb: np.ndarray
    #: Instance id per pixel, int32 [H, W]; -1 = no object.
    instance_mask: np.ndarray
    #: World-frame points per seen instance, float64 [N, 3].
    clouds: Dict[int, np.ndarray]
    #: The message's JSON header as received (fields this version does not name included).
    header: Dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    @classmethod
    def from_message(cls, header: Mapping[str, Any], arrays: Mapping[str, np.ndarray]) -> "Observation":
        """From a ``plan`` message as :func:`read_message` returns it. Raises
        :class:`ProtocolError` on missing fields or arrays."""
        if header.get("type", "plan") != "plan":
            raise ProtocolError(f"expected a plan message, got type {header.get('type')!r}")
        try:
            intr = Intrinsics.from_json(header["intrinsics"])
            wfc = np.array(header["world_from_camera"], dtype=np.float64)
            targets = [int(i) for i in header["target_instances"]]
            seen = [int(i) for i in header["cloud_instances"]]
            fields = dict(
                protocol=int(header.get("protocol", 1)),
                scenario=str(header["scenario"]),
                trial=int(header["trial"]),
                seed=int(header["seed"]),
                budget=int(header["budget"]),
                table_height=float(header["table_height"]),
            )
        except (KeyError, TypeError, ValueError) as e:
            raise ProtocolError(f"bad plan message: {type(e).__name__}: {e}") from None
        if wfc.shape != (4, 4):
            raise ProtocolError(f"world_from_camera has shape {wfc.shape}, expected (4, 4)")
        missing = [n for n in ["depth", "rgb", "instance_mask"] + [f"cloud_{i}" for i in seen] if n not in arrays]
        if missing:
            raise ProtocolError(f"plan message lacks the arrays {missing}")
        clouds = {}
        for i in seen:
            c = np.asarray(arrays[f"cloud_{i}"], dtype=np.float64)
            if c.ndim != 2 or c.shape[1] != 3:
                raise ProtocolError(f"cloud_{i} has shape {c.shape}, expected (N, 3)")
            clouds[i] = c
        return cls(
            intrinsics=intr,
            world_from_camera=wfc,
            target_instances=targets,
            cloud_instances=seen,
            depth=arrays["depth"],
            rgb=arrays["rgb"],
            instance_mask=arrays["instance_mask"],
            clouds=clouds,
            header=dict(header),
            **fields,
        )

    def cloud(self, instance: int) -> Optional[np.ndarray]:
        """The cloud of ``instance``, or None when it is not seen."""
        return self.clouds.get(int(instance))

    def visible_targets(self) -> List[int]:
        """The target instances that have a (non-empty) cloud."""
        return [i for i in self.target_instances if i in self.clouds and len(self.clouds[i])]


@dataclass
class Candidate:
    """One grasp: the TCP pose in the world frame (see :mod:`clutterbench_client.geometry`
    for the TCP frame), the opening ``width`` in metres (0 to 0.08), the target
    ``instance`` it aims at, an optional ``score`` and ``sampler`` label."""

    position: Any
    quaternion_wxyz: Any
    width: float
    instance: int
    score: float = 0.0
    sampler: Optional[str] = None

    def to_json(self) -> Dict[str, Any]:
        """The candidate as a JSON-ready dict (Python floats and ints; values are sent as
        given, unchecked: the harness validates them)."""
        d: Dict[str, Any] = {
            "position": [float(v) for v in np.asarray(self.position, dtype=np.float64).reshape(-1)],
            "quaternion_wxyz": [float(v) for v in np.asarray(self.quaternion_wxyz, dtype=np.float64).reshape(-1)],
            "width": float(self.width),
            "instance": int(self.instance),
            "score": float(self.score),
        }
        if self.sampler is not None:
            d["sampler"] = str(self.sampler)
        return d

    @classmethod
    def from_pose(cls, world_from_tcp, width: float, instance: int, score: float = 0.0, sampler: Optional[str] = None) -> "Candidate":
        """From a 4x4 ``world_from_tcp`` pose (e.g. from :func:`tcp_pose`)."""
        T = np.asarray(world_from_tcp, dtype=np.float64)
        if T.shape != (4, 4):
            raise ValueError(f"world_from_tcp has shape {T.shape}, expected (4, 4)")
        return cls(
            position=[float(v) for v in T[:3, 3]],
            quaternion_wxyz=[float(v) for v in matrix_to_quat_wxyz(T[:3, :3])],
            width=float(width),
            instance=int(instance),
            score=float(score),
            sampler=sampler,
        )


def load_observation(path) -> Observation:
    """The observation that ``clutterbench observe --out DIR`` wrote: ``DIR/observation.msg``
    (a single ``plan`` message in the wire format). ``path`` may also name the file."""
    path = os.fspath(path)
    if os.path.isdir(path):
        path = os.path.join(path, "observation.msg")
    with open(path, "rb") as f:
        header, arrays = read_message(f)
    return Observation.from_message(header, arrays)
