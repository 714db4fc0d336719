//! Forward-only encoder phi_v that exploits sparse binary occupancy grids. Same numbers as the
//! dense [`ConvTrunk`] forward (tested to 1e-4), several times the throughput.
//!
//! Why it is exact:
//! - conv1 on a binary grid only depends on which voxels are occupied: per kernel row (a, b)
//!   and output voxel, the 5-voxel x-window is a 5-bit pattern, and the row's contribution is a
//!   precomputed table entry (one 32-wide add instead of up to five). An output no occupied
//!   voxel reaches is exactly 0 before the bias.
//! - ELU is monotone and the bias is per channel, so `maxpool(ELU(c + b)) = ELU(maxpool(c) + b)`:
//!   pool the raw sums, then one ELU on 14^3 cells.
//! - Cells no occupied voxel reached hold the constant `ELU(b1)`. Writing the conv2 input as
//!   that constant plus a delta that is non-zero only on reached cells, conv2 = a per-channel
//!   constant (precomputed) + `W2_tap^T delta` summed over the reached cells of each window.
//! - Each grid runs start to end in one rayon task with cache-resident scratch; the kernels are
//!   built for AVX2 + FMA as well and picked at run time (the crate targets baseline x86-64;
//!   an AVX-512 build measured no faster here).
//! - ELU, maxpool and the FC layer are then as in the dense path.
use super::layers::{ConvTrunk, FEATURES, GRID, TRUNK_CHANNELS as C, TRUNK_FLAT};
use candle_core::{Device, Module, Result, Tensor};
use rayon::prelude::*;

const O1: usize = GRID - 4; // 28, conv1 output side
const P1: usize = O1 / 2; // 14
const O2: usize = P1 - 2; // 12
const P2: usize = O2 / 2; // 6

/// A binary occupancy grid of side 32, stored as its occupied voxels.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct SparseGrid {
    /// Flat indices `(z * 32 + y) * 32 + x` of occupied voxels.
    pub occupied: Vec<u32>,
}

impl SparseGrid {
    /// From a dense `[32^3]` grid; voxels above 0.5 are occupied.
    ///
    /// # Panics
    /// When `v` is not 32^3 long (a programming error, not a data error).
    pub fn from_dense(v: &[f32]) -> Self {
        assert_eq!(v.len(), GRID * GRID * GRID, "SparseGrid::from_dense: not a 32^3 grid");
        Self { occupied: v.iter().enumerate().filter(|(_, &x)| x > 0.5).map(|(i, _)| i as u32).collect() }
    }

    /// The dense `[32^3]` grid.
    pub fn to_dense(&self) -> Vec<f32> {
        let mut v = vec![0.0; GRID * GRID * GRID];
        for &i in &self.occupied {
            v[i as usize] = 1.0;
        }
        v
    }

    /// Stacks grids into the dense network input `[B, 1, 32, 32, 32]`.
    pub fn batch_tensor(grids: &[SparseGrid], dev: &Device) -> Result<Tensor> {
        let mut v = Vec::with_capacity(grids.len() * GRID * GRID * GRID);
        for g in grids {
            v.extend(g.to_dense());
        }
        Tensor::from_vec(v, (grids.len(), 1, GRID, GRID, GRID), dev)
    }
}

fn elu(x: f32) -> f32 {
    if x >= 0.0 {
        x
    } else {
        x.exp() - 1.0
    }
}

/// The encoder's weights rearranged for the sparse path.
#[derive(Debug, Clone)]
pub struct SparseEncoder {
    /// `[25 (a, b) kernel rows][32 x-window patterns][32 co]`: conv1 row sums.
    t1: Vec<[f32; C]>,
    b1: [f32; C],
    base1: [f32; C],
    /// `[27 taps][32 ci][32 co]`.
    w2: Vec<[[f32; C]; C]>,
    const2: [f32; C],
    fc: candle_nn::Linear,
    /// Grids per FC matmul (bounds memory).
    pub chunk: usize,
}

/// Per-thread scratch: conv1 sums, reached flags, conv2 input deltas and reached cells.
struct Scratch {
    rows: Vec<u32>,
    acc1: Vec<[f32; C]>,
    touched: Vec<bool>,
    delta: Vec<[f32; C]>,
    active: Vec<bool>,
    out2: Vec<[f32; C]>,
}

impl Scratch {
    fn new() -> Self {
        Self {
            rows: vec![0; GRID * GRID],
            acc1: vec![[0.0; C]; 2 * O1 * O1],
            touched: vec![false; 2 * O1 * O1],
            delta: vec![[0.0; C]; P1 * P1 * P1],
            active: vec![false; P1 * P1 * P1],
            out2: vec![[0.0; C]; O2 * O2 * O2],
        }
    }
}

