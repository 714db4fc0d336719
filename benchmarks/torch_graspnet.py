#!/usr/bin/env python3
"""Checks our candle 6gn networks (PointNet++ evaluator and the sampler's decoder) against the
same networks in PyTorch, and times the planner's passes in both stacks on this machine.

    python3 -m venv /tmp/torchenv && /tmp/torchenv/bin/pip install torch numpy   # one-time, large
    RAYON_NUM_THREADS=1 target/release/clutterbench nn-parity-dump --out runs/parity
    /tmp/torchenv/bin/python benchmarks/torch_graspnet.py runs/parity

The PyTorch side is PointNet++ as its public PyTorch ports write it: farthest point sampling
and ball query in torch ops, every group padded to `nsample` with copies of its first member,
the shared MLPs as linear layers on `[B, M, K, C]`, the maximum over K. It loads our
safetensors with strict key matching and runs on the dumped cloud, grasps and latents:
- the evaluator's logits on `batch` grasps (the planner scores 25 at a time);
- one refinement step: the evaluator's success probabilities and their gradient with respect
  to the grasps' translations (forward and backward);
- the decoder's grasps for `batch` latents (the planner samples 25 at a time).
Both stacks use the same number of threads (candle's, recorded in the dump). Prints each
pass's median time in both and the ratio candle / torch, with torch's share in sampling and
grouping and its matmul rate for context (ours skips the groups' padding, see
crates/nn/src/pointnet.rs, which is most of the ratio); exits 1 when an output differs by
1e-4 or more (relative to its scale).
"""
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch
from torch import nn

from torch_safetensors import load_safetensors

TOL = 1e-4
# PointNet++ as 6-DoF GraspNet configures it (our PointNetConfig::graspnet): (npoint, radius m,
# nsample, MLP widths); None: group every point. Then the fully connected widths.
LEVELS = [(128, 0.02, 64, [64, 64, 128]), (32, 0.04, 128, [128, 128, 256]), (None, 0.0, 0, [256, 256, 512])]
FC = [1024, 1024]


def farthest_point_sample(xyz, m):
    """[B, N, 3] -> [B, m] indices: start at 0, then each next the farthest from the chosen (first on ties)."""
    b, n, _ = xyz.shape
    idx = torch.zeros(b, m, dtype=torch.long)
    dist = torch.full((b, n), float("inf"))
    last = torch.zeros(b, dtype=torch.long)
    rows = torch.arange(b)
    for i in range(m):
        idx[:, i] = last
        d = ((xyz - xyz[rows, last].unsqueeze(1)) ** 2).sum(-1)
        dist = torch.minimum(dist, d)
        last = dist.argmax(1)
    return idx


def ball_query(xyz, centres, radius, k):
    """The first k points within radius of each centre in index order, padded with the first: [B, M, k]."""
    n = xyz.shape[1]
    d = ((centres.unsqueeze(2) - xyz.unsqueeze(1)) ** 2).sum(-1)
    order = torch.arange(n).expand_as(d).clone()
    order[d > radius * radius] = n
    first = order.sort(-1).values[..., :k]
    pad = first[..., :1].expand_as(first)
    return torch.where(first == n, pad, first)


def gather(x, idx):
    """x [B, N, C], idx [B, ...] -> [B, ..., C]."""
    b = x.shape[0]
    flat = idx.reshape(b, -1)
    return torch.gather(x, 1, flat.unsqueeze(-1).expand(-1, -1, x.shape[-1])).reshape(*idx.shape, x.shape[-1])


class SharedMlp(nn.Module):
    """Linear layers, ReLU after each (our SharedMlp: no batch norm)."""

    def __init__(self, i, widths):
        super().__init__()
        self.lins = nn.ModuleList(nn.Linear(a, b) for a, b in zip([i] + widths, widths))

    def forward(self, x):
        for lin in self.lins:
            x = lin(x).relu()
        return x

    def load(self, w, prefix):
        for k, lin in enumerate(self.lins):
            lin.weight.data, lin.bias.data = w.pop(f"{prefix}.{k}.weight"), w.pop(f"{prefix}.{k}.bias")


