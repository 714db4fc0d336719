"""Wire framing of the external-planner protocol (docs/planner-protocol.md).

A message is one line of UTF-8 JSON (an object) terminated by ``\\n``, followed by the
binary arrays its ``"arrays"`` field lists, in that order, each a complete ``.npy`` file
(format 1.0, little-endian, C order) exactly ``nbytes`` long.
"""
from __future__ import annotations

import io
import json
from typing import Any, BinaryIO, Dict, Iterable, List, Mapping, Tuple

import numpy as np
from numpy.lib import format as npy_format

__all__ = [
    "ProtocolError",
    "EndOfStream",
    "read_message",
    "write_message",
    "encode_message",
    "to_jsonable",
]


class ProtocolError(Exception):
    """A message that does not follow the protocol: truncated input, bad JSON, bad arrays."""


class EndOfStream(ProtocolError, EOFError):
    """The stream ended cleanly, at a message boundary (no byte of a next message read)."""


def to_jsonable(obj: Any) -> Any:
    """``obj`` with numpy scalars and arrays turned into Python ints, floats, bools and lists
    and tuples into lists, so that ``json.dumps`` writes every float as its shortest
    round-trip ``repr``. Mapping keys are kept (``json.dumps`` turns ints into strings)."""
    if isinstance(obj, (bool, int, str)) or obj is None:
        return obj
    if isinstance(obj, float):
        return float(obj)  # np.float64 is a float subclass: make it a plain float
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, Mapping):
        return {k: to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(v) for v in obj]
    return obj  # json.dumps reports what it cannot write


def _npy_bytes(array: np.ndarray) -> Tuple[bytes, str, List[int]]:
    a = np.asarray(array)
    if a.dtype.hasobject:
        raise TypeError("object arrays cannot be sent")
    if a.dtype.byteorder == ">" or (a.dtype.byteorder == "=" and not np.little_endian):
        a = a.astype(a.dtype.newbyteorder("<"))
    a = np.ascontiguousarray(a)
    buf = io.BytesIO()
    npy_format.write_array(buf, a, version=(1, 0), allow_pickle=False)
    return buf.getvalue(), a.dtype.str, [int(n) for n in a.shape]


def encode_message(header: Mapping[str, Any], arrays: Iterable[Tuple[str, np.ndarray]] = ()) -> bytes:
    """The bytes of one message: ``header`` as one JSON line (with an ``"arrays"`` field
    describing ``arrays`` when there are any) followed by the arrays' ``.npy`` bytes.
    NaN and infinities are written as the tokens ``NaN``/``Infinity`` (the harness rejects
    them as a fault)."""
    h = dict(to_jsonable(dict(header)))
    h.pop("arrays", None)
    blobs = []
    descriptors = []
    seen = set()
    for name, array in arrays:
        name = str(name)
        if name in seen:
            raise ValueError(f"array {name!r} given twice")
        seen.add(name)
        blob, dtype, shape = _npy_bytes(array)
        blobs.append(blob)
        descriptors.append({"name": name, "dtype": dtype, "shape": shape, "nbytes": len(blob)})
    if descriptors:
        h["arrays"] = descriptors
    line = json.dumps(h, allow_nan=True, ensure_ascii=True, separators=(",", ":"))
    return line.encode("utf-8") + b"\n" + b"".join(blobs)


def write_message(stream: BinaryIO, header: Mapping[str, Any], arrays: Iterable[Tuple[str, np.ndarray]] = ()) -> None:
    """Writes one message (see :func:`encode_message`) to the binary ``stream`` and flushes it.
    The whole message is encoded before anything is written."""
    _write_all(stream, encode_message(header, arrays))


def _write_all(stream: BinaryIO, data: bytes) -> None:
    view = memoryview(data)
    while len(view):
        n = stream.write(view)
        if n is None:  # a non-blocking raw stream that could not take the bytes
            raise ProtocolError("stream would block")
        view = view[n:]
    stream.flush()


def _read_exact(stream: BinaryIO, n: int) -> bytearray:
    """Up to ``n`` bytes (fewer only at the end of the stream), read into one writable buffer
    (arrays are views of it: no copy)."""
    buf = bytearray(n)
    view = memoryview(buf)
    got = 0
    readinto = getattr(stream, "readinto", None)
    while got < n:
        if readinto is not None:
            k = readinto(view[got:])
        else:
            chunk = stream.read(n - got)
            k = len(chunk) if chunk else 0
            view[got:got + k] = chunk or b""
        if not k:
            break
        got += k
    return buf if got == n else buf[:got]