impl SparseEncoder {
    /// Rearranges the weights of a trained trunk (copies; later training does not show here).
    pub fn new(trunk: &ConvTrunk) -> Result<Self> {
        let w1v: Vec<f32> = trunk.conv1.weight().squeeze(1)?.flatten_from(1)?.t()?.contiguous()?.flatten_all()?.to_vec1()?; // [125, 32]
        // t1[(a * 5 + b) * 32 + pattern] = sum of w1[a, b, c] over the set bits c of pattern.
        let mut t1 = vec![[0f32; C]; 25 * 32];
        for ab in 0..25 {
            for pat in 0..32usize {
                for c in 0..5 {
                    if pat >> c & 1 == 1 {
                        let w = &w1v[(ab * 5 + c) * C..(ab * 5 + c + 1) * C];
                        for k in 0..C {
                            t1[ab * 32 + pat][k] += w[k];
                        }
                    }
                }
            }
        }
        let b1: [f32; C] = trunk.conv1.bias().to_vec1::<f32>()?.try_into().expect("32 channels");
        let base1 = b1.map(elu);
        // W2[co, ci, tap] -> [tap, ci, co]
        let w2v: Vec<f32> = trunk.conv2.weight().flatten_from(2)?.permute((2, 1, 0))?.contiguous()?.flatten_all()?.to_vec1()?;
        let mut w2 = vec![[[0f32; C]; C]; 27];
        for (t, wt) in w2.iter_mut().enumerate() {
            for (ci, row) in wt.iter_mut().enumerate() {
                row.copy_from_slice(&w2v[(t * C + ci) * C..(t * C + ci + 1) * C]);
            }
        }
        let mut const2: [f32; C] = trunk.conv2.bias().to_vec1::<f32>()?.try_into().expect("32 channels");
        for wt in &w2 {
            for (ci, row) in wt.iter().enumerate() {
                for co in 0..C {
                    const2[co] += row[co] * base1[ci];
                }
            }
        }
        Ok(Self { t1, b1, base1, w2, const2, fc: trunk.fc.clone(), chunk: 256 })
    }

    /// Features `[B, 128]` of binary grids.
    pub fn encode(&self, grids: &[SparseGrid]) -> Result<Tensor> {
        let dev = self.fc.weight().device().clone();
        let mut out = Vec::new();
        for chunk in grids.chunks(self.chunk.max(1)) {
            let mut flat = vec![0f32; chunk.len() * TRUNK_FLAT];
            flat.par_chunks_mut(TRUNK_FLAT)
                .zip(chunk.par_iter())
                .for_each_init(Scratch::new, |s, (feat, g)| self.encode_one(g, s, feat));
            out.push(self.fc.forward(&Tensor::from_vec(flat, (chunk.len(), TRUNK_FLAT), &dev)?)?);
        }
        if out.is_empty() {
            return Tensor::zeros((0, FEATURES), candle_core::DType::F32, &dev);
        }
        Tensor::cat(&out, 0)
    }

    /// Runtime dispatch to an AVX2 + FMA build of the kernel where the CPU has it.
    fn encode_one(&self, g: &SparseGrid, s: &mut Scratch, feat: &mut [f32]) {
        #[cfg(target_arch = "x86_64")]
        {
            if is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") {
                // SAFETY: the features were just detected.
                unsafe { self.encode_one_fma(g, s, feat) };
                return;
            }
        }
        self.encode_one_generic::<false>(g, s, feat)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn encode_one_fma(&self, g: &SparseGrid, s: &mut Scratch, feat: &mut [f32]) {
        self.encode_one_generic::<true>(g, s, feat)
    }

