//! The decoders of [`VoxelAutoencoder`](super::VoxelAutoencoder) and
//! [`ShapeCompletion`](super::ShapeCompletion), from the decoder FC's output to the summed voxel
//! BCE against sparse target grids, as one candle `CustomOp2` (FC output, packed deconv
//! weights) whose forward also computes the gradients, one grid per task, all intermediates
//! per grid (no `[B, 32, 28^3]` tensors). The same mathematics as the dense layers:
//!
//! - Autoencoder: `ELU - Upsample - ConvT(32,32,3) - ELU - Upsample - ConvT(32,1,5)`. Nearest
//!   upsampling by 2 is zero-stuffing then a 2x2x2 box filter, and the box filter commutes
//!   with the transposed conv: each is a stride-2 transposed conv on the coarse grid (each
//!   cell writes `2c + taps`; 27 instead of 125 taps per fine voxel for k = 5) followed by the
//!   separable box filter.
//! - Shape completion: `MaxUnpool - ConvT(32,32,3) - MaxUnpool - ConvT(32,1,5)` with the
//!   encoder's pooling indices: channel `ci` of cell `c` sits at kid `k` only, so it writes
//!   `2c + k + taps`; per cell, the channels at the same kid share one 125-tap sum.
//! - BCE on logits `x` against a binary target: `sum softplus(x) - sum over occupied x`; its
//!   gradient `sigmoid(x) - t` is formed right after the forward, while the grid is in cache.
//!
//! Kernels built for AVX2 + FMA as well, picked at run time.
use super::layers::{GRID, TRUNK_CHANNELS as C, TRUNK_FLAT};
use super::sparse::SparseGrid;
use super::sparse_trunk::{add, elu, elu_grad, madd, matvec_acc, outer_sum, PoolArgs};
use candle_core::{CpuStorage, CustomOp2, DType, Layout, Result, Shape, Tensor};
use rayon::prelude::*;
use std::sync::Mutex;

/// Cells of the FC output grid (6^3) and of the deconv1 output (14^3).
const CELLS0: usize = 216;
const SIDE1: usize = 14;
const CELLS1: usize = SIDE1 * SIDE1 * SIDE1;
/// Sides of the autoencoder's stride-2 deconv1 and deconv2 outputs, before the box filter.
const Z1: usize = 13;
const Z2: usize = 31;
/// deconv2 taps padded to a multiple of 8.
const T2P: usize = 128;
const VOXELS: usize = GRID * GRID * GRID;
const TAPS1: usize = 27;
const TAPS2: usize = 125;
/// `[deconv1.weight (ci, co, 27) | deconv1.bias | deconv2.weight (ci, 1, 125) | deconv2.bias]`.
pub(crate) const PACKED: usize = C * C * TAPS1 + C + C * TAPS2 + 1;

/// How the decoder gets from a coarse grid to the next finer one.
#[derive(Debug, Clone)]
pub(crate) enum Unpool {
    /// Nearest upsampling with ELU after the FC and after deconv1 (the autoencoder).
    Upsample,
    /// Max unpooling with each grid's pooling indices, no activations (shape completion).
    Indices(Vec<PoolArgs>),
}

fn coords(cell: usize, side: usize) -> (usize, usize, usize) {
    (cell / (side * side), cell / side % side, cell % side)
}

/// Flat offset of tap `t` of a cubic kernel of side `ks` in a grid of side `side`.
#[inline(always)]
fn tap_at(t: usize, ks: usize, side: usize) -> usize {
    let (a, b, c) = coords(t, ks);
    (a * side + b) * side + c
}

/// Flat index in a grid of side `side` of kid `k` (bits z, y, x) of cell `c` of a grid of
/// side `cs`: `2c + k`.
#[inline(always)]
fn fine(c: usize, cs: usize, k: usize, side: usize) -> usize {
    let (z, y, x) = coords(c, cs);
    ((2 * z + (k >> 2)) * side + 2 * y + ((k >> 1) & 1)) * side + 2 * x + (k & 1)
}

/// The decoder weights rearranged.
struct Decoder {
    upsample: bool,
    /// Upsample: deconv1 per tap `[27][ci][co]`, its transpose `[27][co][ci]`, and the
    /// (cell, output) pairs of each tap in the stride-2 output (side 13).
    w1t: Vec<[[f32; C]; C]>,
    w1tt: Vec<[[f32; C]; C]>,
    pairs1: Vec<Vec<(u16, u16)>>,
    /// Unpool: deconv1 `[ci * 27 + t][co]`.
    w1: Vec<[f32; C]>,
    b1: [f32; C],
    /// deconv2 `[ci][125 taps, zero-padded to 128]`.
    w2: Vec<[f32; T2P]>,
    /// Upsample: deconv2 as 4 blocks `[tap % 32][ci]`, and the (cell * 4 + block, cell)
    /// pairs of each block.
    w2t: Vec<[[f32; C]; C]>,
    pairs2: Vec<Vec<(u16, u16)>>,
    b2: f32,
}

