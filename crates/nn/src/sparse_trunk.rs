//! The convolutional half of [`ConvTrunk`](super::ConvTrunk) (conv1-ELU-pool-conv2-ELU-pool) on
//! one sparse binary grid: a forward that records a tape, and the backward to every conv weight
//! from it. Forward-only use is [`SparseEncoder`](super::SparseEncoder); training goes through
//! [`sparse_train`](super::sparse_train). Equal to the dense path (tested to 1e-4).
//!
//! Why the forward is exact:
//! - conv1 on a binary grid only depends on which voxels are occupied: per kernel row (a, b)
//!   and output voxel, the 5-voxel x-window is a 5-bit pattern, and the row's contribution is a
//!   precomputed table entry (one 32-wide add instead of up to five). An output no occupied
//!   voxel reaches is exactly 0 before the bias.
//! - ELU is monotone and the bias is per channel, so `maxpool(ELU(c + b)) = ELU(maxpool(c) + b)`:
//!   pool the raw sums, then one ELU on 14^3 cells.
//! - Cells no occupied voxel reached hold the constant `ELU(b1)`. Writing the conv2 input as
//!   that constant plus a delta that is non-zero only on reached cells, conv2 = a per-channel
//!   constant (precomputed) + `W2_tap^T delta` summed over the reached cells of each window.
//!
//! Why the backward is exact and cheap (the grid is data and needs no gradient):
//! - pool2 sends each gradient to one conv2 output per channel (ties: first in scan order, as
//!   the dense path); the conv2 weight gradient is `ELU(b1) x (sum of those)` for every tap plus
//!   `delta^T g` over reached cells only.
//! - The conv2 input gradient is needed on reached cells only: unreached cells feed nothing but
//!   `b1`, and their sum is the total (`sum_tap W2 . sum g`) minus the reached part.
//! - conv1's weight gradient is the forward's table walk transposed: each reached output adds
//!   its gradient to the table entry it read; the tables fold back into the 5^3 kernel.
//!
//! conv2 and its gradients run tap by tap over (reached cell, output) pairs, so each tap's 4 kB
//! weight block stays in L1. Each grid runs start to end in one task with cache-resident
//! scratch; the kernels are built for AVX2 + FMA and for AVX-512 as well and picked at run
//! time (the crate targets baseline x86-64).
use super::layers::{ConvTrunk, GRID, TRUNK_CHANNELS as C};
use candle_core::{Result, Tensor};

const O1: usize = GRID - 4; // 28, conv1 output side
const P1: usize = O1 / 2; // 14
const O2: usize = P1 - 2; // 12
const P2: usize = O2 / 2; // 6
const CELLS2: usize = P2 * P2 * P2;
/// conv1 kernel taps (5^3) and conv2 kernel taps (3^3).
const TAPS1: usize = 125;
const TAPS2: usize = 27;
/// Length of the packed weights `[w1 (co, 125) | b1 | w2 (co, ci, 27) | b2]`, PyTorch order.
pub(crate) const PACKED: usize = C * TAPS1 + C + C * C * TAPS2 + C;

pub(crate) fn elu(x: f32) -> f32 {
    if x >= 0.0 {
        x
    } else {
        x.exp() - 1.0
    }
}

/// ELU's derivative from its output `y` (candle's convention: `exp(x)` at `x <= 0`).
pub(crate) fn elu_grad(y: f32) -> f32 {
    if y > 0.0 {
        1.0
    } else {
        y + 1.0
    }
}

/// The conv weights rearranged for sparse grids.
#[derive(Debug, Clone)]
pub(crate) struct Kernels {
    /// `[25 (a, b) kernel rows][32 x-window patterns][32 co]`: conv1 row sums.
    t1: Vec<[f32; C]>,
    b1: [f32; C],
    /// `ELU(b1)`, the conv2 input of unreached cells.
    base1: [f32; C],
    /// `[27 taps][32 ci][32 co]`.
    w2: Vec<[[f32; C]; C]>,
    /// `[27 taps][32 co][32 ci]`, for the input gradient.
    w2t: Vec<[[f32; C]; C]>,
    /// conv2 bias plus the constant part's contribution.
    const2: [f32; C],
}

