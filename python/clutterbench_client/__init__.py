"""The planner's side of clutterbench's external-planner protocol, version 1
(docs/planner-protocol.md in the clutterbench repository).

A planner is a function from an :class:`Observation` to a list of :class:`Candidate`
(best first); :func:`serve` runs it as ``--planner external:cmd=...``::

    from clutterbench_client import Candidate, serve, tcp_pose

    def plan(obs):
        ...
        return [Candidate.from_pose(tcp_pose(p, approach, closing), width, instance)]

    serve(plan, name="my-planner", version="1")
"""
from .framing import EndOfStream, ProtocolError, encode_message, read_message, to_jsonable, write_message
from .geometry import TCP_OFFSET, backproject, matrix_to_quat_wxyz, quat_wxyz_to_matrix, tcp_pose
from .messages import Candidate, Intrinsics, Observation, load_observation
from .server import PROTOCOL, serve

__version__ = "0.1.0"

__all__ = [
    "PROTOCOL",
    "TCP_OFFSET",
    "Candidate",
    "EndOfStream",
    "Intrinsics",
    "Observation",
    "ProtocolError",
    "backproject",
    "encode_message",
    "load_observation",
    "matrix_to_quat_wxyz",
    "quat_wxyz_to_matrix",
    "read_message",
    "serve",
    "tcp_pose",
    "to_jsonable",
    "write_message",
]