/// Gradients summed over grids, in the decoder's layouts.
struct Grads {
    w1t: Vec<[[f32; C]; C]>,
    w1: Vec<[f32; C]>,
    b1: [f32; C],
    w2: Vec<[f32; T2P]>,
    w2t: Vec<[[f32; C]; C]>,
    b2: f64,
    loss: f64,
}

/// Per-thread buffers.
struct Scratch {
    /// FC output (after ELU when upsampling), `[216][ci]`.
    h0: Vec<[f32; C]>,
    /// deconv1 output (after ELU when upsampling), `[14^3][ci]`.
    h1: Vec<[f32; C]>,
    /// Gradients at h1's pre-activation and at h0.
    g1: Vec<[f32; C]>,
    g0: Vec<[f32; C]>,
    /// Logits, then their gradient.
    y: Vec<f32>,
    /// Upsample: the stride-2 deconv1 output `[13^3][co]` (or its gradient) and deconv2
    /// output `[31^3]`, before the box filter; the filter's buffers.
    z1: Vec<[f32; C]>,
    z2: Vec<f32>,
    ta: Vec<[f32; C]>,
    tb: Vec<[f32; C]>,
    sa: Vec<f32>,
    sb: Vec<f32>,
    /// deconv2: per kid, the 125-tap sums of a cell (forward) or the logit gradients under
    /// them (backward).
    acc: Vec<[f32; T2P]>,
    /// Upsample: the logit gradients under each cell, `[14^3 * 4 blocks][32 taps]`.
    gall: Vec<[f32; C]>,
}

impl Scratch {
    fn new() -> Self {
        Self {
            h0: vec![[0.0; C]; CELLS0],
            h1: vec![[0.0; C]; CELLS1],
            g1: vec![[0.0; C]; CELLS1],
            g0: vec![[0.0; C]; CELLS0],
            y: vec![0.0; VOXELS],
            z1: vec![[0.0; C]; Z1 * Z1 * Z1],
            z2: vec![0.0; Z2 * Z2 * Z2],
            ta: Vec::new(),
            tb: Vec::new(),
            sa: Vec::new(),
            sb: Vec::new(),
            acc: vec![[0.0; T2P]; 8],
            gall: vec![[0.0; C]; CELLS1 * T2P / C],
        }
    }
}

/// `y[p] += sum over the 8 kids k of z[p - k]`, `z` of side `n`, `y` of side `n + 1`
/// (separable, `a` and `b` are buffers): nearest upsampling by 2 then a stride-1 transposed
/// conv equals the stride-2 transposed conv then this 2x2x2 box filter.
fn box_up<T: Copy>(z: &[T], n: usize, y: &mut [T], a: &mut Vec<T>, b: &mut Vec<T>, zero: T, add: impl Fn(&mut T, &T)) {
    let m = n + 1;
    a.clear();
    a.resize(n * n * m, zero);
    for r in 0..n * n {
        for x in 0..n {
            let v = &z[r * n + x];
            add(&mut a[r * m + x], v);
            add(&mut a[r * m + x + 1], v);
        }
    }
    b.clear();
    b.resize(n * m * m, zero);
    for zz in 0..n {
        for yy in 0..n {
            for x in 0..m {
                let v = a[(zz * n + yy) * m + x];
                add(&mut b[(zz * m + yy) * m + x], &v);
                add(&mut b[(zz * m + yy + 1) * m + x], &v);
            }
        }
    }
    for zz in 0..n {
        for r in 0..m * m {
            let v = b[zz * m * m + r];
            add(&mut y[zz * m * m + r], &v);
            add(&mut y[(zz + 1) * m * m + r], &v);
        }
    }
}

/// The transpose of [`box_up`]: `z[q] = sum over the 8 kids k of y[q + k]`.
fn box_down<T: Copy>(y: &[T], n: usize, z: &mut [T], a: &mut Vec<T>, b: &mut Vec<T>, zero: T, add: impl Fn(&mut T, &T)) {
    let m = n + 1;
    b.clear();
    b.resize(n * m * m, zero);
    for zz in 0..n {
        for r in 0..m * m {
            let v = &mut b[zz * m * m + r];
            add(v, &y[zz * m * m + r]);
            add(v, &y[(zz + 1) * m * m + r]);
        }
    }
    a.clear();
    a.resize(n * n * m, zero);
    for zz in 0..n {
        for yy in 0..n {
            for x in 0..m {
                let v = &mut a[(zz * n + yy) * m + x];
                add(v, &b[(zz * m + yy) * m + x]);
                add(v, &b[(zz * m + yy + 1) * m + x]);
            }
        }
    }
    for r in 0..n * n {
        for x in 0..n {
            let mut v = zero;
            add(&mut v, &a[r * m + x]);
            add(&mut v, &a[r * m + x + 1]);
            z[r * n + x] = v;
        }
    }
}