/// What the backward needs of one grid's forward.
#[derive(Debug, Clone, Default)]
pub(crate) struct Tape {
    /// Occupancy as one 32-bit mask per (z, y) row of x.
    rows: Vec<u32>,
    /// Reached pool1 cells, ascending.
    cells: Vec<u16>,
    /// `ELU(pool1 + b1) - ELU(b1)` on those cells.
    delta: Vec<[f32; C]>,
    /// Which of the cell's 8 conv1 outputs won the pool, per channel.
    arg1: Vec<[u8; C]>,
    /// `[216]`: the same for pool2.
    arg2: Vec<[u8; C]>,
}

/// The winning kid (0..8, scan order z, y, x) of every 2x2x2 pooling window per channel,
/// as the dense path's pooling indices: `arg1` for the 14^3 pool1 cells, `arg2` for the 6^3
/// pool2 cells.
#[derive(Debug, Clone)]
pub(crate) struct PoolArgs {
    /// `[14^3]`, channel-last.
    pub(crate) arg1: Vec<[u8; C]>,
    /// `[6^3]`, channel-last.
    pub(crate) arg2: Vec<[u8; C]>,
}

impl Tape {
    /// The pooling indices of the forward that recorded this tape. A pool1 cell no occupied
    /// voxel reaches holds `ELU(b1)` in all 8 kids, and the first wins, as in the dense path.
    pub(crate) fn pool_args(&self) -> PoolArgs {
        let mut arg1 = vec![[0u8; C]; P1 * P1 * P1];
        for (&cell, a) in self.cells.iter().zip(&self.arg1) {
            arg1[cell as usize] = *a;
        }
        PoolArgs { arg1, arg2: self.arg2.clone() }
    }
}

/// Per-thread scratch (nothing in it outlives one call).
pub(crate) struct Scratch {
    /// conv1 sums of a slab of two output z-planes (forward), or their gradients (backward).
    slab: Vec<[f32; C]>,
    /// Slab outputs reached (forward) / holding a gradient (backward).
    flag: Vec<bool>,
    /// conv2 outputs (forward) or their gradients (backward), `[12^3]`.
    out2: Vec<[f32; C]>,
    /// Gradient at the pooled conv1 sums of reached cells.
    gcell: Vec<[f32; C]>,
    /// (reached cell, conv2 output) pairs under one tap.
    pairs: Vec<(u16, u16)>,
}

impl Scratch {
    pub(crate) fn new() -> Self {
        Self { slab: vec![[0.0; C]; 2 * O1 * O1], flag: vec![false; 2 * O1 * O1], out2: vec![[0.0; C]; O2 * O2 * O2], gcell: Vec::new(), pairs: Vec::new() }
    }
}

/// Weight gradients summed over grids, in the kernels' layouts.
#[derive(Debug, Clone)]
pub(crate) struct Grads {
    t1: Vec<[f32; C]>,
    b1: [f32; C],
    /// The reached-cell part only (see [`Kernels::packed_grad`]).
    w2: Vec<[[f32; C]; C]>,
    b2: [f32; C],
    /// conv2 input gradient summed over reached cells.
    x2_reached: [f32; C],
}

impl Grads {
    pub(crate) fn new() -> Self {
        Self { t1: vec![[0.0; C]; 25 * 32], b1: [0.0; C], w2: vec![[[0.0; C]; C]; TAPS2], b2: [0.0; C], x2_reached: [0.0; C] }
    }

    pub(crate) fn merged(mut self, o: Self) -> Self {
        for (a, b) in self.t1.iter_mut().zip(&o.t1) {
            add(a, b);
        }
        for (a, b) in self.w2.iter_mut().zip(&o.w2) {
            for (r, s) in a.iter_mut().zip(b) {
                add(r, s);
            }
        }
        add(&mut self.b1, &o.b1);
        add(&mut self.b2, &o.b2);
        add(&mut self.x2_reached, &o.x2_reached);
        self
    }
}