def read_message(stream: BinaryIO) -> Tuple[Dict[str, Any], Dict[str, np.ndarray]]:
    """Reads one message from the binary ``stream``: ``(header, arrays)`` with ``arrays``
    mapping each listed name to its array, in the header's order. Raises
    :class:`EndOfStream` when the stream ends before the message's first byte and
    :class:`ProtocolError` on a truncated line or array, bad UTF-8 or JSON, a header that is
    not an object, or an array whose bytes are not the ``.npy`` file its entry describes."""
    line = stream.readline()
    if not line:
        raise EndOfStream("end of stream")
    if not line.endswith(b"\n"):
        raise ProtocolError(f"truncated message: header line without a newline ({len(line)} bytes)")
    try:
        text = line.decode("utf-8")
    except UnicodeDecodeError as e:
        raise ProtocolError(f"header line is not UTF-8: {e}") from None
    try:
        header = json.loads(text)
    except json.JSONDecodeError as e:
        raise ProtocolError(f"header line is not JSON: {e}: {_clip(text)}") from None
    if not isinstance(header, dict):
        raise ProtocolError(f"header is not a JSON object: {_clip(text)}")
    entries = header.get("arrays")
    if entries is None:
        entries = []
    if not isinstance(entries, list):
        raise ProtocolError('"arrays" is not a list')
    arrays: Dict[str, np.ndarray] = {}
    for i, entry in enumerate(entries):
        if not isinstance(entry, dict) or "name" not in entry or "nbytes" not in entry:
            raise ProtocolError(f"arrays[{i}] lacks a name or nbytes: {entry!r}")
        name, nbytes = entry["name"], entry["nbytes"]
        if not isinstance(nbytes, int) or isinstance(nbytes, bool) or nbytes < 0:
            raise ProtocolError(f"array {name!r}: bad nbytes {nbytes!r}")
        if name in arrays:
            raise ProtocolError(f"array {name!r} listed twice")
        blob = _read_exact(stream, nbytes)
        if len(blob) != nbytes:
            raise ProtocolError(f"truncated message: array {name!r} has {len(blob)} of its {nbytes} bytes")
        arrays[name] = _parse_npy(name, blob, entry)
    return header, arrays


def _shape_repr(shape) -> str:
    return "(" + ", ".join(str(d) for d in shape) + (",)" if len(shape) == 1 else ")")


def _parse_npy_fast(blob: bytes, entry: Mapping[str, Any]):
    """The array of a version-1.0 .npy file whose header says what ``entry`` says (dtype,
    C order, shape), without numpy's header parser (it compiles the header's Python literal,
    about a millisecond an array); the array is a writable view of ``blob``; None when anything differs, for the full reader to judge."""
    dtype, shape = entry.get("dtype"), entry.get("shape")
    if not isinstance(dtype, str) or not isinstance(shape, list) or blob[:8] != b"\x93NUMPY\x01\x00" or len(blob) < 10:
        return None
    hl = int.from_bytes(blob[8:10], "little")
    text = blob[10:10 + hl].decode("latin1")
    if f"'descr': '{dtype}'" not in text or "'fortran_order': False" not in text or f"'shape': {_shape_repr(shape)}" not in text:
        return None
    try:
        dt = np.dtype(dtype)
    except TypeError:
        return None
    data = memoryview(blob)[10 + hl:]
    count = int(np.prod(shape)) if shape else 1
    if dt.hasobject or len(data) != count * dt.itemsize:
        return None
    return np.frombuffer(data, dtype=dt, count=count).reshape(shape)


def _parse_npy(name: str, blob: bytes, entry: Mapping[str, Any]) -> np.ndarray:
    fast = _parse_npy_fast(blob, entry)
    if fast is not None:
        return fast
    buf = io.BytesIO(blob)
    try:
        a = npy_format.read_array(buf, allow_pickle=False)
    except Exception as e:  # numpy raises ValueError, EOFError, ... on bad files
        raise ProtocolError(f"array {name!r} is not a valid .npy file: {type(e).__name__}: {e}") from None
    if buf.tell() != len(blob):
        raise ProtocolError(f"array {name!r}: {len(blob) - buf.tell()} bytes after the .npy data")
    if "dtype" in entry:
        try:
            same = np.dtype(entry["dtype"]) == a.dtype
        except TypeError:
            same = False
        if not same:
            raise ProtocolError(f"array {name!r}: dtype {a.dtype.str} but the header says {entry['dtype']!r}")
    if "shape" in entry and list(a.shape) != list(entry["shape"]):
        raise ProtocolError(f"array {name!r}: shape {list(a.shape)} but the header says {entry['shape']}")
    return a


def _clip(text: str, n: int = 120) -> str:
    text = text.rstrip("\n")
    return text if len(text) <= n else text[:n] + "..."