fn add_f32(a: &mut f32, b: &f32) {
    *a += b;
}

impl Decoder {
    fn new(packed: &[f32], upsample: bool) -> Self {
        assert_eq!(packed.len(), PACKED, "sparse decoder: packed weights have the wrong length");
        let (w1v, rest) = packed.split_at(C * C * TAPS1);
        let (b1, rest) = rest.split_at(C);
        let (w2v, b2) = rest.split_at(C * TAPS2);
        let (mut w1t, mut w1tt, mut pairs1, mut w1) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        if upsample {
            w1t = (0..TAPS1).map(|t| std::array::from_fn(|ci| std::array::from_fn(|co| w1v[(ci * C + co) * TAPS1 + t]))).collect();
            w1tt = (0..TAPS1).map(|t| std::array::from_fn(|co| std::array::from_fn(|ci| w1v[(ci * C + co) * TAPS1 + t]))).collect();
            pairs1 = (0..TAPS1).map(|t| (0..CELLS0).map(|c| (c as u16, (fine(c, 6, 0, Z1) + tap_at(t, 3, Z1)) as u16)).collect()).collect();
        } else {
            w1 = (0..C * TAPS1).map(|i| std::array::from_fn(|co| w1v[((i / TAPS1) * C + co) * TAPS1 + i % TAPS1])).collect();
        }
        let w2: Vec<[f32; T2P]> = (0..C)
            .map(|ci| {
                let mut r = [0f32; T2P];
                r[..TAPS2].copy_from_slice(&w2v[ci * TAPS2..(ci + 1) * TAPS2]);
                r
            })
            .collect();
        let (mut w2t, mut pairs2) = (Vec::new(), Vec::new());
        if upsample {
            w2t = (0..T2P / C).map(|j| std::array::from_fn(|tt| std::array::from_fn(|ci| w2[ci][j * C + tt]))).collect();
            pairs2 = (0..T2P / C).map(|j| (0..CELLS1).map(|c| ((c * 4 + j) as u16, c as u16)).collect()).collect();
        }
        Self { upsample, w1t, w1tt, pairs1, w1, b1: b1.try_into().expect("32 channels"), w2, w2t, pairs2, b2: b2[0] }
    }

    fn grads(&self) -> Grads {
        Grads { w1t: vec![[[0.0; C]; C]; self.w1t.len()], w1: vec![[0.0; C]; self.w1.len()], b1: [0.0; C], w2: vec![[0.0; T2P]; C], w2t: vec![[[0.0; C]; C]; self.w2t.len()], b2: 0.0, loss: 0.0 }
    }

    /// Logits of one grid into `s.y`, from its FC output `a0` (`[32 * 6^3]`, channel-first).
    #[inline(always)]
    fn logits<const FMA: bool>(&self, a0: &[f32], pool: Option<&PoolArgs>, s: &mut Scratch) {
        for c in 0..CELLS0 {
            for ci in 0..C {
                let v = a0[ci * CELLS0 + c];
                s.h0[c][ci] = if self.upsample { elu(v) } else { v };
            }
        }
        s.h1.fill(self.b1);
        match pool {
            None => {
                s.z1.fill([0.0; C]);
                for (w, pairs) in self.w1t.iter().zip(&self.pairs1) {
                    for &(c, o) in pairs {
                        let mut odd = [0f32; C];
                        matvec_acc::<FMA>(&mut s.z1[o as usize], &mut odd, &s.h0[c as usize], w);
                        add(&mut s.z1[o as usize], &odd);
                    }
                }
                box_up(&s.z1, Z1, &mut s.h1, &mut s.ta, &mut s.tb, [0.0; C], add);
                for h in s.h1.iter_mut() {
                    *h = h.map(elu);
                }
            }
            Some(p) => {
                for c in 0..CELLS0 {
                    for ci in 0..C {
                        let v = s.h0[c][ci];
                        let q = fine(c, 6, p.arg2[c][ci] as usize, SIDE1);
                        for t in 0..TAPS1 {
                            axpy::<FMA, C>(&mut s.h1[q + tap_at(t, 3, SIDE1)], v, &self.w1[ci * TAPS1 + t]);
                        }
                    }
                }
            }
        }
        // deconv2: per cell, one 125-tap sum per kid in use (the autoencoder's single one goes
        // to the stride-2 grid, then the box filter).
        let (grid, side) = if self.upsample {
            s.z2.fill(0.0);
            (&mut s.z2, Z2)
        } else {
            s.y.fill(self.b2);
            (&mut s.y, GRID)
        };
        // `s.acc` is all zeros between cells.
        for c in 0..CELLS1 {
            let mut used = 0u32;
            for ci in 0..C {
                let k = kid(pool, c, ci);
                used |= 1 << k;
                axpy::<FMA, T2P>(&mut s.acc[k], s.h1[c][ci], &self.w2[ci]);
            }
            for (k, a) in s.acc.iter_mut().enumerate().filter(|(k, _)| used >> k & 1 == 1) {
                let base = fine(c, SIDE1, k, side);
                for r in 0..25 {
                    let row = &mut grid[base + (r / 5) * side * side + (r % 5) * side..][..5];
                    for (x, v) in row.iter_mut().zip(&a[r * 5..r * 5 + 5]) {
                        *x += v;
                    }
                }
                *a = [0.0; T2P];
            }
        }
        if self.upsample {
            s.y.fill(self.b2);
            box_up(&s.z2, Z2, &mut s.y, &mut s.sa, &mut s.sb, 0.0, add_f32);
        }
    }