class PointNet(nn.Module):
    def __init__(self, in_features, unit):
        super().__init__()
        self.levels, c = [], in_features
        self.mlps = nn.ModuleList()
        for npoint, radius, nsample, widths in LEVELS:
            self.levels.append((npoint, radius / unit, nsample))
            self.mlps.append(SharedMlp(3 + c, widths))
            c = widths[-1]
        self.fc = SharedMlp(c, FC)

    def load(self, w, prefix):
        for l, mlp in enumerate(self.mlps):
            mlp.load(w, f"{prefix}.sa.{l}")
        self.fc.load(w, f"{prefix}.fc")

    def forward(self, xyz, feats):
        for (npoint, radius, nsample), mlp in zip(self.levels, self.mlps):
            if npoint is None:
                feats = mlp(torch.cat([xyz, feats], -1)).amax(1)
                break
            with torch.no_grad():
                centres_idx = farthest_point_sample(xyz, npoint)
                members = ball_query(xyz, gather(xyz, centres_idx), radius, nsample)
            centres = gather(xyz, centres_idx)
            rel = gather(xyz, members) - centres.unsqueeze(2)
            feats = mlp(torch.cat([rel, gather(feats, members)], -1)).amax(2)
            xyz = centres
        return self.fc(feats)


def tg_gather_centres(xyz, npoint):
    return gather(xyz, farthest_point_sample(xyz, npoint))


def take_linear(w, name):
    lin = nn.Linear(w[f"{name}.weight"].shape[1], w[f"{name}.weight"].shape[0])
    lin.weight.data, lin.bias.data = w.pop(f"{name}.weight"), w.pop(f"{name}.bias")
    return lin


class Evaluator(nn.Module):
    def __init__(self, w, unit, hand):
        super().__init__()
        self.unit, self.hand = unit, hand
        self.backbone = PointNet(4, unit)
        self.backbone.load(w, "backbone")
        self.logit = take_linear(w, "logit")

    def forward(self, cloud, rotation, translation):
        b, n = cloud.shape[0], cloud.shape[1]
        hand = self.hand.expand(b, -1, -1) @ rotation.transpose(1, 2) + translation.unsqueeze(1)
        pts = torch.cat([cloud, hand], 1) * np.float32(1.0 / self.unit)
        flag = torch.cat([torch.ones(b, n, 1), torch.zeros(b, hand.shape[1], 1)], 1)
        return self.logit(self.backbone(pts, torch.cat([pts, flag], -1))).squeeze(1)


def quat_to_rotation(q):
    q = q / (q * q).sum(1, keepdim=True).sqrt()
    w, x, y, z = q.unbind(1)
    rows = [1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * z * w, 2 * x * z + 2 * y * w,
            2 * x * y + 2 * z * w, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * x * w,
            2 * x * z - 2 * y * w, 2 * y * z + 2 * x * w, 1 - 2 * x * x - 2 * y * y]
    return torch.stack(rows, 1).reshape(-1, 3, 3)


class Decoder(nn.Module):
    """The sampler's decoding half (the planner draws latents from the prior and decodes them)."""

    def __init__(self, w, unit, latent):
        super().__init__()
        self.unit = unit
        self.backbone = PointNet(3 + latent, unit)
        self.backbone.load(w, "decoder")
        self.q, self.t = take_linear(w, "q"), take_linear(w, "t")

    def forward(self, cloud, z):
        xyz = cloud * np.float32(1.0 / self.unit)
        h = self.backbone(xyz, torch.cat([xyz, z.unsqueeze(1).expand(-1, xyz.shape[1], -1)], -1))
        h = torch.cat([h, z], 1)
        return quat_to_rotation(self.q(h)), self.t(h) * self.unit


