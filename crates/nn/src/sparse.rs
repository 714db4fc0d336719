//! Sparse binary occupancy grids and the forward-only encoder phi_v on them: the same numbers
//! as the dense [`ConvTrunk`] forward (tested to 1e-4), several times the throughput. The
//! kernels (and why they are exact) are in `sparse_trunk.rs`.
use super::layers::{ConvTrunk, FEATURES, GRID, TRUNK_FLAT};
use super::sparse_trunk::packed_weights;
use super::sparse_trunk::{Kernels, Scratch, Tape};
use candle_core::{Device, Module, Result, Tensor};
use rayon::prelude::*;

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

/// The encoder's conv weights rearranged for sparse grids, and its FC layer.
#[derive(Debug, Clone)]
pub struct SparseEncoder {
    kernels: Kernels,
    fc: candle_nn::Linear,
    /// Grids per FC matmul (bounds memory).
    pub chunk: usize,
}

impl SparseEncoder {
    /// Rearranges the weights of a trained trunk (copies; later training does not show here).
    pub fn new(trunk: &ConvTrunk) -> Result<Self> {
        let packed: Vec<f32> = packed_weights(trunk)?.to_vec1()?;
        Ok(Self { kernels: Kernels::new(&packed), fc: trunk.fc.clone(), chunk: 256 })
    }

    /// Features `[B, 128]` of binary grids.
    pub fn encode(&self, grids: &[SparseGrid]) -> Result<Tensor> {
        let dev = self.fc.weight().device().clone();
        let mut out = Vec::new();
        for chunk in grids.chunks(self.chunk.max(1)) {
            let mut flat = vec![0f32; chunk.len() * TRUNK_FLAT];
            flat.par_chunks_mut(TRUNK_FLAT).zip(chunk.par_iter()).for_each_init(|| (Scratch::new(), Tape::default()), |(s, tape), (feat, g)| self.kernels.forward(&g.occupied, tape, s, feat));
            out.push(self.fc.forward(&Tensor::from_vec(flat, (chunk.len(), TRUNK_FLAT), &dev)?)?);
        }
        if out.is_empty() {
            return Tensor::zeros((0, FEATURES), candle_core::DType::F32, &dev);
        }
        Tensor::cat(&out, 0)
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
