//! `x W^T` with AVX-512 to the bits of candle's (gemm's AVX2) product, for the shapes where
//! gemm computes every output as one chain of fused multiply-adds: starting from +0, over the
//! inner index in ascending order, the result stored as it is. That is gemm's main path when
//! the inner size is at most 512 (its depth block is never smaller, so the sum is one block)
//! and no special path takes the shape (small outputs go to dot-product kernels that split the
//! sum across lanes, two or fewer terms to an outer product, one row or column to gemv):
//! [`chain_applies`]. Such a sum does not depend on how the output is tiled, so a kernel with
//! wider registers gives the same bits; gemm's own AVX-512 kernels do not, since they cut sums
//! longer than 512 terms into other blocks (results/speed/simd/summary.md).
//!
//! Tests pin both halves on the machine that runs them: candle's product equals the scalar
//! chain on every applicable shape tried, and so does this kernel.
use rayon::prelude::*;

/// Longest inner size gemm always sums in one block (its smallest depth block).
pub const MAX_CHAIN: usize = 512;

/// Whether candle's product of `[m, k] x [k, n]` (both operands in the layouts of
/// `x.matmul(w.t())`) is one fused multiply-add chain per output: see the module's note.
pub fn chain_applies(m: usize, n: usize, k: usize) -> bool {
    k > 2 && k <= MAX_CHAIN && m > 1 && n > 1 && m * n > 16 * 16
}

/// Whether this CPU runs the AVX-512 kernel (and the crate allows it; see
/// [`crate::sparse_trunk`]'s switch, which this kernel follows).
pub fn available() -> bool {
    crate::sparse_trunk::has_avx512()
}

/// The chain product by the scalar reference: `out[i][j] = fma(x[i][k-1], wt[k-1][j], ...
/// fma(x[i][0], wt[0][j], +0))` for `x [m, k]` and `wt [k, n]`, both row-major.
pub fn chain_reference(x: &[f32], wt: &[f32], m: usize, n: usize, k: usize) -> Vec<f32> {
    let mut out = vec![0f32; m * n];
    for i in 0..m {
        for j in 0..n {
            let mut acc = 0f32;
            for p in 0..k {
                acc = x[i * k + p].mul_add(wt[p * n + j], acc);
            }
            out[i * n + j] = acc;
        }
    }
    out
}

/// Rows of one parallel task.
const TASK_ROWS: usize = 64;

/// What is stored of each output.
#[derive(Clone, Copy)]
pub enum Store<'a> {
    /// The sum itself.
    Sum,
    /// `max(sum + bias[j], 0)` for column `j`: a layer's bias and ReLU, added to the f32 sum
    /// as a separate pass would add them.
    BiasRelu(&'a [f32]),
}

/// The chain product with the AVX-512 kernel, rows in parallel, each output stored as `store`
/// says; `None` where the CPU lacks the kernel.
pub fn chain_product(x: &[f32], wt: &[f32], m: usize, n: usize, k: usize, store: Store<'_>) -> Option<Vec<f32>> {
    if !available() {
        return None;
    }
    assert!(x.len() == m * k && wt.len() == k * n, "chain_product: [{m}, {k}] x [{k}, {n}] with {} and {} values", x.len(), wt.len());
    if let Store::BiasRelu(b) = store {
        assert_eq!(b.len(), n, "chain_product: a bias of {} for {n} columns", b.len());
    }
    let mut out: Vec<f32> = Vec::with_capacity(m * n);
    // Every output is written once by the kernel before the length is set (no zeroing pass).
    out.spare_capacity_mut()[..m * n].par_chunks_mut(TASK_ROWS * n).zip(x.par_chunks(TASK_ROWS * k)).for_each(|(o, x)| {
        let rows = o.len() / n;
        // SAFETY: `available()` checked the CPU; `x` is rows x k, `wt` k x n, `o` rows x n.
        unsafe { avx512::rows(x, wt, o.as_mut_ptr() as *mut f32, rows, n, k, store) };
    });
    // SAFETY: the chunks cover all m x n outputs and the kernel wrote each.
    unsafe { out.set_len(m * n) };
    Some(out)
}