    /// Adds one grid's gradients to `g` and writes the gradient at its FC output to `ga0`,
    /// `s.y` holding the gradient at the logits and `s.h0`, `s.h1` the forward's.
    #[inline(always)]
    fn backward<const FMA: bool>(&self, pool: Option<&PoolArgs>, s: &mut Scratch, g: &mut Grads, ga0: &mut [f32]) {
        g.b2 += s.y.iter().map(|&v| v as f64).sum::<f64>();
        let (grid, side) = if self.upsample {
            box_down(&s.y, Z2, &mut s.z2, &mut s.sa, &mut s.sb, 0.0, add_f32);
            (&s.z2, Z2)
        } else {
            (&s.y, GRID)
        };
        if self.upsample {
            // One kid: the channel gradients are a matvec of the gathered logit gradients, and
            // the weight gradient an outer-product sum over cells with the sums in registers.
            for c in 0..CELLS1 {
                let base = fine(c, SIDE1, 0, side);
                let gc = s.gall[c * 4..c * 4 + 4].as_flattened_mut();
                for r in 0..25 {
                    gc[r * 5..r * 5 + 5].copy_from_slice(&grid[base + (r / 5) * side * side + (r % 5) * side..][..5]);
                }
                let (mut d, mut odd) = ([0f32; C], [0f32; C]);
                for j in 0..T2P / C {
                    matvec_acc::<FMA>(&mut d, &mut odd, &s.gall[c * 4 + j], &self.w2t[j]);
                }
                add(&mut d, &odd);
                for ci in 0..C {
                    s.g1[c][ci] = d[ci] * elu_grad(s.h1[c][ci]);
                }
                add(&mut g.b1, &s.g1[c]);
            }
            for (gw, pairs) in g.w2t.iter_mut().zip(&self.pairs2) {
                outer_sum::<FMA>(gw, pairs, &s.gall, &s.h1);
            }
        } else {
            for c in 0..CELLS1 {
                let sel: [usize; C] = std::array::from_fn(|ci| kid(pool, c, ci));
                let used = sel.iter().fold(0u32, |m, &k| m | 1 << k);
                // Taps 125..128 of `s.acc` stay zero; the others are overwritten.
                let gk = &mut s.acc;
                for (k, gk) in gk.iter_mut().enumerate().filter(|(k, _)| used >> k & 1 == 1) {
                    let base = fine(c, SIDE1, k, side);
                    for r in 0..25 {
                        gk[r * 5..r * 5 + 5].copy_from_slice(&grid[base + (r / 5) * side * side + (r % 5) * side..][..5]);
                    }
                }
                for ci in 0..C {
                    let v = s.h1[c][ci];
                    // Four chains of 32 partial sums, folded into one before the reduction.
                    let mut acc = [0f32; C];
                    let (w, gy) = (self.w2[ci].as_chunks::<C>().0, s.acc[sel[ci]].as_chunks::<C>().0);
                    for ((w, gy), gw) in w.iter().zip(gy).zip(g.w2[ci].as_chunks_mut::<C>().0) {
                        dot_axpy::<FMA, C>(&mut acc, w, gy, gw, v);
                    }
                    let d = hsum(acc);
                    s.g1[c][ci] = if self.upsample { d * elu_grad(v) } else { d };
                }
                add(&mut g.b1, &s.g1[c]);
            }
        }
        s.acc.fill([0.0; T2P]);
        s.g0.fill([0.0; C]);
        match pool {
            None => {
                box_down(&s.g1, Z1, &mut s.z1, &mut s.ta, &mut s.tb, [0.0; C], add);
                for ((wt, pairs), gw) in self.w1tt.iter().zip(&self.pairs1).zip(g.w1t.iter_mut()) {
                    outer_sum::<FMA>(gw, pairs, &s.h0, &s.z1);
                    for &(c, o) in pairs {
                        let mut odd = [0f32; C];
                        matvec_acc::<FMA>(&mut s.g0[c as usize], &mut odd, &s.z1[o as usize], wt);
                        add(&mut s.g0[c as usize], &odd);
                    }
                }
            }
            Some(p) => {
                for c in 0..CELLS0 {
                    for ci in 0..C {
                        let v = s.h0[c][ci];
                        let q = fine(c, 6, p.arg2[c][ci] as usize, SIDE1);
                        let mut acc = [0f32; C];
                        for t in 0..TAPS1 {
                            dot_axpy::<FMA, C>(&mut acc, &self.w1[ci * TAPS1 + t], &s.g1[q + tap_at(t, 3, SIDE1)], &mut g.w1[ci * TAPS1 + t], v);
                        }
                        s.g0[c][ci] = hsum(acc);
                    }
                }
            }
        }
        for c in 0..CELLS0 {
            for ci in 0..C {
                let d = if self.upsample { elu_grad(s.h0[c][ci]) } else { 1.0 };
                ga0[ci * CELLS0 + c] = s.g0[c][ci] * d;
            }
        }
    }

