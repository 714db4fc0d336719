#!/usr/bin/env python3
"""Checks our candle G2N2 against the paper's own stack, PyTorch + PyTorch Geometric.

    pip install torch torch-geometric          # one-time, large; not run in CI
    cargo run --release -- nn-parity-dump --out runs/parity
    python3 benchmarks/torch_parity.py runs/parity

Builds the same network from torch_geometric's GENConv(aggr='softmax', learn_t=True) with a
per-channel temperature (aggr_kwargs channels=H), norm=None, bias=True, loads our
safetensors with strict key matching, and compares the logits on the dumped graph batches
(`mixed`: 40 graphs of 1-9 nodes; `bench`: 100 graphs of 6 nodes) with both of our
aggregation implementations. Times the forward pass on `bench` in both stacks.
Exits 1 when any max abs difference is 1e-4 or more.
"""
import json
import sys
import time
from pathlib import Path

import torch
from torch import nn

from torch_safetensors import load_safetensors

# PyG 2.8.1 scripts a dataclass with torch.jit.script when it is imported, and torch 2.16 no
# longer has torch.jit.script. Eager forward passes (all this script runs) never use the
# scripted class, so where it is missing an identity stands in for it.
if not hasattr(torch.jit, "script"):
    torch.jit.script = lambda obj, *args, **kwargs: obj
from torch_geometric.nn import GENConv, global_mean_pool  # noqa: E402

TOL = 1e-4


class Mlp(nn.Module):
    """Linear layers with ReLU between them, weights lins.{k} (our Mlp)."""

    def __init__(self, widths):
        super().__init__()
        self.lins = nn.ModuleList(nn.Linear(a, b) for a, b in zip(widths, widths[1:]))

    def forward(self, x):
        for k, lin in enumerate(self.lins):
            if k > 0:
                x = x.relu()
            x = lin(x)
        return x


class G2N2(nn.Module):
    def __init__(self, cfg):
        super().__init__()
        d, c, h = cfg["node_dim"], cfg["edge_dim"], cfg["hidden"]
        self.edge_mlp = Mlp([4, c, c])
        self.convs = nn.ModuleList(
            GENConv(
                d if l == 0 else h,
                h,
                aggr="softmax",
                t=1.0,
                learn_t=True,
                aggr_kwargs=dict(t=1.0, learn=True, channels=h),
                norm=None,
                num_layers=2,
                expansion=2,
                eps=cfg["eps"],
                bias=True,
                edge_dim=c,
            )
            for l in range(cfg["layers"])
        )
        self.head = Mlp([h, cfg["head_hidden"], 1])

    def forward(self, x, edge_index, edge_attr, batch, num_graphs):
        y = self.edge_mlp(edge_attr)
        h = x
        for l, conv in enumerate(self.convs):
            if l > 0:
                h = h.relu()
            h = conv(h, edge_index, y)
        return self.head(global_mean_pool(h, batch, size=num_graphs)).squeeze(1)


def main():
    folder = Path(sys.argv[1] if len(sys.argv) > 1 else "runs/parity")
    side = json.loads((folder / "g2n2.safetensors.json").read_text())
    model = G2N2(side["config"])
    weights = load_safetensors(folder / "g2n2.safetensors")
    # PyG's GENConv MLP is Sequential(Linear, ReLU, Dropout, Linear): our mlp.lins.{0,1}
    # are its mlp.{0,3}. Every other name is PyG's already.
    weights = {k.replace(".mlp.lins.0.", ".mlp.0.").replace(".mlp.lins.1.", ".mlp.3."): v for k, v in weights.items()}
    model.load_state_dict(weights, strict=True)
    model.eval()
    timing = json.loads((folder / "timing.json").read_text())
    # Both stacks on as many threads as candle had (dumps from before it was recorded: torch's).
    if "rayon_threads" in timing:
        torch.set_num_threads(timing["rayon_threads"])
    print(f"torch {torch.__version__}, threads {torch.get_num_threads()}")
    print(f"parameters: {sum(p.numel() for p in model.parameters())}")
    worst = 0.0
    for name in ["mixed", "bench"]:
        b = load_safetensors(folder / f"{name}.safetensors")
        ei = b["edge_index"].long()
        # Edge attributes recomputed from the centres: the same convention as ours.
        d = b["centres"][ei[1]] - b["centres"][ei[0]]
        ea = torch.cat([d, d.norm(dim=1, keepdim=True)], 1)
        assert (ea - b["edge_attr"]).abs().max() < 1e-6, "edge attribute convention differs"
        g = int(b["batch"].max()) + 1
        with torch.no_grad():
            out = model(b["x"], ei, ea, b["batch"].long(), g)
        print(f"{name}: torch logits range [{out.min():.4f}, {out.max():.4f}], std {out.std():.4f}")
        for mode in ["index", "dense"]:
            diff = (out - b[f"logits_{mode}"]).abs().max().item()
            worst = max(worst, diff)
            print(f"{name}: {g} graphs, {b['x'].shape[0]} nodes, {ei.shape[1]} edges; max |torch - candle {mode}| = {diff:.2e}")
        if name == "bench":
            args = (b["x"], ei, ea, b["batch"].long(), g)
            with torch.inference_mode():
                model(*args)
                ts = []
                for _ in range(20):
                    t = time.perf_counter()
                    model(*args)
                    ts.append((time.perf_counter() - t) * 1e3)
            ts.sort()
            torch_ms = ts[len(ts) // 2]
    print(f"forward, 100 graphs x 6 nodes (median of 20): torch+PyG {torch_ms:.1f} ms, "
          f"candle index {timing['candle_index_ms']:.1f} ms, candle dense {timing['candle_dense_ms']:.1f} ms")
    print(f"time ratio candle(index)/torch = {timing['candle_index_ms'] / torch_ms:.2f}, "
          f"candle(dense)/torch = {timing['candle_dense_ms'] / torch_ms:.2f}")
    if worst >= TOL:
        print(f"FAIL: max abs difference {worst:.2e} >= {TOL}")
        sys.exit(1)
    print(f"OK: max abs difference {worst:.2e} < {TOL}")


if __name__ == "__main__":
    main()
