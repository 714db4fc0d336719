//! Fused CPU ops for PointNet++'s shared MLPs, each with its own backward: composed from candle
//! ops, a layer's bias add, ReLU and channel-wise max pooling took several passes over the
//! biggest tensors of the network (a level-2 activation of a batch of 16 is 16 x 32 x 128 x 256
//! floats), and the bias gradient was a scalar column sum (candle's `sum` over the first
//! dimension): `perf` put 20% of a 6gn training step in that sum and ~30% in elementwise
//! passes, against ~33% in the matrix products.
//! - [`linear_relu`]: `relu(x W^T + b)`; backward: one pass for the ReLU mask and one column
//!   sum for the bias; with a loaded weight (no variable), no weight gradient (candle's matmul
//!   computes one for any operand, a second product as large as the forward's).
//! - [`group_max`]: the maximum over the middle axis of `[G, K, C]`, and [`segment_max`] over
//!   segments of rows of any lengths; backward: each gradient goes to the first member that
//!   holds the maximum.
//!
//! Values are bit-identical to the composed ops' (the same additions in the same order); the
//! gradients equal theirs up to summation order, except at ties of the maximum, where candle
//! gives each tied member the gradient and these ops give it to the first (after a ReLU, ties
//! are members clamped to zero, whose gradient the ReLU zeroes anyway). Only contiguous `f32`
//! tensors take the fused path; other dtypes take the composed ops (the tests' reference).
use candle_core::{CpuStorage, CustomOp1, CustomOp2, DType, Layout, Result, Shape, Tensor};
use candle_nn::Linear;
use rayon::prelude::*;

/// The contiguous `f32` data of a custom op's argument; `op` names the op in the error.
pub(crate) fn f32_slice<'a>(s: &'a CpuStorage, l: &Layout, op: &str) -> Result<&'a [f32]> {
    match (s, l.contiguous_offsets()) {
        (CpuStorage::F32(v), Some((a, b))) => Ok(&v[a..b]),
        _ => candle_core::bail!("{op}: contiguous f32 tensors only"),
    }
}

/// Rows per parallel task: large enough that a task outweighs its scheduling.
const ROWS_PER_TASK: usize = 256;

/// `relu(x W^T + b)` for `x [R, I]` and a linear layer with a bias (`W [O, I]`, `b [O]`).
pub fn linear_relu(x: &Tensor, lin: &Linear) -> Result<Tensor> {
    let Some(b) = lin.bias() else { candle_core::bail!("linear_relu: the layer has no bias") };
    if x.dtype() != DType::F32 || x.rank() != 2 {
        return candle_core::Module::forward(lin, x)?.relu();
    }
    let wt = lin.weight().t()?;
    // A loaded weight (inference: 6gn's refinement takes the gradient to the grasp through
    // every layer) needs no gradient of its own; candle's matmul would compute it anyway, as
    // costly as the forward product. Trained weights are variables and keep candle's matmul.
    let y = if lin.weight().is_variable() { x.matmul(&wt)? } else { x.apply_op2(&wt, MatmulInputGradOnly)? };
    y.contiguous()?.apply_op2(&b.contiguous()?, BiasRelu)
}

/// A loaded layer's weights as the chain kernel reads them ([`crate::chain_matmul`]): its
/// weight transposed (row-major `[I, O]`) and its bias, kept beside the layer so that no pass
/// transposes them again.
#[derive(Debug, Clone)]
pub struct FrozenLinear {
    /// The weight `[O, I]` (the tensor, for candle's product, and its values).
    w: Tensor,
    wf: std::sync::Arc<Vec<f32>>,
    wt: std::sync::Arc<Vec<f32>>,
    b: std::sync::Arc<Vec<f32>>,
}

