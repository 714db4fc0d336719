"""Reads our safetensors files into torch tensors without the safetensors package, for the
PyTorch comparison scripts (torch_parity.py, torch_graspnet.py)."""
import json
import struct
from pathlib import Path

import torch

DTYPES = {"F32": torch.float32, "F64": torch.float64, "I64": torch.int64, "U32": torch.int32, "U8": torch.uint8}


def load_safetensors(path):
    """Name -> tensor of a safetensors file (8-byte header size, JSON header, data)."""
    raw = Path(path).read_bytes()
    (n,) = struct.unpack("<Q", raw[:8])
    header = json.loads(raw[8 : 8 + n])
    data = raw[8 + n :]
    out = {}
    for name, meta in header.items():
        if name == "__metadata__":
            continue
        a, b = meta["data_offsets"]
        out[name] = torch.frombuffer(bytearray(data[a:b]), dtype=DTYPES[meta["dtype"]]).reshape(meta["shape"]).clone()
    return out