/// Flat index in the 28^3 conv1 output of kid `k` (scan order z, y, x) of pool1 cell (z, y, x)
/// within the slab of that cell's z-layer.
#[inline(always)]
fn slab_kid(py: usize, px: usize, k: usize) -> usize {
    ((k >> 2) * O1 + 2 * py + ((k >> 1) & 1)) * O1 + 2 * px + (k & 1)
}

/// Flat index in the 12^3 conv2 output of kid `k` of pool2 cell `cell`.
#[inline(always)]
fn out2_kid(cell: usize, k: usize) -> usize {
    let (z, y, x) = (cell / (P2 * P2), cell / P2 % P2, cell % P2);
    ((2 * z + (k >> 2)) * O2 + 2 * y + ((k >> 1) & 1)) * O2 + 2 * x + (k & 1)
}

impl Kernels {
    /// From weights packed as [`PACKED`] (PyTorch layouts).
    pub(crate) fn new(packed: &[f32]) -> Self {
        assert_eq!(packed.len(), PACKED, "sparse trunk: packed weights have the wrong length");
        let (w1, rest) = packed.split_at(C * TAPS1);
        let (b1, rest) = rest.split_at(C);
        let (w2v, b2) = rest.split_at(C * C * TAPS2);
        // t1[(a * 5 + b) * 32 + pattern] = sum of w1[a, b, c] over the set bits c of pattern.
        let mut t1 = vec![[0f32; C]; 25 * 32];
        for ab in 0..25 {
            for pat in 0..32usize {
                for c in (0..5).filter(|c| pat >> c & 1 == 1) {
                    for k in 0..C {
                        t1[ab * 32 + pat][k] += w1[k * TAPS1 + ab * 5 + c];
                    }
                }
            }
        }
        let b1: [f32; C] = b1.try_into().expect("32 channels");
        let base1 = b1.map(elu);
        let mut w2 = vec![[[0f32; C]; C]; TAPS2];
        let mut w2t = vec![[[0f32; C]; C]; TAPS2];
        for t in 0..TAPS2 {
            for ci in 0..C {
                for co in 0..C {
                    let w = w2v[(co * C + ci) * TAPS2 + t];
                    w2[t][ci][co] = w;
                    w2t[t][co][ci] = w;
                }
            }
        }
        let mut const2: [f32; C] = b2.try_into().expect("32 channels");
        for wt in &w2 {
            for (ci, row) in wt.iter().enumerate() {
                for co in 0..C {
                    const2[co] += row[co] * base1[ci];
                }
            }
        }
        Self { t1, b1, base1, w2, w2t, const2 }
    }