impl FrozenLinear {
    /// The layer's, if its weight is no variable (loaded weights) and it has an `f32` bias;
    /// None for a trained layer, which keeps candle's ops.
    pub fn of(lin: &Linear) -> Result<Option<FrozenLinear>> {
        let (w, Some(b)) = (lin.weight(), lin.bias()) else { return Ok(None) };
        if w.is_variable() || b.is_variable() || w.dtype() != DType::F32 || w.rank() != 2 {
            return Ok(None);
        }
        let (wf, wt) = (w.flatten_all()?.to_vec1::<f32>()?, w.t()?.contiguous()?.flatten_all()?.to_vec1::<f32>()?);
        Ok(Some(FrozenLinear { w: w.clone(), wf: std::sync::Arc::new(wf), wt: std::sync::Arc::new(wt), b: std::sync::Arc::new(b.to_vec1::<f32>()?) }))
    }
}

/// [`linear_relu`] of a loaded layer: where the CPU has AVX-512 and gemm sums each output as
/// one chain ([`crate::chain_matmul::chain_applies`]), the chain kernel computes product, bias
/// and ReLU in one pass to the same bits, and the input's gradient the same way; otherwise
/// [`linear_relu`].
pub fn frozen_linear_relu(x: &Tensor, frozen: &FrozenLinear, lin: &Linear) -> Result<Tensor> {
    use crate::chain_matmul::{available, chain_applies};
    let (o, i) = frozen.w.dims2()?;
    let applies = x.dtype() == DType::F32 && x.rank() == 2 && x.dim(1)? == i && chain_applies(x.dim(0)?, o, i) && available();
    if !applies {
        return linear_relu(x, lin);
    }
    x.contiguous()?.apply_op1(ChainLinearRelu(frozen.clone()))
}

/// `relu(x W^T + b)` by the chain kernel; backward: the input's gradient, `(g * (out > 0)) W`.
struct ChainLinearRelu(FrozenLinear);

impl CustomOp1 for ChainLinearRelu {
    fn name(&self) -> &'static str {
        "chain-linear-relu"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let x = f32_slice(s, l, "chain-linear-relu")?;
        let ((m, k), (n, _)) = (l.shape().dims2()?, self.0.w.dims2()?);
        match crate::chain_matmul::chain_product(x, &self.0.wt, m, n, k, crate::chain_matmul::Store::BiasRelu(&self.0.b)) {
            Some(out) => Ok((CpuStorage::F32(out), Shape::from((m, n)))),
            None => candle_core::bail!("chain-linear-relu: this CPU has no AVX-512"),
        }
    }

    fn bwd(&self, _x: &Tensor, res: &Tensor, grad: &Tensor) -> Result<Option<Tensor>> {
        let g = res.apply_op2_no_bwd(&grad.contiguous()?, &ReluMask)?;
        // The product candle's backward takes through linear_relu's ops: grad W, with W's own
        // layout; the chain kernel where it gives gemm's bits.
        let ((m, n), (_, k)) = (g.dims2()?, self.0.w.dims2()?);
        if crate::chain_matmul::chain_applies(m, k, n) {
            let gs = g.flatten_all()?.to_vec1::<f32>()?;
            if let Some(out) = crate::chain_matmul::chain_product(&gs, &self.0.wf, m, k, n, crate::chain_matmul::Store::Sum) {
                return Tensor::from_vec(out, (m, k), g.device()).map(Some);
            }
        }
        g.matmul(&self.0.w).map(Some)
    }
}

/// `x w` for 2-d `x` and a `w` that is no variable: the product candle's matmul computes (the
/// same storage call, so the same bits); backward: the input's gradient alone, as candle
/// computes it (`grad w^T`).
struct MatmulInputGradOnly;

impl CustomOp2 for MatmulInputGradOnly {
    fn name(&self) -> &'static str {
        "matmul-input-grad-only"
    }

    fn cpu_fwd(&self, s1: &CpuStorage, l1: &Layout, s2: &CpuStorage, l2: &Layout) -> Result<(CpuStorage, Shape)> {
        use candle_core::backend::BackendStorage;
        let ((m, k), (k2, n)) = (l1.shape().dims2()?, l2.shape().dims2()?);
        if k != k2 {
            candle_core::bail!("matmul-input-grad-only: [{m}, {k}] x [{k2}, {n}]");
        }
        Ok((s1.matmul(s2, (1, m, n, k), l1, l2)?, Shape::from((m, n))))
    }

    fn bwd(&self, _x: &Tensor, w: &Tensor, _res: &Tensor, grad: &Tensor) -> Result<(Option<Tensor>, Option<Tensor>)> {
        Ok((Some(grad.matmul(&w.t()?)?), None))
    }
}