    /// One grid: logits, BCE against `target` into `g.loss`, and (with `ga0`) all gradients.
    fn run(&self, a0: &[f32], pool: Option<&PoolArgs>, target: &SparseGrid, s: &mut Scratch, g: &mut Grads, ga0: Option<&mut [f32]>) {
        #[cfg(target_arch = "x86_64")]
        {
            if super::sparse_trunk::has_avx512() {
                // SAFETY: the features were just detected.
                unsafe { self.run_avx512(a0, pool, target, s, g, ga0) };
                return;
            }
            if super::sparse_trunk::has_fma() {
                // SAFETY: the features were just detected.
                unsafe { self.run_fma(a0, pool, target, s, g, ga0) };
                return;
            }
        }
        self.run_generic::<false>(a0, pool, target, s, g, ga0)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
    unsafe fn run_avx512(&self, a0: &[f32], pool: Option<&PoolArgs>, target: &SparseGrid, s: &mut Scratch, g: &mut Grads, ga0: Option<&mut [f32]>) {
        self.run_generic::<true>(a0, pool, target, s, g, ga0)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn run_fma(&self, a0: &[f32], pool: Option<&PoolArgs>, target: &SparseGrid, s: &mut Scratch, g: &mut Grads, ga0: Option<&mut [f32]>) {
        self.run_generic::<true>(a0, pool, target, s, g, ga0)
    }

    #[inline(always)]
    fn run_generic<const FMA: bool>(&self, a0: &[f32], pool: Option<&PoolArgs>, target: &SparseGrid, s: &mut Scratch, g: &mut Grads, ga0: Option<&mut [f32]>) {
        self.logits::<FMA>(a0, pool, s);
        g.loss += bce_to_grad(&mut s.y, &target.occupied);
        if let Some(ga0) = ga0 {
            self.backward::<FMA>(pool, s, g, ga0);
        }
    }

    /// Logits only, into `s.y`.
    fn forward(&self, a0: &[f32], pool: Option<&PoolArgs>, s: &mut Scratch) {
        #[cfg(target_arch = "x86_64")]
        {
            if super::sparse_trunk::has_fma() {
                // SAFETY: the features were just detected.
                unsafe { self.forward_fma(a0, pool, s) };
                return;
            }
        }
        self.logits::<false>(a0, pool, s)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn forward_fma(&self, a0: &[f32], pool: Option<&PoolArgs>, s: &mut Scratch) {
        self.logits::<true>(a0, pool, s)
    }

    /// The gradient of the packed weights (PyTorch layouts) from `g`.
    fn packed_grad(&self, g: &Grads) -> Vec<f32> {
        let mut out = vec![0f32; PACKED];
        let (w1, rest) = out.split_at_mut(C * C * TAPS1);
        let (b1, rest) = rest.split_at_mut(C);
        let (w2, b2) = rest.split_at_mut(C * TAPS2);
        for t in 0..TAPS1 {
            for ci in 0..C {
                for co in 0..C {
                    w1[(ci * C + co) * TAPS1 + t] = if self.upsample { g.w1t[t][ci][co] } else { g.w1[ci * TAPS1 + t][co] };
                }
            }
        }
        b1.copy_from_slice(&g.b1);
        for ci in 0..C {
            for t in 0..TAPS2 {
                w2[ci * TAPS2 + t] = g.w2[ci][t] + g.w2t.get(t / C).map_or(0.0, |b| b[t % C][ci]);
            }
        }
        b2[0] = g.b2 as f32;
        out
    }
}

impl Grads {
    fn merged(mut self, o: Self) -> Self {
        for (a, b) in self.w1t.iter_mut().zip(&o.w1t) {
            for (r, s) in a.iter_mut().zip(b) {
                add(r, s);
            }
        }
        for (a, b) in self.w2t.iter_mut().zip(&o.w2t) {
            for (r, s) in a.iter_mut().zip(b) {
                add(r, s);
            }
        }
        for (a, b) in self.w1.iter_mut().zip(&o.w1) {
            add(a, b);
        }
        for (a, b) in self.w2.iter_mut().zip(&o.w2) {
            for (x, y) in a.iter_mut().zip(b) {
                *x += y;
            }
        }
        add(&mut self.b1, &o.b1);
        self.b2 += o.b2;
        self.loss += o.loss;
        self
    }
}

/// `a += v w` (a function, so that its arguments are known not to alias and it vectorizes).
#[inline(always)]
fn axpy<const FMA: bool, const N: usize>(a: &mut [f32; N], v: f32, w: &[f32; N]) {
    for i in 0..N {
        a[i] = madd::<FMA>(v, w[i], a[i]);
    }
}

/// `acc += w * g` lane-wise (partial sums of a dot product) and `gw += v g`.
#[inline(always)]
fn dot_axpy<const FMA: bool, const N: usize>(acc: &mut [f32; N], w: &[f32; N], g: &[f32; N], gw: &mut [f32; N], v: f32) {
    for i in 0..N {
        acc[i] = madd::<FMA>(w[i], g[i], acc[i]);
        gw[i] = madd::<FMA>(v, g[i], gw[i]);
    }
}

/// The sum of `N` (a power of two, at least 8) partial sums, halving as vectors (a plain
/// `sum` is a chain of `N` dependent scalar adds).
#[inline(always)]
fn hsum<const N: usize>(mut a: [f32; N]) -> f32 {
    let mut n = N;
    while n > 8 {
        n /= 2;
        for i in 0..n {
            a[i] += a[i + n];
        }
    }
    let b: [f32; 4] = std::array::from_fn(|i| a[i] + a[i + 4]);
    (b[0] + b[2]) + (b[1] + b[3])
}

/// The kid of pool1 cell `c` where channel `ci` sits (0 when upsampling: one sum for all).
#[inline(always)]
fn kid(pool: Option<&PoolArgs>, c: usize, ci: usize) -> usize {
    pool.map_or(0, |p| p.arg1[c][ci] as usize)
}

/// BCE on logits summed over the grid, `sum softplus(x) - sum over occupied x`; leaves
/// `sigmoid(x) - t` in `y`.
fn bce_to_grad(y: &mut [f32], occupied: &[u32]) -> f64 {
    let mut loss = -occupied.iter().map(|&i| y[i as usize] as f64).sum::<f64>();
    let mut row = 0f32;
    for (i, v) in y.iter_mut().enumerate() {
        let x = *v;
        let e = (-x.abs()).exp();
        row += x.max(0.0) + e.ln_1p();
        let r = 1.0 / (1.0 + e);
        *v = if x >= 0.0 { r } else { e * r };
        if i % GRID == GRID - 1 {
            loss += row as f64;
            row = 0.0;
        }
    }
    for &i in occupied {
        y[i as usize] -= 1.0;
    }
    loss
}

struct DecoderLoss {
    unpool: Unpool,
    targets: Vec<SparseGrid>,
    want_grad: bool,
    /// Gradients at the FC output and at the packed weights, per unit loss.
    saved: Mutex<Option<(Vec<f32>, Vec<f32>)>>,
}

fn f32_slice<'a>(s: &'a CpuStorage, l: &Layout) -> Result<&'a [f32]> {
    super::fused::f32_slice(s, l, "sparse decoder")
}

impl Unpool {
    fn pool(&self, i: usize) -> Option<&PoolArgs> {
        match self {
            Unpool::Upsample => None,
            Unpool::Indices(p) => Some(&p[i]),
        }
    }

