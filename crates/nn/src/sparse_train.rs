//! The differentiable sparse trunk, the training path: conv1-ELU-pool-conv2-ELU-pool of a
//! [`ConvTrunk`] on [`SparseGrid`]s as one candle `CustomOp1` whose argument is the four conv
//! tensors packed into one vector (a `cat`, so autograd splits the gradient back onto the
//! weights). The grids are data (no gradient) and live in the op; the forward keeps a
//! tape per grid for the backward. Kernels: `sparse_trunk.rs`.
use super::layers::{ConvTrunk, TRUNK_FLAT};
use super::sparse::SparseGrid;
use super::sparse_trunk::{packed_weights, Grads, Kernels, PoolArgs, Scratch, Tape, PACKED};
use candle_core::{CpuStorage, CustomOp1, Layout, Module, Result, Shape, Tensor};
use rayon::prelude::*;
use std::sync::{Arc, Mutex};

impl ConvTrunk {
    /// Features `[B, 128]` of sparse grids, differentiable in every weight: the training path,
    /// equal to [`candle_core::Module::forward`] on the dense grids (the conv layers as this
    /// module's custom op).
    pub fn forward_sparse(&self, grids: &[SparseGrid]) -> Result<Tensor> {
        self.fc.forward(&conv_features(self, grids)?)
    }
}

/// The pooled conv features `[B, 6912]` of `grids` (what the dense path feeds to `fc`),
/// differentiable in the trunk's conv weights.
pub fn conv_features(trunk: &ConvTrunk, grids: &[SparseGrid]) -> Result<Tensor> {
    packed_weights(trunk)?.apply_op1(SparseTrunk { grids: grids.to_vec(), saved: Arc::default() })
}

/// [`conv_features`] and the pooling indices of each grid (what max-unpooling needs).
pub(crate) fn conv_features_pooled(trunk: &ConvTrunk, grids: &[SparseGrid]) -> Result<(Tensor, Vec<PoolArgs>)> {
    let saved = Arc::default();
    let feat = packed_weights(trunk)?.apply_op1(SparseTrunk { grids: grids.to_vec(), saved: Arc::clone(&saved) })?;
    let guard = saved.lock().expect("sparse trunk tapes");
    let (_, tapes) = guard.as_ref().expect("sparse trunk: forward ran");
    let pools = tapes.iter().map(Tape::pool_args).collect();
    drop(guard);
    Ok((feat, pools))
}

struct SparseTrunk {
    grids: Vec<SparseGrid>,
    /// The forward's kernels and tapes (shared with [`conv_features_pooled`]).
    saved: Arc<Mutex<Option<(Kernels, Vec<Tape>)>>>,
}

fn f32_slice<'a>(s: &'a CpuStorage, l: &Layout) -> Result<&'a [f32]> {
    super::fused::f32_slice(s, l, "sparse trunk")
}

impl CustomOp1 for SparseTrunk {
    fn name(&self) -> &'static str {
        "sparse-trunk"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let packed = f32_slice(s, l)?;
        if packed.len() != PACKED {
            candle_core::bail!("sparse trunk: {} packed weights, expected {PACKED}", packed.len());
        }
        let kernels = Kernels::new(packed);
        let b = self.grids.len();
        let mut out = vec![0f32; b * TRUNK_FLAT];
        let mut tapes = vec![Tape::default(); b];
        out.par_chunks_mut(TRUNK_FLAT).zip(tapes.par_iter_mut()).zip(self.grids.par_iter()).for_each_init(Scratch::new, |s, ((feat, tape), g)| kernels.forward(&g.occupied, tape, s, feat));
        *self.saved.lock().expect("sparse trunk tapes") = Some((kernels, tapes));
        Ok((CpuStorage::F32(out), Shape::from((b, TRUNK_FLAT))))
    }

    fn bwd(&self, arg: &Tensor, res: &Tensor, grad: &Tensor) -> Result<Option<Tensor>> {
        let feat: Vec<f32> = res.flatten_all()?.to_vec1()?;
        let gfeat: Vec<f32> = grad.contiguous()?.flatten_all()?.to_vec1()?;
        let saved = self.saved.lock().expect("sparse trunk tapes");
        let (kernels, tapes) = saved.as_ref().expect("sparse trunk: backward before forward");
        let g = feat
            .par_chunks(TRUNK_FLAT)
            .zip(gfeat.par_chunks(TRUNK_FLAT))
            .zip(tapes.par_iter())
            .fold(
                || (Grads::new(), Scratch::new()),
                |(mut g, mut s), ((f, gf), tape)| {
                    kernels.backward(tape, &mut s, f, gf, &mut g);
                    (g, s)
                },
            )
            .map(|(g, _)| g)
            .reduce(Grads::new, Grads::merged);
        Ok(Some(Tensor::from_vec(kernels.packed_grad(&g), PACKED, arg.device())?))
    }
}

#[cfg(test)]
mod tests {
    use super::super::sparse::random_grids;
    use super::super::tests::assert_grads_match;
    use super::*;
    use candle_core::{Device, Module};
    use candle_nn::VarMap;

    #[test]
    fn values_and_every_weight_gradient_equal_dense_autograd() {
        let dev = Device::Cpu;
        let vm = VarMap::new();
        let trunk = ConvTrunk::new(crate::init::SeededInit::var_builder(&vm, 11, &dev)).unwrap();
        let mut grids = random_grids(4, 0.04, 21);
        grids.push(SparseGrid::default()); // empty
        grids.push(SparseGrid { occupied: vec![0, 31, 32 * 32 * 32 - 1, (16 * 32 + 16) * 32 + 16] }); // corners, centre
        grids.extend(random_grids(2, 0.15, 22)); // dense enough to reach every cell
        let r = Tensor::randn(0f32, 1.0, (grids.len(), 128), &dev).unwrap();
        let dense = trunk.forward(&SparseGrid::batch_tensor(&grids, &dev).unwrap()).unwrap();
        let sparse = trunk.forward_sparse(&grids).unwrap();
        let diff = (&dense - &sparse).unwrap().abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
        assert!(diff < 1e-4, "max abs diff {diff}");
        let gd = (dense * &r).unwrap().sum_all().unwrap().backward().unwrap();
        let gs = (sparse * &r).unwrap().sum_all().unwrap().backward().unwrap();
        assert_grads_match(&vm, &gd, &gs, 1e-4);
    }
}