/// `relu(y + b)` row by row; backward `g * (out > 0)` and its column sum.
struct BiasRelu;

impl CustomOp2 for BiasRelu {
    fn name(&self) -> &'static str {
        "bias-relu"
    }

    fn cpu_fwd(&self, s1: &CpuStorage, l1: &Layout, s2: &CpuStorage, l2: &Layout) -> Result<(CpuStorage, Shape)> {
        let (y, b) = (f32_slice(s1, l1, "bias-relu")?, f32_slice(s2, l2, "bias-relu")?);
        let c = b.len();
        let mut out = vec![0f32; y.len()];
        out.par_chunks_mut(c * ROWS_PER_TASK).zip(y.par_chunks(c * ROWS_PER_TASK)).for_each(|(o, y)| {
            for (o, y) in o.chunks_exact_mut(c).zip(y.chunks_exact(c)) {
                for k in 0..c {
                    o[k] = (y[k] + b[k]).max(0.0);
                }
            }
        });
        Ok((CpuStorage::F32(out), l1.shape().clone()))
    }

    fn bwd(&self, _y: &Tensor, _b: &Tensor, res: &Tensor, grad: &Tensor) -> Result<(Option<Tensor>, Option<Tensor>)> {
        let g = res.apply_op2_no_bwd(&grad.contiguous()?, &ReluMask)?;
        let db = g.apply_op1_no_bwd(&ColumnSum)?;
        Ok((Some(g), Some(db)))
    }
}

/// `grad * (out > 0)` (no second derivative).
struct ReluMask;

impl CustomOp2 for ReluMask {
    fn name(&self) -> &'static str {
        "relu-mask"
    }

    fn cpu_fwd(&self, s1: &CpuStorage, l1: &Layout, s2: &CpuStorage, l2: &Layout) -> Result<(CpuStorage, Shape)> {
        let (out, g) = (f32_slice(s1, l1, "relu-mask")?, f32_slice(s2, l2, "relu-mask")?);
        let mut m = vec![0f32; g.len()];
        m.par_chunks_mut(1 << 16).zip(out.par_chunks(1 << 16).zip(g.par_chunks(1 << 16))).for_each(|(m, (o, g))| {
            for k in 0..m.len() {
                m[k] = if o[k] > 0.0 { g[k] } else { 0.0 };
            }
        });
        Ok((CpuStorage::F32(m), l2.shape().clone()))
    }
}

/// Sum over the rows of `[R, C]`: `[C]` (no second derivative).
struct ColumnSum;

impl CustomOp1 for ColumnSum {
    fn name(&self) -> &'static str {
        "column-sum"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let g = f32_slice(s, l, "column-sum")?;
        let (r, c) = l.shape().dims2()?;
        let part = |rows: &[f32]| {
            let mut acc = vec![0f32; c];
            for row in rows.chunks_exact(c) {
                for k in 0..c {
                    acc[k] += row[k];
                }
            }
            acc
        };
        // Partial sums of fixed blocks of rows, added in order: the same bits for any number
        // of threads (a rayon `reduce` groups them as the work happens to be stolen).
        let parts: Vec<Vec<f32>> = g.par_chunks(c * ROWS_PER_TASK).map(part).collect();
        let mut sums = vec![0f32; c];
        for p in parts {
            sums.iter_mut().zip(p).for_each(|(a, b)| *a += b);
        }
        debug_assert_eq!(g.len(), r * c);
        Ok((CpuStorage::F32(sums), Shape::from(c)))
    }
}

/// The maximum over the middle axis of `x [G, K, C]`: `[G, C]`.
pub fn group_max(x: &Tensor) -> Result<Tensor> {
    if x.dtype() != DType::F32 {
        return x.max(1);
    }
    let (g, k, c) = x.dims3()?;
    segment_max(&x.reshape((g * k, c))?, &(0..=g).map(|i| i * k).collect::<Vec<_>>())
}