    fn check(&self, b: usize) -> Result<()> {
        match self {
            Unpool::Indices(p) if p.len() != b => candle_core::bail!("sparse decoder: {} pooling indices for {b} grids", p.len()),
            _ => Ok(()),
        }
    }
}

impl CustomOp2 for DecoderLoss {
    fn name(&self) -> &'static str {
        "sparse-decoder-bce"
    }

    fn cpu_fwd(&self, s1: &CpuStorage, l1: &Layout, s2: &CpuStorage, l2: &Layout) -> Result<(CpuStorage, Shape)> {
        let (a0, packed) = (f32_slice(s1, l1)?, f32_slice(s2, l2)?);
        let b = self.targets.len();
        if a0.len() != b * TRUNK_FLAT || packed.len() != PACKED {
            candle_core::bail!("sparse decoder: {} inputs for {b} grids, {} weights", a0.len(), packed.len());
        }
        self.unpool.check(b)?;
        let dec = Decoder::new(packed, matches!(self.unpool, Unpool::Upsample));
        let mut ga0 = vec![0f32; if self.want_grad { a0.len() } else { 0 }];
        let work = |g: &mut Grads, s: &mut Scratch, i: usize, a: &[f32], ga: Option<&mut [f32]>| dec.run(a, self.unpool.pool(i), &self.targets[i], s, g, ga);
        let init = || (dec.grads(), Scratch::new());
        let g = if self.want_grad {
            a0.par_chunks(TRUNK_FLAT)
                .zip(ga0.par_chunks_mut(TRUNK_FLAT))
                .enumerate()
                .fold(init, |(mut g, mut s), (i, (a, ga))| {
                    work(&mut g, &mut s, i, a, Some(ga));
                    (g, s)
                })
                .map(|(g, _)| g)
                .reduce(|| dec.grads(), Grads::merged)
        } else {
            a0.par_chunks(TRUNK_FLAT)
                .enumerate()
                .fold(init, |(mut g, mut s), (i, a)| {
                    work(&mut g, &mut s, i, a, None);
                    (g, s)
                })
                .map(|(g, _)| g)
                .reduce(|| dec.grads(), Grads::merged)
        };
        if self.want_grad {
            *self.saved.lock().expect("sparse decoder gradients") = Some((ga0, dec.packed_grad(&g)));
        }
        Ok((CpuStorage::F32(vec![g.loss as f32]), Shape::from(())))
    }

