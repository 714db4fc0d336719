"""The planner's side of a session: handshake, then one reply per ``plan`` message."""
from __future__ import annotations

import contextlib
import os
import sys
import traceback
from typing import Any, BinaryIO, Callable, Iterable, Iterator, Mapping, Optional, Tuple

from .framing import EndOfStream, ProtocolError, _write_all, encode_message, read_message, write_message
from .messages import Candidate, Observation

__all__ = ["serve", "PROTOCOL"]

#: The protocol version this package speaks.
PROTOCOL = 1


def _log(name: str, text: str) -> None:
    print(f"[{name}] {text}", file=sys.stderr, flush=True)


@contextlib.contextmanager
def _default_streams() -> Iterator[Tuple[BinaryIO, BinaryIO]]:
    """The process's stdin and a private copy of its stdout for the protocol, with file
    descriptor 1 (and so ``print`` and native libraries' output) sent to stderr meanwhile,
    so that nothing but protocol messages reaches the harness."""
    stdin = sys.stdin.buffer
    try:
        fd = sys.stdout.fileno()
        err_fd = sys.stderr.fileno()
    except (AttributeError, OSError, ValueError):
        # No real descriptors (stdout replaced): keep Python-level prints off the protocol.
        out, saved = sys.stdout.buffer, sys.stdout
        sys.stdout = sys.stderr
        try:
            yield stdin, out
        finally:
            sys.stdout = saved
        return
    sys.stdout.flush()
    proto_fd = os.dup(fd)
    os.dup2(err_fd, fd)
    out = os.fdopen(proto_fd, "wb")
    try:
        yield stdin, out
    finally:
        try:
            sys.stdout.flush()
            out.flush()
        finally:
            os.dup2(proto_fd, fd)
            out.close()


def serve(
    plan_fn: Callable[[Observation], Iterable[Candidate]],
    name: str,
    version: str = "0",
    settings: Any = None,
    stdin: Optional[BinaryIO] = None,
    stdout: Optional[BinaryIO] = None,
) -> None:
    """Serves one harness session: reads the harness's hello from ``stdin``, replies hello
    (protocol 1, ``name``, ``version``, ``settings``, ``{}`` when None), then answers each
    ``plan`` message with the candidates ``plan_fn(observation)`` returns (a list of
    :class:`Candidate`, best first; dicts in the reply format are sent as they are) or, when
    it raises, an ``error`` message ``"<ExceptionType>: <message>"``, and goes on. Returns on
    ``bye`` or at the end of the input, and after replying an error to a hello of another
    protocol or to input it cannot read.

    ``stdin``/``stdout`` default to the process's (binary) streams; then, while serving, file
    descriptor 1 points at stderr so that stray prints cannot corrupt the protocol. Logs go to
    stderr. ``SystemExit`` and ``KeyboardInterrupt`` from ``plan_fn`` are not caught."""
    if stdin is None or stdout is None:
        with _default_streams() as (din, dout):
            return serve(plan_fn, name, version, settings, stdin or din, stdout or dout)
    name = str(name)

    def send(header: Mapping[str, Any]) -> None:
        write_message(stdout, header)

    def send_error(message: str) -> None:
        send({"type": "error", "message": message})

    try:
        hello, _ = read_message(stdin)
    except EndOfStream:
        _log(name, "input ended before the harness's hello")
        return
    except ProtocolError as e:
        _log(name, f"bad hello: {e}")
        send_error(f"bad hello: {e}")
        return
    if hello.get("type") != "hello":
        _log(name, f"expected a hello, got type {hello.get('type')!r}")
        send_error(f"expected a hello message, got type {hello.get('type')!r}")
        return
    if hello.get("protocol") != PROTOCOL:
        _log(name, f"harness speaks protocol {hello.get('protocol')!r}, this client {PROTOCOL}")
        send_error(f"unsupported protocol {hello.get('protocol')!r}: {name} speaks protocol {PROTOCOL}")
        return
    send({"type": "hello", "protocol": PROTOCOL, "name": name, "version": str(version), "settings": {} if settings is None else settings})
    _log(name, f"serving harness {hello.get('harness')!r} {hello.get('version')!r}, worker {hello.get('worker')!r}")

    while True:
        try:
            header, arrays = read_message(stdin)
        except EndOfStream:
            return
        except ProtocolError as e:
            _log(name, f"unreadable input, stopping: {e}")
            send_error(f"ProtocolError: {e}")
            return
        kind = header.get("type")
        if kind == "bye":
            return
        if kind != "plan":
            _log(name, f"ignoring a message of type {kind!r}")
            send_error(f"unexpected message type {kind!r}")
            continue
        try:
            obs = Observation.from_message(header, arrays)
            result = plan_fn(obs)
            if result is None:
                raise TypeError("the plan function returned None, not a list of candidates")
            cands = [_candidate_json(c) for c in result]
            reply = encode_message({"type": "candidates", "candidates": cands})
        except Exception as e:
            _log(name, f"trial {header.get('trial')!r}: the plan failed:\n{traceback.format_exc().rstrip()}")
            send_error(f"{type(e).__name__}: {e}")
            continue
        _write_all(stdout, reply)


def _candidate_json(c: Any) -> Any:
    if isinstance(c, Candidate):
        return c.to_json()
    if isinstance(c, Mapping):
        return dict(c)
    raise TypeError(f"expected a Candidate, got {type(c).__name__}")

