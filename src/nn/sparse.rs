//! Forward-only encoder phi_v that exploits sparse binary occupancy grids. Same numbers as the
//! dense [`ConvTrunk`] forward (tested to 1e-4), several times the throughput.
//!
//! Why it is exact:
//! - conv1 on a binary grid is a sum of kernel copies scattered from the occupied voxels; an
//!   output no occupied voxel reaches is exactly 0 before the bias.
//! - ELU is monotone and the bias is per channel, so `maxpool(ELU(c + b)) = ELU(maxpool(c) + b)`:
//!   pool the raw sums, then one ELU on 14^3 cells.
//! - Cells no occupied voxel reached hold the constant `ELU(b1)`. Writing the conv2 input as
//!   that constant plus a delta that is non-zero only on reached cells, conv2 = a per-channel
//!   constant (precomputed) + the scatter of `delta * W2` from reached cells: one
//!   `[reached, 32] x [32, 27 * 32]` matmul, then adds.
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
    /// `[125 taps][32]`.
    w1: Vec<f32>,
    b1: Vec<f32>,
    base1: Vec<f32>,
    /// `[32 ci, 27 taps * 32 co]`.
    w2: Tensor,
    const2: Vec<f32>,
    fc: candle_nn::Linear,
    /// Grids per matmul chunk.
    pub chunk: usize,
}

impl SparseEncoder {
    /// Rearranges the weights of a trained trunk (copies; later training does not show here).
    pub fn new(trunk: &ConvTrunk) -> Result<Self> {
        let w1 = trunk.conv1.weight().squeeze(1)?.flatten_from(1)?.t()?.contiguous()?; // [125, 32]
        let w1: Vec<f32> = w1.flatten_all()?.to_vec1()?;
        let b1: Vec<f32> = trunk.conv1.bias().to_vec1()?;
        let base1: Vec<f32> = b1.iter().map(|&b| elu(b)).collect();
        // W2[co, ci, tap] -> [ci, tap, co]
        let w2 = trunk.conv2.weight().flatten_from(2)?.permute((1, 2, 0))?.contiguous()?;
        let w2v: Vec<f32> = w2.flatten_all()?.to_vec1()?;
        let b2: Vec<f32> = trunk.conv2.bias().to_vec1()?;
        let mut const2 = b2.clone();
        for ci in 0..C {
            for tap in 0..27 {
                for co in 0..C {
                    const2[co] += w2v[(ci * 27 + tap) * C + co] * base1[ci];
                }
            }
        }
        Ok(Self {
            w1,
            b1,
            base1,
            w2: w2.reshape((C, 27 * C))?,
            const2,
            fc: trunk.fc.clone(),
            chunk: 64,
        })
    }

    /// Features `[B, 128]` of binary grids.
    pub fn encode(&self, grids: &[SparseGrid]) -> Result<Tensor> {
        let dev = self.w2.device().clone();
        let mut out = Vec::new();
        for chunk in grids.chunks(self.chunk.max(1)) {
            // conv1 + pool1 per grid: reached cells and their deltas.
            let stage1: Vec<(Vec<u16>, Vec<f32>)> = chunk
                .par_iter()
                .map_init(|| (vec![0f32; O1 * O1 * O1 * C], vec![false; O1 * O1 * O1]), |buf, g| self.conv1_pool(g, buf))
                .collect();
            let rows: usize = stage1.iter().map(|s| s.0.len()).sum();
            let mut deltas = Vec::with_capacity(rows * C);
            for s in &stage1 {
                deltas.extend_from_slice(&s.1);
            }
            let contrib: Vec<f32> = if rows > 0 {
                Tensor::from_vec(deltas, (rows, C), &dev)?.matmul(&self.w2)?.flatten_all()?.to_vec1()?
            } else {
                Vec::new()
            };
            let mut offsets = Vec::with_capacity(stage1.len());
            let mut o = 0;
            for s in &stage1 {
                offsets.push(o);
                o += s.0.len() * 27 * C;
            }
            let feats: Vec<Vec<f32>> = stage1
                .par_iter()
                .zip(offsets.par_iter())
                .map(|(s, &off)| self.conv2_pool(&s.0, &contrib[off..off + s.0.len() * 27 * C]))
                .collect();
            let flat: Vec<f32> = feats.into_iter().flatten().collect();
            out.push(Tensor::from_vec(flat, (chunk.len(), TRUNK_FLAT), &dev)?);
        }
        if out.is_empty() {
            return Tensor::zeros((0, FEATURES), candle_core::DType::F32, &dev);
        }
        self.fc.forward(&Tensor::cat(&out, 0)?)
    }