    fn bwd(&self, a0: &Tensor, packed: &Tensor, _res: &Tensor, grad: &Tensor) -> Result<(Option<Tensor>, Option<Tensor>)> {
        let saved = self.saved.lock().expect("sparse decoder gradients");
        let Some((ga0, gp)) = saved.as_ref() else { candle_core::bail!("sparse decoder: backward of a forward without gradients") };
        let k = grad.to_dtype(DType::F64)?.to_scalar::<f64>()?;
        let ga0 = (Tensor::from_slice(ga0, a0.shape(), a0.device())? * k)?;
        let gp = (Tensor::from_slice(gp, packed.shape(), packed.device())? * k)?;
        Ok((Some(ga0), Some(gp)))
    }
}

/// Mean voxel BCE of the decoded FC output `a0` (`[B, 6912]`) against `targets`,
/// differentiable in `a0` and `packed` ([`PACKED`] decoder weights).
pub(crate) fn loss(a0: &Tensor, packed: &Tensor, unpool: Unpool, targets: &[SparseGrid]) -> Result<Tensor> {
    let want_grad = a0.track_op() || packed.track_op();
    let op = DecoderLoss { unpool, targets: targets.to_vec(), want_grad, saved: Mutex::new(None) };
    let n = (targets.len().max(1) * VOXELS) as f64;
    a0.contiguous()?.apply_op2(packed, op)? / n
}

/// The logits `[B, 1, 32, 32, 32]` of the decoded FC output `a0` (no gradient).
pub(crate) fn logits(a0: &Tensor, packed: &Tensor, unpool: &Unpool) -> Result<Tensor> {
    let b = a0.dim(0)?;
    unpool.check(b)?;
    let dec = Decoder::new(&packed.to_vec1::<f32>()?, matches!(unpool, Unpool::Upsample));
    let a0: Vec<f32> = a0.flatten_all()?.to_vec1()?;
    let mut y = vec![0f32; b * VOXELS];
    y.par_chunks_mut(VOXELS).zip(a0.par_chunks(TRUNK_FLAT)).enumerate().for_each_init(Scratch::new, |s, (i, (y, a))| {
        dec.forward(a, unpool.pool(i), s);
        y.copy_from_slice(&s.y);
    });
    Tensor::from_vec(y, (b, 1, GRID, GRID, GRID), packed.device())
}

#[cfg(test)]
mod tests {
    use super::super::sparse::random_grids;
    use super::super::tests::{assert_grads_match_across, f64_copy};
    use super::super::{AutoencoderConfig, ShapeCompletion, ShapeCompletionConfig, VoxelAutoencoder};
    use super::*;
    use candle_core::{Device, Module};
    use candle_nn::{VarBuilder, VarMap};

    /// Small random grids, an empty one, corners and centre, and a denser one.
    fn grids(seed: u64) -> Vec<SparseGrid> {
        let mut g = random_grids(2, 0.04, seed);
        g.push(SparseGrid::default());
        g.push(SparseGrid { occupied: vec![0, 31, 32 * 32 * 32 - 1, (16 * 32 + 16) * 32 + 16] });
        g.extend(random_grids(1, 0.15, seed + 1));
        g
    }

    fn scalar(t: &Tensor) -> f32 {
        t.to_dtype(DType::F32).unwrap().to_scalar::<f32>().unwrap()
    }