/// The maximum over each segment of rows of `x [R, C]`, segment `s` being rows
/// `offsets[s]..offsets[s + 1]` (each non-empty; `offsets` starts at 0 and ends at `R`):
/// `[S, C]`. PointNet++'s groups of distinct members, of as many rows as each has.
pub fn segment_max(x: &Tensor, offsets: &[usize]) -> Result<Tensor> {
    let (r, _) = x.dims2()?;
    if offsets.first() != Some(&0) || offsets.last() != Some(&r) || offsets.windows(2).any(|w| w[1] <= w[0]) {
        candle_core::bail!("segment_max: offsets must rise from 0 to the {r} rows, no segment empty");
    }
    if x.dtype() != DType::F32 {
        let parts = offsets.windows(2).map(|w| x.narrow(0, w[0], w[1] - w[0])?.max(0)).collect::<Result<Vec<_>>>()?;
        return Tensor::stack(&parts, 0);
    }
    x.contiguous()?.apply_op1(SegmentMax { offsets: offsets.to_vec() })
}

struct SegmentMax {
    offsets: Vec<usize>,
}

impl CustomOp1 for SegmentMax {
    fn name(&self) -> &'static str {
        "segment-max"
    }

    fn cpu_fwd(&self, s: &CpuStorage, l: &Layout) -> Result<(CpuStorage, Shape)> {
        let x = f32_slice(s, l, "segment-max")?;
        let (_, c) = l.shape().dims2()?;
        let segments = self.offsets.len() - 1;
        let mut out = vec![f32::NEG_INFINITY; segments * c];
        out.par_chunks_mut(c).enumerate().for_each(|(i, o)| {
            for row in x[self.offsets[i] * c..self.offsets[i + 1] * c].chunks_exact(c) {
                for j in 0..c {
                    o[j] = o[j].max(row[j]);
                }
            }
        });
        Ok((CpuStorage::F32(out), Shape::from((segments, c))))
    }

    fn bwd(&self, arg: &Tensor, res: &Tensor, grad: &Tensor) -> Result<Option<Tensor>> {
        let (r, c) = arg.dims2()?;
        let x: Vec<f32> = arg.flatten_all()?.to_vec1()?;
        let m: Vec<f32> = res.flatten_all()?.to_vec1()?;
        let d: Vec<f32> = grad.contiguous()?.flatten_all()?.to_vec1()?;
        let mut out = vec![0f32; r * c];
        // Each segment's rows are its own slice of the output.
        let mut slices = Vec::with_capacity(self.offsets.len() - 1);
        let mut rest = out.as_mut_slice();
        for w in self.offsets.windows(2) {
            let (seg, tail) = rest.split_at_mut((w[1] - w[0]) * c);
            slices.push(seg);
            rest = tail;
        }
        slices.into_par_iter().enumerate().for_each(|(i, o)| {
            let k = self.offsets[i + 1] - self.offsets[i];
            let (x, m, d) = (&x[self.offsets[i] * c..self.offsets[i + 1] * c], &m[i * c..(i + 1) * c], &d[i * c..(i + 1) * c]);
            for j in 0..c {
                if let Some(row) = (0..k).find(|&row| x[row * c + j] == m[j]) {
                    o[row * c + j] = d[j];
                }
            }
        });
        Tensor::from_vec(out, (r, c), arg.device()).map(Some)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::{Device, Var};
    use rand::{Rng, SeedableRng};

    fn random(shape: &[usize], seed: u64) -> Tensor {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let n: usize = shape.iter().product();
        Tensor::from_vec((0..n).map(|_| rng.gen_range(-1f32..1.0)).collect::<Vec<_>>(), shape, &Device::Cpu).unwrap()
    }

    fn close(a: &Tensor, b: &Tensor, tol: f32) -> bool {
        let d = (a - b).unwrap().abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
        d <= tol
    }

    /// With a weight that is no variable (a loaded network), the values and the input's
    /// gradient are candle's matmul's to the bit (the time saved: benchmarks/graspnet_speed.rs).
    #[test]
    fn a_loaded_weight_gives_the_bits_of_candles_matmul() {
        let x = Var::from_tensor(&random(&[700, 9], 1)).unwrap();
        let lin = Linear::new(random(&[13, 9], 2), Some(random(&[13], 3)));
        assert!(!lin.weight().is_variable());
        let up = random(&[700, 13], 4);
        let ours = linear_relu(x.as_tensor(), &lin).unwrap();
        let theirs = x.as_tensor().matmul(&lin.weight().t().unwrap()).unwrap().contiguous().unwrap().apply_op2(lin.bias().unwrap(), BiasRelu).unwrap();
        let bits = |t: &Tensor| t.flatten_all().unwrap().to_vec1::<f32>().unwrap().into_iter().map(f32::to_bits).collect::<Vec<_>>();
        assert_eq!(bits(&ours), bits(&theirs), "values");
        let go = (&ours * &up).unwrap().sum_all().unwrap().backward().unwrap();
        let gt = (&theirs * &up).unwrap().sum_all().unwrap().backward().unwrap();
        assert_eq!(bits(go.get(x.as_tensor()).unwrap()), bits(gt.get(x.as_tensor()).unwrap()), "the input's gradient");
    }

    /// The chain kernel's layer gives linear_relu's bits, values and the input's gradient
    /// (where the CPU has AVX-512; elsewhere frozen_linear_relu is linear_relu).
    #[test]
    fn a_frozen_layer_gives_the_bits_of_linear_relu() {
        let bits = |t: &Tensor| t.flatten_all().unwrap().to_vec1::<f32>().unwrap().into_iter().map(f32::to_bits).collect::<Vec<_>>();
        for (s, (m, i, o)) in [(700, 9, 13), (257, 64, 128), (40, 131, 256), (33, 512, 70)].into_iter().enumerate() {
            let s = 10 * s as u64;
            let x = Var::from_tensor(&random(&[m, i], s + 1)).unwrap();
            let lin = Linear::new(random(&[o, i], s + 2), Some(random(&[o], s + 3)));
            let frozen = FrozenLinear::of(&lin).unwrap().expect("a loaded layer");
            let up = random(&[m, o], s + 4);
            let ours = frozen_linear_relu(x.as_tensor(), &frozen, &lin).unwrap();
            let theirs = linear_relu(x.as_tensor(), &lin).unwrap();
            assert!(bits(&theirs).contains(&0), "some outputs clamped by the ReLU");
            assert_eq!(bits(&ours), bits(&theirs), "values of {m} x {i} -> {o}");
            let go = (&ours * &up).unwrap().sum_all().unwrap().backward().unwrap();
            let gt = (&theirs * &up).unwrap().sum_all().unwrap().backward().unwrap();
            assert_eq!(bits(go.get(x.as_tensor()).unwrap()), bits(gt.get(x.as_tensor()).unwrap()), "the input's gradient of {m} x {i} -> {o}");
        }
        let trained = Linear::new(Var::from_tensor(&random(&[4, 3], 5)).unwrap().as_tensor().clone(), Some(random(&[4], 6)));
        assert!(FrozenLinear::of(&trained).unwrap().is_none(), "a variable keeps candle's ops");
    }

    #[test]
    fn linear_relu_equals_the_composed_ops_in_value_and_gradient() {
        let x = Var::from_tensor(&random(&[700, 9], 1)).unwrap();
        let w = Var::from_tensor(&random(&[13, 9], 2)).unwrap();
        let b = Var::from_tensor(&random(&[13], 3)).unwrap();
        let lin = Linear::new(w.as_tensor().clone(), Some(b.as_tensor().clone()));
        let up = random(&[700, 13], 4);
        let fused = linear_relu(x.as_tensor(), &lin).unwrap();
        let composed = candle_core::Module::forward(&lin, x.as_tensor()).unwrap().relu().unwrap();
        assert!(close(&fused, &composed, 0.0), "values differ");
        let gf = (&fused * &up).unwrap().sum_all().unwrap().backward().unwrap();
        let gc = (&composed * &up).unwrap().sum_all().unwrap().backward().unwrap();
        for v in [&x, &w, &b] {
            assert!(close(gf.get(v.as_tensor()).unwrap(), gc.get(v.as_tensor()).unwrap(), 1e-4));
        }
    }

    #[test]
    fn the_bias_gradient_has_the_same_bits_for_any_number_of_threads() {
        let x = random(&[5000, 4], 7);
        let b = Var::from_tensor(&random(&[6], 8)).unwrap();
        let lin = Linear::new(random(&[6, 4], 9), Some(b.as_tensor().clone()));
        let up = random(&[5000, 6], 10);
        let grad = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| {
                let y = linear_relu(&x, &lin).unwrap();
                (&y * &up).unwrap().sum_all().unwrap().backward().unwrap().get(b.as_tensor()).unwrap().to_vec1::<f32>().unwrap()
            })
        };
        let one = grad(1);
        for _ in 0..3 {
            assert_eq!(grad(4), one);
        }
    }

    #[test]
    fn group_max_equals_max_in_value_and_gradient() {
        let x = Var::from_tensor(&random(&[5, 7, 11], 5)).unwrap();
        let up = random(&[5, 11], 6);
        let fused = group_max(x.as_tensor()).unwrap();
        let composed = x.as_tensor().max(1).unwrap();
        assert!(close(&fused, &composed, 0.0));
        let gf = (&fused * &up).unwrap().sum_all().unwrap().backward().unwrap();
        let gc = (&composed * &up).unwrap().sum_all().unwrap().backward().unwrap();
        assert!(close(gf.get(x.as_tensor()).unwrap(), gc.get(x.as_tensor()).unwrap(), 0.0));
    }

    #[test]
    fn segment_max_equals_max_per_segment_and_padding_changes_nothing() {
        let offsets = [0, 1, 5, 6, 13];
        let x = Var::from_tensor(&random(&[13, 9], 11)).unwrap();
        let up = random(&[4, 9], 12);
        let fused = segment_max(x.as_tensor(), &offsets).unwrap();
        let parts: Vec<Tensor> = offsets.windows(2).map(|w| x.as_tensor().narrow(0, w[0], w[1] - w[0]).unwrap().max(0).unwrap()).collect();
        let composed = Tensor::stack(&parts, 0).unwrap();
        assert!(close(&fused, &composed, 0.0));
        let gf = (&fused * &up).unwrap().sum_all().unwrap().backward().unwrap();
        let gc = (&composed * &up).unwrap().sum_all().unwrap().backward().unwrap();
        assert!(close(gf.get(x.as_tensor()).unwrap(), gc.get(x.as_tensor()).unwrap(), 0.0));
        // PointNet++'s padding: each segment filled to 7 rows with copies of its first row,
        // as group_max sees it, gives the same maxima; the copies get no gradient.
        let rows: Vec<Tensor> = offsets
            .windows(2)
            .map(|w| {
                let seg = x.as_tensor().narrow(0, w[0], w[1] - w[0]).unwrap();
                let pad = seg.narrow(0, 0, 1).unwrap().broadcast_as((7 - (w[1] - w[0]), 9)).unwrap();
                Tensor::cat(&[&seg, &pad.contiguous().unwrap()], 0).unwrap()
            })
            .collect();
        let padded = Var::from_tensor(&Tensor::stack(&rows, 0).unwrap()).unwrap();
        let gm = group_max(padded.as_tensor()).unwrap();
        assert!(close(&gm, &fused, 0.0));
        let gp = (&gm * &up).unwrap().sum_all().unwrap().backward().unwrap();
        let gp = gp.get(padded.as_tensor()).unwrap().to_vec3::<f32>().unwrap();
        let gs = gf.get(x.as_tensor()).unwrap().to_vec2::<f32>().unwrap();
        for (s, w) in offsets.windows(2).enumerate() {
            for r in 0..7 {
                let want = if r < w[1] - w[0] { gs[w[0] + r].clone() } else { vec![0.0; 9] };
                assert_eq!(gp[s][r], want, "segment {s} row {r}");
            }
        }
        assert!(segment_max(x.as_tensor(), &[0, 4, 4, 13]).is_err(), "an empty segment");
        assert!(segment_max(x.as_tensor(), &[0, 12]).is_err(), "offsets short of the rows");
    }
}