#[cfg(target_arch = "x86_64")]
mod avx512 {
    use super::Store;
    use std::arch::x86_64::*;

    /// Output rows a block computes at once.
    const R: usize = 8;

    /// `out [rows, n] = x [rows, k] wt [k, n]`, one FMA chain per output in ascending k.
    #[target_feature(enable = "avx512f,avx512vl,fma")]
    pub unsafe fn rows(x: &[f32], wt: &[f32], out: *mut f32, rows: usize, n: usize, k: usize, store: Store<'_>) {
        let mut i = 0;
        while i + R <= rows {
            block::<R>(x, wt, out, i, n, k, store);
            i += R;
        }
        while i < rows {
            block::<1>(x, wt, out, i, n, k, store);
            i += 1;
        }
    }

    /// Stores an accumulator of columns `j..j + 16` (those of `mask`) at `dst`.
    #[target_feature(enable = "avx512f,avx512vl,fma")]
    unsafe fn put(dst: *mut f32, acc: __m512, j: usize, mask: __mmask16, store: Store<'_>) {
        let v = match store {
            Store::Sum => acc,
            // max(0, v) keeps v when both are zeros, as the scalar pass's f32::max does.
            Store::BiasRelu(b) => _mm512_max_ps(_mm512_setzero_ps(), _mm512_add_ps(acc, _mm512_maskz_loadu_ps(mask, b.as_ptr().add(j)))),
        };
        _mm512_mask_storeu_ps(dst, mask, v);
    }

    /// Rows `i..i + B` over every column: 32 columns (two registers) at a time, then 16,
    /// then a masked tail.
    #[target_feature(enable = "avx512f,avx512vl,fma")]
    unsafe fn block<const B: usize>(x: &[f32], wt: &[f32], out: *mut f32, i: usize, n: usize, k: usize, store: Store<'_>) {
        let xp = x.as_ptr().add(i * k);
        let wp = wt.as_ptr();
        let op = out.add(i * n);
        let mut j = 0;
        while j + 32 <= n {
            let mut acc = [[_mm512_setzero_ps(); 2]; B];
            for p in 0..k {
                let w0 = _mm512_loadu_ps(wp.add(p * n + j));
                let w1 = _mm512_loadu_ps(wp.add(p * n + j + 16));
                for (r, a) in acc.iter_mut().enumerate() {
                    let xv = _mm512_set1_ps(*xp.add(r * k + p));
                    a[0] = _mm512_fmadd_ps(xv, w0, a[0]);
                    a[1] = _mm512_fmadd_ps(xv, w1, a[1]);
                }
            }
            for (r, a) in acc.iter().enumerate() {
                put(op.add(r * n + j), a[0], j, 0xffff, store);
                put(op.add(r * n + j + 16), a[1], j + 16, 0xffff, store);
            }
            j += 32;
        }
        while j < n {
            let left = n - j;
            let mask: __mmask16 = if left >= 16 { 0xffff } else { ((1u32 << left) - 1) as u16 };
            let mut acc = [_mm512_setzero_ps(); B];
            for p in 0..k {
                let w = _mm512_maskz_loadu_ps(mask, wp.add(p * n + j));
                for (r, a) in acc.iter_mut().enumerate() {
                    *a = _mm512_fmadd_ps(_mm512_set1_ps(*xp.add(r * k + p)), w, *a);
                }
            }
            for (r, a) in acc.iter().enumerate() {
                put(op.add(r * n + j), *a, j, mask, store);
            }
            j += 16;
        }
    }
}