    #[inline(always)]
    fn encode_one_generic<const FMA: bool>(&self, g: &SparseGrid, s: &mut Scratch, feat: &mut [f32]) {
        // conv1 + pool1, one slab of two output z-planes at a time (200 kB, cache-resident):
        // scatter kernel copies from occupied voxels (pre-bias sums), pool the raw sums, then
        // bias + ELU; keep the delta from ELU(b1) of reached cells.
        // Occupancy as one 32-bit mask per (z, y) row of x.
        s.rows.fill(0);
        for &v in &g.occupied {
            let v = v as usize;
            s.rows[v / GRID] |= 1 << (v % GRID);
        }
        for pz in 0..P1 {
            s.acc1.fill([0.0; C]);
            s.touched.fill(false);
            for dz in 0..2 {
                let oz = 2 * pz + dz;
                for oy in 0..O1 {
                    let row = (dz * O1 + oy) * O1;
                    for a in 0..5 {
                        for bt in 0..5 {
                            let m = s.rows[(oz + a) * GRID + oy + bt];
                            if m == 0 {
                                continue;
                            }
                            // Outputs whose 5-voxel x-window holds an occupied voxel; each adds
                            // the precomputed sum of the kernel row over that window pattern.
                            let mut reach = (m | m >> 1 | m >> 2 | m >> 3 | m >> 4) & ((1 << O1) - 1);
                            let table = &self.t1[(a * 5 + bt) * 32..(a * 5 + bt + 1) * 32];
                            while reach != 0 {
                                let ox = reach.trailing_zeros() as usize;
                                reach &= reach - 1;
                                add(&mut s.acc1[row + ox], &table[((m >> ox) & 31) as usize]);
                                s.touched[row + ox] = true;
                            }
                        }
                    }
                }
            }
            for py in 0..P1 {
                for px in 0..P1 {
                    let cell = (pz * P1 + py) * P1 + px;
                    let kid = |k: usize| (((k >> 2) * O1 + 2 * py + ((k >> 1) & 1)) * O1) + 2 * px + (k & 1);
                    let any = (0..8).any(|k| s.touched[kid(k)]);
                    s.active[cell] = any;
                    if any {
                        let mut m = [f32::NEG_INFINITY; C];
                        for k in 0..8 {
                            max_into(&mut m, &s.acc1[kid(k)]);
                        }
                        for k in 0..C {
                            s.delta[cell][k] = elu(m[k] + self.b1[k]) - self.base1[k];
                        }
                    }
                }
            }
        }
        // conv2 = constant + contributions of reached cells in each window.
        for oz in 0..O2 {
            for oy in 0..O2 {
                for ox in 0..O2 {
                    // Two accumulators: twice the independent FMA chains in flight.
                    let mut acc = self.const2;
                    let mut acc_odd = [0f32; C];
                    for a in 0..3 {
                        for b in 0..3 {
                            for c in 0..3 {
                                let p = ((oz + a) * P1 + oy + b) * P1 + ox + c;
                                if s.active[p] {
                                    matvec_acc::<FMA>(&mut acc, &mut acc_odd, &s.delta[p], &self.w2[(a * 3 + b) * 3 + c]);
                                }
                            }
                        }
                    }
                    add(&mut acc, &acc_odd);
                    s.out2[(oz * O2 + oy) * O2 + ox] = acc;
                }
            }
        }
        // ELU then 2x2x2 max pool, written channel-first like the dense flatten.
        for z in 0..P2 {
            for y in 0..P2 {
                for x in 0..P2 {
                    let cell = (z * P2 + y) * P2 + x;
                    let mut m = [f32::NEG_INFINITY; C];
                    for k in 0..8 {
                        let o = ((2 * z + (k >> 2)) * O2 + 2 * y + ((k >> 1) & 1)) * O2 + 2 * x + (k & 1);
                        max_into(&mut m, &s.out2[o]);
                    }
                    for ch in 0..C {
                        feat[ch * P2 * P2 * P2 + cell] = elu(m[ch]);
                    }
                }
            }
        }
    }
}

#[inline(always)]
fn add(dst: &mut [f32; C], src: &[f32; C]) {
    for k in 0..C {
        dst[k] += src[k];
    }
}

#[inline(always)]
fn max_into(dst: &mut [f32; C], src: &[f32; C]) {
    for k in 0..C {
        dst[k] = dst[k].max(src[k]);
    }
}

/// `even + odd += W^T x` for a 32x32 block `w[ci][co]`, even input channels into `even`.
#[inline(always)]
fn matvec_acc<const FMA: bool>(even: &mut [f32; C], odd: &mut [f32; C], x: &[f32; C], w: &[[f32; C]; C]) {
    for ci in (0..C).step_by(2) {
        let (x0, x1) = (x[ci], x[ci + 1]);
        let (r0, r1) = (&w[ci], &w[ci + 1]);
        for co in 0..C {
            if FMA {
                even[co] = x0.mul_add(r0[co], even[co]);
                odd[co] = x1.mul_add(r1[co], odd[co]);
            } else {
                even[co] += x0 * r0[co];
                odd[co] += x1 * r1[co];
            }
        }
    }
}

/// Random binary grids for tests and benchmarks: a few solid boxes, roughly `fill` of the
/// voxels occupied (surface shells of boxes, like a partial single-view observation).
pub fn random_grids(n: usize, fill: f64, seed: u64) -> Vec<SparseGrid> {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let target = (fill * (GRID * GRID * GRID) as f64) as usize;
    (0..n)
        .map(|_| {
            let mut occ = vec![false; GRID * GRID * GRID];
            let mut count = 0;
            let mut tries = 0;
            while count < target && tries < 50 {
                tries += 1;
                let s = [rng.gen_range(4..14), rng.gen_range(4..14), rng.gen_range(4..14)];
                let lo = [rng.gen_range(0..GRID - s[0]), rng.gen_range(0..GRID - s[1]), rng.gen_range(0..GRID - s[2])];
                for z in lo[0]..lo[0] + s[0] {
                    for y in lo[1]..lo[1] + s[1] {
                        for x in lo[2]..lo[2] + s[2] {
                            // Shell only: the camera sees surfaces.
                            let edge = z == lo[0] || y == lo[1] || x == lo[2] || z == lo[0] + s[0] - 1 || y == lo[1] + s[1] - 1 || x == lo[2] + s[2] - 1;
                            let i = (z * GRID + y) * GRID + x;
                            if edge && !occ[i] && count < target {
                                occ[i] = true;
                                count += 1;
                            }
                        }
                    }
                }
            }
            SparseGrid { occupied: (0..occ.len()).filter(|&i| occ[i]).map(|i| i as u32).collect() }
        })
        .collect()
}