    /// The pooled features of one grid, `[32 * 6^3]` channel-first like the dense flatten,
    /// recording `tape` for [`Self::backward`].
    pub(crate) fn forward(&self, occupied: &[u32], tape: &mut Tape, s: &mut Scratch, feat: &mut [f32]) {
        #[cfg(target_arch = "x86_64")]
        {
            if has_avx512() {
                // SAFETY: the features were just detected.
                unsafe { self.forward_avx512(occupied, tape, s, feat) };
                return;
            }
            if has_fma() {
                // SAFETY: the features were just detected.
                unsafe { self.forward_fma(occupied, tape, s, feat) };
                return;
            }
        }
        self.forward_generic::<false>(occupied, tape, s, feat)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
    unsafe fn forward_avx512(&self, occupied: &[u32], tape: &mut Tape, s: &mut Scratch, feat: &mut [f32]) {
        self.forward_generic::<true>(occupied, tape, s, feat)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn forward_fma(&self, occupied: &[u32], tape: &mut Tape, s: &mut Scratch, feat: &mut [f32]) {
        self.forward_generic::<true>(occupied, tape, s, feat)
    }

    #[inline(always)]
    fn forward_generic<const FMA: bool>(&self, occupied: &[u32], tape: &mut Tape, s: &mut Scratch, feat: &mut [f32]) {
        tape.rows.clear();
        tape.rows.resize(GRID * GRID, 0);
        for &v in occupied {
            let v = v as usize;
            tape.rows[v / GRID] |= 1 << (v % GRID);
        }
        tape.cells.clear();
        tape.delta.clear();
        tape.arg1.clear();
        // conv1 + pool1, one slab of two output z-planes at a time (200 kB, cache-resident):
        // scatter table rows from occupied voxels (pre-bias sums), pool the raw sums, then
        // bias + ELU; keep the delta from ELU(b1) of reached cells.
        for pz in 0..P1 {
            s.slab.fill([0.0; C]);
            s.flag.fill(false);
            walk_slab(&tape.rows, pz, |pos, row| {
                add(&mut s.slab[pos], &self.t1[row]);
                s.flag[pos] = true;
            });
            for py in 0..P1 {
                for px in 0..P1 {
                    let cell = (pz * P1 + py) * P1 + px;
                    if !(0..8).any(|k| s.flag[slab_kid(py, px, k)]) {
                        continue;
                    }
                    // Unreached kids hold exactly 0, as in the dense path.
                    let (m, arg) = max_arg(|k| &s.slab[slab_kid(py, px, k)]);
                    let mut d = [0f32; C];
                    for k in 0..C {
                        d[k] = elu(m[k] + self.b1[k]) - self.base1[k];
                    }
                    tape.cells.push(cell as u16);
                    tape.delta.push(d);
                    tape.arg1.push(arg);
                }
            }
        }
        // conv2 = constant + contributions of reached cells, tap by tap (the tap's 4 kB weight
        // block stays in L1).
        s.out2.fill(self.const2);
        for t in 0..TAPS2 {
            tap_pairs(&tape.cells, t, &mut s.pairs);
            for &(j, o) in &s.pairs {
                // Two accumulators: twice the independent FMA chains in flight.
                let mut odd = [0f32; C];
                matvec_acc::<FMA>(&mut s.out2[o as usize], &mut odd, &tape.delta[j as usize], &self.w2[t]);
                add(&mut s.out2[o as usize], &odd);
            }
        }
        // 2x2x2 max pool then ELU, written channel-first like the dense flatten.
        tape.arg2.resize(CELLS2, [0; C]);
        for cell in 0..CELLS2 {
            let (m, arg) = max_arg(|k| &s.out2[out2_kid(cell, k)]);
            tape.arg2[cell] = arg;
            for ch in 0..C {
                feat[ch * CELLS2 + cell] = elu(m[ch]);
            }
        }
    }

    /// Adds to `g` the weight gradients of one grid, given its `feat` (the forward's output),
    /// the gradient `gfeat` there and the forward's `tape`.
    pub(crate) fn backward(&self, tape: &Tape, s: &mut Scratch, feat: &[f32], gfeat: &[f32], g: &mut Grads) {
        #[cfg(target_arch = "x86_64")]
        {
            if has_avx512() {
                // SAFETY: the features were just detected.
                unsafe { self.backward_avx512(tape, s, feat, gfeat, g) };
                return;
            }
            if has_fma() {
                // SAFETY: the features were just detected.
                unsafe { self.backward_fma(tape, s, feat, gfeat, g) };
                return;
            }
        }
        self.backward_generic::<false>(tape, s, feat, gfeat, g)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma,avx512f,avx512vl")]
    unsafe fn backward_avx512(&self, tape: &Tape, s: &mut Scratch, feat: &[f32], gfeat: &[f32], g: &mut Grads) {
        self.backward_generic::<true>(tape, s, feat, gfeat, g)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn backward_fma(&self, tape: &Tape, s: &mut Scratch, feat: &[f32], gfeat: &[f32], g: &mut Grads) {
        self.backward_generic::<true>(tape, s, feat, gfeat, g)
    }

    #[inline(always)]
    fn backward_generic<const FMA: bool>(&self, tape: &Tape, s: &mut Scratch, feat: &[f32], gfeat: &[f32], g: &mut Grads) {
        // ELU then pool2: each cell's gradient goes to the winning conv2 output per channel.
        s.out2.fill([0.0; C]);
        for cell in 0..CELLS2 {
            for ch in 0..C {
                let i = ch * CELLS2 + cell;
                let gp = gfeat[i] * elu_grad(feat[i]);
                g.b2[ch] += gp;
                s.out2[out2_kid(cell, tape.arg2[cell][ch] as usize)][ch] = gp;
            }
        }
        // conv2, tap by tap as in the forward: the weight gradient with the sums in registers,
        // and the input gradient of reached cells.
        let n = tape.cells.len();
        s.gcell.clear();
        s.gcell.resize(n, [0.0; C]);
        for t in 0..TAPS2 {
            tap_pairs(&tape.cells, t, &mut s.pairs);
            outer_sum::<FMA>(&mut g.w2[t], &s.pairs, &tape.delta, &s.out2);
            for &(j, o) in &s.pairs {
                let mut odd = [0f32; C];
                matvec_acc::<FMA>(&mut s.gcell[j as usize], &mut odd, &s.out2[o as usize], &self.w2t[t]);
                add(&mut s.gcell[j as usize], &odd);
            }
        }
        // Through ELU(pool1 + b1) to b1 and to the pooled conv1 sums.
        for (gc, d) in s.gcell.iter_mut().zip(&tape.delta) {
            add(&mut g.x2_reached, gc);
            for k in 0..C {
                gc[k] *= elu_grad(d[k] + self.base1[k]);
                g.b1[k] += gc[k];
            }
        }
        // pool1 then conv1: route each cell's gradient to its winning output, then walk the
        // slab as the forward did, adding each reached output's gradient to the table entry
        // it read.
        let mut j = 0;
        for pz in 0..P1 {
            s.slab.fill([0.0; C]);
            s.flag.fill(false);
            while j < tape.cells.len() && tape.cells[j] as usize / (P1 * P1) == pz {
                let cell = tape.cells[j] as usize;
                let (py, px) = (cell / P1 % P1, cell % P1);
                for ch in 0..C {
                    let pos = slab_kid(py, px, tape.arg1[j][ch] as usize);
                    s.slab[pos][ch] = s.gcell[j][ch];
                    s.flag[pos] = true;
                }
                j += 1;
            }
            walk_slab(&tape.rows, pz, |pos, row| {
                if s.flag[pos] {
                    add(&mut g.t1[row], &s.slab[pos]);
                }
            });
        }
    }

    /// The gradient of the packed weights (PyTorch layouts, [`PACKED`] long) from `g`.
    pub(crate) fn packed_grad(&self, g: &Grads) -> Vec<f32> {
        let mut out = vec![0f32; PACKED];
        let (w1, rest) = out.split_at_mut(C * TAPS1);
        let (b1, rest) = rest.split_at_mut(C);
        let (w2, b2) = rest.split_at_mut(C * C * TAPS2);
        // Table entry (ab, pattern) read w1[ab, c] for every set bit c.
        for ab in 0..25 {
            for pat in 0..32usize {
                for c in (0..5).filter(|c| pat >> c & 1 == 1) {
                    for k in 0..C {
                        w1[k * TAPS1 + ab * 5 + c] += g.t1[ab * 32 + pat][k];
                    }
                }
            }
        }
        // Every conv2 input is ELU(b1) + delta: the constant part meets every output's gradient
        // under every tap; every tap of every output lies inside the 14^3 input.
        let mut x2_total = [0f32; C];
        for t in 0..TAPS2 {
            for ci in 0..C {
                for co in 0..C {
                    w2[(co * C + ci) * TAPS2 + t] = g.w2[t][ci][co] + self.base1[ci] * g.b2[co];
                    x2_total[ci] += self.w2[t][ci][co] * g.b2[co];
                }
            }
        }
        // Unreached cells pass their input gradient to b1 through ELU'(b1).
        for k in 0..C {
            let d_base = if self.b1[k] > 0.0 { 1.0 } else { self.b1[k].exp() };
            b1[k] = g.b1[k] + d_base * (x2_total[k] - g.x2_reached[k]);
        }
        b2.copy_from_slice(&g.b2);
        out
    }
}

#[cfg(target_arch = "x86_64")]
pub(crate) fn has_fma() -> bool {
    is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma")
}

/// AVX-512 as well: the same kernels on 16-lane vectors. Every sum keeps its order (the
/// kernels vectorise across channels, never within one), so the results are the AVX2 build's
/// to the bit.
#[cfg(target_arch = "x86_64")]
pub(crate) fn has_avx512() -> bool {
    AVX512_ALLOWED.load(std::sync::atomic::Ordering::Relaxed) && is_x86_feature_detected!("avx512f") && is_x86_feature_detected!("avx512vl") && has_fma()
}

static AVX512_ALLOWED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(true);

/// Lets the sparse kernels use AVX-512 where the CPU has it (the default), or holds them to
/// their AVX2 build: for benchmarks/nn_speed.rs, which times both in one run. The results are
/// the same either way.
#[doc(hidden)]
pub fn allow_avx512(allowed: bool) {
    AVX512_ALLOWED.store(allowed, std::sync::atomic::Ordering::Relaxed);
}

/// The (index into `cells`, conv2 output) pairs that conv2 tap `t` joins, for reached pool1
/// `cells`.
fn tap_pairs(cells: &[u16], t: usize, pairs: &mut Vec<(u16, u16)>) {
    let (a, b, c) = (t / 9, t / 3 % 3, t % 3);
    pairs.clear();
    for (j, &cell) in cells.iter().enumerate() {
        let cell = cell as usize;
        let (pz, py, px) = (cell / (P1 * P1), cell / P1 % P1, cell % P1);
        if pz >= a && py >= b && px >= c && pz - a < O2 && py - b < O2 && px - c < O2 {
            pairs.push((j as u16, (((pz - a) * O2 + py - b) * O2 + px - c) as u16));
        }
    }
}

/// Calls `visit(slab position, table row)` for every conv1 output of the slab of pool layer
/// `pz` that an occupied voxel reaches, once per kernel row (a, b) with a non-empty x-window;
/// the table row is `(a * 5 + b) * 32 + window pattern`.
#[inline(always)]
fn walk_slab(rows: &[u32], pz: usize, mut visit: impl FnMut(usize, usize)) {
    for dz in 0..2 {
        let oz = 2 * pz + dz;
        for oy in 0..O1 {
            let base = (dz * O1 + oy) * O1;
            for a in 0..5 {
                for b in 0..5 {
                    let m = rows[(oz + a) * GRID + oy + b];
                    if m == 0 {
                        continue;
                    }
                    // Outputs whose 5-voxel x-window holds an occupied voxel.
                    let mut reach = (m | m >> 1 | m >> 2 | m >> 3 | m >> 4) & ((1 << O1) - 1);
                    while reach != 0 {
                        let ox = reach.trailing_zeros() as usize;
                        reach &= reach - 1;
                        visit(base + ox, (a * 5 + b) * 32 + ((m >> ox) & 31) as usize);
                    }
                }
            }
        }
    }
}

/// Per channel, the maximum over 8 kids and the first kid (scan order) holding it.
#[inline(always)]
fn max_arg<'a>(kid: impl Fn(usize) -> &'a [f32; C]) -> ([f32; C], [u8; C]) {
    let mut m = *kid(0);
    let mut arg = [0u8; C];
    for k in 1..8 {
        let v = kid(k);
        for ch in 0..C {
            // `>` keeps the first maximum, like the dense path.
            if v[ch] > m[ch] {
                m[ch] = v[ch];
                arg[ch] = k as u8;
            }
        }
    }
    (m, arg)
}

#[inline(always)]
pub(crate) fn add(dst: &mut [f32; C], src: &[f32; C]) {
    for k in 0..C {
        dst[k] += src[k];
    }
}

/// `acc + x y`, fused where the kernel was built for FMA (a plain `mul_add` without the
/// feature is a slow library call).
#[inline(always)]
pub(crate) fn madd<const FMA: bool>(x: f32, y: f32, acc: f32) -> f32 {
    if FMA {
        x.mul_add(y, acc)
    } else {
        acc + x * y
    }
}

/// `even + odd += W^T x` for a 32x32 block `w[i][o]`, even rows into `even`.
#[inline(always)]
pub(crate) fn matvec_acc<const FMA: bool>(even: &mut [f32; C], odd: &mut [f32; C], x: &[f32; C], w: &[[f32; C]; C]) {
    for i in (0..C).step_by(2) {
        let (x0, x1) = (x[i], x[i + 1]);
        let (r0, r1) = (&w[i], &w[i + 1]);
        for o in 0..C {
            even[o] = madd::<FMA>(x0, r0[o], even[o]);
            odd[o] = madd::<FMA>(x1, r1[o], odd[o]);
        }
    }
}

/// `w += sum over pairs (j, o) of x[j] y[o]^T` for a 32x32 block `w[i][o]`, two rows at a
/// time with the sums in registers.
#[inline(always)]
pub(crate) fn outer_sum<const FMA: bool>(w: &mut [[f32; C]; C], pairs: &[(u16, u16)], x: &[[f32; C]], y: &[[f32; C]]) {
    for i in (0..C).step_by(2) {
        let mut r0 = [0f32; C];
        let mut r1 = [0f32; C];
        for &(j, o) in pairs {
            let (x0, x1) = (x[j as usize][i], x[j as usize][i + 1]);
            let yo = &y[o as usize];
            for k in 0..C {
                r0[k] = madd::<FMA>(x0, yo[k], r0[k]);
                r1[k] = madd::<FMA>(x1, yo[k], r1[k]);
            }
        }
        add(&mut w[i], &r0);
        add(&mut w[i + 1], &r1);
    }
}

/// `[conv1.weight | conv1.bias | conv2.weight | conv2.bias]` flattened, differentiable.
pub fn packed_weights(trunk: &ConvTrunk) -> Result<Tensor> {
    pack(&[trunk.conv1.weight(), trunk.conv1.bias(), trunk.conv2.weight(), trunk.conv2.bias()])
}

/// `parts` flattened and concatenated (differentiable), for a custom op's weight argument.
pub(crate) fn pack(parts: &[&Tensor]) -> Result<Tensor> {
    let packed = Tensor::cat(&parts.iter().map(|t| t.flatten_all()).collect::<Result<Vec<_>>>()?, 0)?.contiguous()?;
    if packed.dtype() != candle_core::DType::F32 {
        candle_core::bail!("sparse ops: f32 weights only, got {:?}", packed.dtype());
    }
    Ok(packed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sparse::random_grids;
    use candle_core::{DType, Device};
    use candle_nn::{VarBuilder, VarMap};

    /// The AVX-512 build of the kernels gives the AVX2 build's features and weight gradients
    /// to the bit (where the CPU has AVX-512; elsewhere both calls run the same kernels).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx512_kernels_equal_the_avx2_ones_to_the_bit() {
        if !has_avx512() {
            eprintln!("no AVX-512 here: nothing to compare");
            return;
        }
        let vm = VarMap::new();
        let trunk = ConvTrunk::new(VarBuilder::from_varmap(&vm, DType::F32, &Device::Cpu)).unwrap();
        let k = Kernels::new(&packed_weights(&trunk).unwrap().to_vec1::<f32>().unwrap());
        let n = C * CELLS2;
        for (i, grid) in random_grids(4, 0.05, 11).iter().enumerate() {
            let gfeat: Vec<f32> = (0..n).map(|j| ((j * 7 + i) % 13) as f32 / 13.0 - 0.5).collect();
            let run = |avx512: bool| {
                let (mut tape, mut s, mut g, mut feat) = (Tape::default(), Scratch::new(), Grads::new(), vec![0f32; n]);
                // SAFETY: AVX-512 (and so AVX2 and FMA) was detected above.
                unsafe {
                    if avx512 {
                        k.forward_avx512(&grid.occupied, &mut tape, &mut s, &mut feat);
                        k.backward_avx512(&tape, &mut s, &feat, &gfeat, &mut g);
                    } else {
                        k.forward_fma(&grid.occupied, &mut tape, &mut s, &mut feat);
                        k.backward_fma(&tape, &mut s, &feat, &gfeat, &mut g);
                    }
                }
                let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                (bits(&feat), bits(&k.packed_grad(&g)))
            };
            assert_eq!(run(true), run(false), "grid {i}");
        }
    }
}