#[cfg(not(target_arch = "x86_64"))]
mod avx512 {
    pub unsafe fn rows(_: &[f32], _: &[f32], _: *mut f32, _: usize, _: usize, _: usize, _: super::Store<'_>) {
        unreachable!("no AVX-512 off x86-64")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::{Device, Tensor};
    use rand::{Rng, SeedableRng};

    fn values(len: usize, seed: u64) -> Vec<f32> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        // Mixed signs and magnitudes (and some exact zeros, as after a ReLU), so a sum in
        // another order shows in the last bits.
        (0..len).map(|_| if rng.gen_bool(0.2) { 0.0 } else { rng.gen_range(-1.0f32..1.0) * 10f32.powi(rng.gen_range(-3..3)) }).collect()
    }

    /// Shapes of 6gn's and g2n2's layers (inner sizes 3 to 512, 64 to 256 outputs) and
    /// ragged ones (tails of rows and columns).
    const SHAPES: [(usize, usize, usize); 10] =
        [(700, 64, 8), (513, 64, 64), (97, 128, 64), (300, 128, 131), (64, 256, 128), (33, 256, 259), (40, 512, 256), (7, 1024, 512), (45, 70, 37), (17, 19, 3)];

    fn candle(x: &[f32], wt: &[f32], m: usize, n: usize, k: usize) -> Vec<f32> {
        let dev = Device::Cpu;
        // As a layer computes it: x [m, k] times the transpose of a weight [n, k].
        let w: Vec<f32> = (0..n).flat_map(|j| (0..k).map(move |p| wt[p * n + j])).collect();
        let xt = Tensor::from_vec(x.to_vec(), (m, k), &dev).unwrap();
        let wt = Tensor::from_vec(w, (n, k), &dev).unwrap().t().unwrap();
        xt.matmul(&wt).unwrap().flatten_all().unwrap().to_vec1::<f32>().unwrap()
    }

    #[test]
    fn candles_product_is_the_fma_chain_where_it_applies() {
        for (s, &(m, n, k)) in SHAPES.iter().enumerate() {
            assert!(chain_applies(m, n, k), "{m} x {n} x {k}");
            let (x, wt) = (values(m * k, s as u64), values(k * n, 100 + s as u64));
            let bits = |v: Vec<f32>| v.into_iter().map(f32::to_bits).collect::<Vec<_>>();
            assert_eq!(bits(candle(&x, &wt, m, n, k)), bits(chain_reference(&x, &wt, m, n, k)), "candle's product of {m} x {n} x {k} is not the chain");
        }
        // The backward's layout: a gradient [m, k] times a weight [k, n] as stored (row-major).
        for (s, &(m, n, k)) in SHAPES.iter().enumerate() {
            let (g, w) = (values(m * k, 50 + s as u64), values(k * n, 150 + s as u64));
            let dev = Device::Cpu;
            let ours = Tensor::from_vec(g.clone(), (m, k), &dev).unwrap().matmul(&Tensor::from_vec(w.clone(), (k, n), &dev).unwrap()).unwrap();
            let bits = |v: Vec<f32>| v.into_iter().map(f32::to_bits).collect::<Vec<_>>();
            assert_eq!(bits(ours.flatten_all().unwrap().to_vec1::<f32>().unwrap()), bits(chain_reference(&g, &w, m, n, k)), "candle's g w of {m} x {n} x {k} is not the chain");
        }
        assert!(!chain_applies(8, 8, 64) && !chain_applies(100, 64, 513) && !chain_applies(100, 1, 64) && !chain_applies(100, 64, 2));
    }

    #[test]
    fn the_avx512_kernel_is_the_fma_chain() {
        if !available() {
            eprintln!("no AVX-512 here: the kernel is not used, nothing to compare");
            return;
        }
        for (s, &(m, n, k)) in SHAPES.iter().enumerate() {
            let (x, wt) = (values(m * k, 7 + s as u64), values(k * n, 200 + s as u64));
            let ours = chain_product(&x, &wt, m, n, k, Store::Sum).unwrap();
            let bits = |v: &[f32]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&ours), bits(&chain_reference(&x, &wt, m, n, k)), "{m} x {n} x {k}");
        }
    }
}