    fn f64_batch(g: &[SparseGrid]) -> Tensor {
        SparseGrid::batch_tensor(g, &Device::Cpu).unwrap().to_dtype(DType::F64).unwrap()
    }

    fn max_abs_diff(a: &Tensor, b: &Tensor) -> f32 {
        (a - b).unwrap().abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap()
    }

    #[test]
    fn autoencoder_loss_and_every_weight_gradient_equal_dense_autograd() {
        let dev = Device::Cpu;
        let vm = VarMap::new();
        let ae = VoxelAutoencoder::new(crate::init::SeededInit::var_builder(&vm, 11, &dev), &AutoencoderConfig::default()).unwrap();
        // The dense reference in f64: the bias gradients are sums over every voxel.
        let vm64 = f64_copy(&vm);
        let ae64 = VoxelAutoencoder::new(VarBuilder::from_varmap(&vm64, DType::F64, &dev), &AutoencoderConfig::default()).unwrap();
        let g = grids(31);
        let (dense, sparse) = (ae64.loss(&f64_batch(&g)).unwrap(), ae.loss_sparse(&g).unwrap());
        let (a, b) = (scalar(&dense), scalar(&sparse));
        assert!((a - b).abs() <= 1e-5 * a.abs(), "loss {a} vs {b}");
        assert_grads_match_across(&vm64, &dense.backward().unwrap(), &vm, &sparse.backward().unwrap(), 1e-4);
    }

    #[test]
    fn shape_completion_loss_gradients_and_logits_equal_dense_autograd() {
        let dev = Device::Cpu;
        let vm = VarMap::new();
        let sc = ShapeCompletion::new(crate::init::SeededInit::var_builder(&vm, 11, &dev), &ShapeCompletionConfig::default()).unwrap();
        let partial = grids(41);
        // Complete grids: different shapes, one empty, one where the partial one is empty.
        let mut complete = grids(51);
        complete.rotate_left(1);
        let vm64 = f64_copy(&vm);
        let sc64 = ShapeCompletion::new(VarBuilder::from_varmap(&vm64, DType::F64, &dev), &ShapeCompletionConfig::default()).unwrap();
        let dense = sc64.loss(&f64_batch(&partial), &f64_batch(&complete)).unwrap();
        let sparse = sc.loss_sparse(&partial, &complete).unwrap();
        let (a, b) = (scalar(&dense), scalar(&sparse));
        assert!((a - b).abs() <= 1e-5 * a.abs(), "loss {a} vs {b}");
        assert_grads_match_across(&vm64, &dense.backward().unwrap(), &vm, &sparse.backward().unwrap(), 1e-4);
        // f64 reference: f32 dense sums may break the exact pooling ties of binary grids
        // (flat faces) the other way, which moves an unpooled value.
        let ld = sc64.forward(&f64_batch(&partial)).unwrap().to_dtype(DType::F32).unwrap();
        let ls = sc.forward_sparse(&partial).unwrap();
        assert_eq!(ld.dims(), ls.dims());
        let scale = ld.abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
        let diff = max_abs_diff(&ld, &ls);
        assert!(diff <= 1e-4 * scale, "logits differ by {diff} (largest {scale})");
        assert!(sc.loss_sparse(&partial, &complete[1..]).is_err());
    }

    #[test]
    fn gradient_at_the_fc_output_equals_dense_autograd() {
        // The FC-output gradient is what reaches the encoder; check it directly (autoencoder).
        let dev = Device::Cpu;
        let vm = VarMap::new();
        let ae = VoxelAutoencoder::new(crate::init::SeededInit::var_builder(&vm, 11, &dev), &AutoencoderConfig::default()).unwrap();
        let g = grids(61);
        let z = candle_core::Var::from_tensor(&Tensor::randn(0f32, 1.0, (g.len(), 128), &dev).unwrap()).unwrap();
        let dense = ops3d_bce(&ae.decode(z.as_tensor()).unwrap(), &g);
        let a0 = ae.decoder_fc().forward(z.as_tensor()).unwrap();
        let sparse = loss(&a0, &ae.packed_decoder().unwrap(), Unpool::Upsample, &g).unwrap();
        assert!((scalar(&dense) - scalar(&sparse)).abs() <= 1e-4 * scalar(&dense));
        let (gd, gs) = (dense.backward().unwrap(), sparse.backward().unwrap());
        let (gd, gs) = (gd.get(z.as_tensor()).unwrap(), gs.get(z.as_tensor()).unwrap());
        let scale = gd.abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
        assert!(max_abs_diff(gd, gs) <= 1e-4 * scale);
    }

    fn ops3d_bce(logits: &Tensor, g: &[SparseGrid]) -> Tensor {
        super::super::ops3d::bce_with_logits(logits, &SparseGrid::batch_tensor(g, &Device::Cpu).unwrap()).unwrap()
    }
}