    fn conv1_pool(&self, g: &SparseGrid, (acc, touched): &mut (Vec<f32>, Vec<bool>)) -> (Vec<u16>, Vec<f32>) {
        acc.fill(0.0);
        touched.fill(false);
        for &v in &g.occupied {
            let v = v as usize;
            let (z, y, x) = (v / (GRID * GRID), (v / GRID) % GRID, v % GRID);
            for a in z.saturating_sub(O1 - 1)..=z.min(4) {
                for b in y.saturating_sub(O1 - 1)..=y.min(4) {
                    for c in x.saturating_sub(O1 - 1)..=x.min(4) {
                        let o = ((z - a) * O1 + (y - b)) * O1 + (x - c);
                        let t = (a * 5 + b) * 5 + c;
                        touched[o] = true;
                        let dst: &mut [f32] = &mut acc[o * C..o * C + C];
                        let src = &self.w1[t * C..t * C + C];
                        for k in 0..C {
                            dst[k] += src[k];
                        }
                    }
                }
            }
        }
        let mut cells = Vec::new();
        let mut deltas = Vec::new();
        for pz in 0..P1 {
            for py in 0..P1 {
                for px in 0..P1 {
                    let kids = (0..8).map(|k| (((2 * pz + (k >> 2)) * O1 + 2 * py + ((k >> 1) & 1)) * O1) + 2 * px + (k & 1));
                    if !kids.clone().any(|o| touched[o]) {
                        continue;
                    }
                    let mut m = [f32::NEG_INFINITY; C];
                    for o in kids {
                        for k in 0..C {
                            m[k] = m[k].max(acc[o * C + k]);
                        }
                    }
                    cells.push(((pz * P1 + py) * P1 + px) as u16);
                    for k in 0..C {
                        deltas.push(elu(m[k] + self.b1[k]) - self.base1[k]);
                    }
                }
            }
        }
        (cells, deltas)
    }

    fn conv2_pool(&self, cells: &[u16], contrib: &[f32]) -> Vec<f32> {
        let mut out2 = vec![0f32; O2 * O2 * O2 * C];
        for o in 0..O2 * O2 * O2 {
            out2[o * C..o * C + C].copy_from_slice(&self.const2);
        }
        for (r, &p) in cells.iter().enumerate() {
            let p = p as usize;
            let (pz, py, px) = (p / (P1 * P1), (p / P1) % P1, p % P1);
            for a in pz.saturating_sub(O2 - 1)..=pz.min(2) {
                for b in py.saturating_sub(O2 - 1)..=py.min(2) {
                    for c in px.saturating_sub(O2 - 1)..=px.min(2) {
                        let o = ((pz - a) * O2 + (py - b)) * O2 + (px - c);
                        let t = (a * 3 + b) * 3 + c;
                        let src = &contrib[(r * 27 + t) * C..(r * 27 + t) * C + C];
                        let dst = &mut out2[o * C..o * C + C];
                        for k in 0..C {
                            dst[k] += src[k];
                        }
                    }
                }
            }
        }
        // ELU then 2x2x2 max pool, written channel-first like the dense flatten.
        let mut feat = vec![0f32; TRUNK_FLAT];
        for z in 0..P2 {
            for y in 0..P2 {
                for x in 0..P2 {
                    let cell = (z * P2 + y) * P2 + x;
                    let mut m = [f32::NEG_INFINITY; C];
                    for k in 0..8 {
                        let o = ((2 * z + (k >> 2)) * O2 + 2 * y + ((k >> 1) & 1)) * O2 + 2 * x + (k & 1);
                        for ch in 0..C {
                            m[ch] = m[ch].max(out2[o * C + ch]);
                        }
                    }
                    for ch in 0..C {
                        feat[ch * P2 * P2 * P2 + cell] = elu(m[ch]);
                    }
                }
            }
        }
        feat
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