def median_ms(f, reps):
    f()
    ts = []
    for _ in range(reps):
        t = time.perf_counter()
        f()
        ts.append((time.perf_counter() - t) * 1e3)
    return sorted(ts)[len(ts) // 2]


def worst(a, b):
    """Largest difference relative to the reference's scale."""
    return ((a - b).abs().max() / b.abs().max().clamp(min=1e-6)).item()


def main():
    folder = Path(sys.argv[1] if len(sys.argv) > 1 else "runs/parity")
    timing = json.loads((folder / "graspnet-timing.json").read_text())
    torch.set_num_threads(timing["rayon_threads"])
    d = load_safetensors(folder / "graspnet.safetensors")
    side = json.loads((folder / "6gn-evaluator.safetensors.json").read_text())["config"]
    unit, latent = side["length_unit"], side["latent"]
    ew = load_safetensors(folder / "6gn-evaluator.safetensors")
    ev = Evaluator(ew, unit, d["hand_points"])
    sw = load_safetensors(folder / "6gn-sampler.safetensors")
    dec = Decoder(sw, unit, latent)
    unused = [k for k in sw if not k.startswith(("encoder.", "mu.", "logvar."))] + list(ew)
    if unused:
        sys.exit(f"weights not placed in the torch networks: {unused}")
    b = timing["batch"]
    cloud = d["cloud"].unsqueeze(0).expand(b, -1, -1).contiguous()
    r, t, z = d["rotation"], d["translation"], d["z"]
    print(f"torch {torch.__version__}, threads {torch.get_num_threads()}; batch {b}, {cloud.shape[1]} cloud points + {d['hand_points'].shape[0]} hand points")

    with torch.inference_mode():
        logits = ev(cloud, r, t)
        dr, dt = dec(cloud, z)

    def refine_step():
        tv = t.clone().requires_grad_(True)
        torch.sigmoid(ev(cloud, r, tv)).sum().backward()
        return tv.grad

    grad = refine_step()
    diffs = {
        "evaluator logits": worst(logits, d["evaluator_logits"]),
        "refinement gradient": worst(grad, d["evaluator_grad_translation"]),
        "decoder rotation": worst(dr, d["decoder_rotation"]),
        "decoder translation": worst(dt, d["decoder_translation"]),
    }
    for name, v in diffs.items():
        print(f"{name}: max |torch - candle| / scale = {v:.2e}")

    reps = timing["reps"]
    with torch.inference_mode():
        ev_ms = median_ms(lambda: ev(cloud, r, t), reps)
        dec_ms = median_ms(lambda: dec(cloud, z), reps)
    step_ms = median_ms(refine_step, reps)
    # Context for the ratios: how much of torch's evaluator pass is sampling and grouping
    # (index work, no FLOPs), and torch's matrix-multiply rate on the first level's product.
    with torch.inference_mode():
        hand = ev.hand.expand(b, -1, -1) @ r.transpose(1, 2) + t.unsqueeze(1)
        pts = torch.cat([cloud, hand], 1) * np.float32(1.0 / unit)

        def grouping():
            xyz = pts
            for npoint, radius, nsample in ev.backbone.levels[:2]:
                c = tg_gather_centres(xyz, npoint)
                ball_query(xyz, c, radius, nsample)
                xyz = c

        group_ms = median_ms(grouping, reps)
        x, w = torch.randn(b * 128 * 64, 64), torch.randn(128, 64)
        mm_ms = median_ms(lambda: x @ w.t(), reps)
    print(f"torch: sampling and grouping {group_ms:.1f} ms of the evaluator's forward; matmul [{b * 128 * 64}, 64] x [64, 128] at {2 * b * 128 * 64 * 64 * 128 / mm_ms / 1e6:.1f} GFLOP/s")
    print(f"\n| pass ({b} grasps, median of {reps}) | candle ms | torch ms | candle / torch |")
    print("|---|---:|---:|---:|")
    for name, ours, theirs in [
        ("evaluator forward", timing["candle_evaluator_forward_ms"], ev_ms),
        ("refinement step (forward + backward)", timing["candle_evaluator_refine_step_ms"], step_ms),
        ("decoder forward", timing["candle_decoder_forward_ms"], dec_ms),
    ]:
        print(f"| {name} | {ours:.1f} | {theirs:.1f} | {ours / theirs:.2f} |")
    bad = {k: v for k, v in diffs.items() if v >= TOL}
    if bad:
        print(f"FAIL: {bad}")
        sys.exit(1)
    print(f"\nOK: every output within {TOL} of its scale")


if __name__ == "__main__":
    main()
