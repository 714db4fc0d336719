//! 3D convolution, max pooling with indices, max unpooling and transposed convolution on candle
//! tensors laid out `[batch, channels, depth, height, width]`.
//!
//! candle 0.11 has none of these. Each is built from differentiable candle ops, so autograd
//! works without custom backward passes:
//! - [`conv3d`]: im2col by `index_select`, then one matmul;
//! - [`max_pool3d_2`]: argmax indices computed outside the graph (first maximum in scan order,
//!   like PyTorch), values taken with `gather`, whose backward routes the gradient to exactly
//!   one input per window;
//! - [`max_unpool3d_2`]: `index_add` of the values at those indices into a flat zero tensor
//!   (candle 0.11's `scatter_add` backward fails when the index tensor is smaller than the
//!   destination, so it is not used);
//! - [`conv_transpose3d`]: one matmul for every voxel's contribution, then col2im by
//!   `index_add` (stride 1);
//! - [`upsample_conv_transpose3d`]: nearest upsampling by 2 then a transposed conv, folded into
//!   a smaller transposed conv on the coarse grid.
//!
//! The unit tests check values against naive loops and gradients against finite differences.
use candle_core::{DType, Result, Tensor};

/// For every position of an `out` grid and every tap of a `kernel`, the flat index of the
/// input voxel under that tap, in a volume of rows `h` and columns `w` (depth unbounded):
/// the gather table shared by conv3d (over the input) and conv_transpose3d (over its
/// zero-padded output). Length `out volume * kernel volume`, position-major.
fn window_indices(out: (usize, usize, usize), (h, w): (usize, usize), k: (usize, usize, usize), dev: &candle_core::Device) -> Result<Tensor> {
    let (od, oh, ow) = out;
    let (kd, kh, kw) = k;
    let mut idx = Vec::with_capacity(od * oh * ow * kd * kh * kw);
    for z in 0..od {
        for y in 0..oh {
            for x in 0..ow {
                for a in 0..kd {
                    for b in 0..kh {
                        for c in 0..kw {
                            idx.push((((z + a) * h + y + b) * w + x + c) as u32);
                        }
                    }
                }
            }
        }
    }
    let n = idx.len();
    Tensor::from_vec(idx, n, dev)
}

/// 3D convolution, stride 1, dilation 1, zero `padding` on every side.
///
/// `x`: `[B, Ci, D, H, W]`, `w`: `[Co, Ci, kd, kh, kw]`, `b`: `[Co]`. Output
/// `[B, Co, D + 2p - kd + 1, ...]`. im2col by `index_select` on the channel-last input, then one
/// matmul; the backward is `index_add` + matmuls (candle's conv2d backward goes through its slow
/// direct-loop conv_transpose2d, even for inputs that need no gradient).
pub fn conv3d(x: &Tensor, w: &Tensor, b: Option<&Tensor>, padding: usize) -> Result<Tensor> {
    let x = pad3d(x, padding)?;
    let (bsz, ci, d, h, wd) = x.dims5()?;
    let (co, ci_w, kd, kh, kw) = w.dims5()?;
    if ci != ci_w {
        candle_core::bail!("conv3d: input has {ci} channels, kernel expects {ci_w}");
    }
    if kd > d || kh > h || kw > wd {
        candle_core::bail!("conv3d: kernel {kd}x{kh}x{kw} exceeds padded input {d}x{h}x{wd}");
    }
    let (od, oh, ow) = (d - kd + 1, h - kh + 1, wd - kw + 1);
    if ci <= 4 {
        return conv3d_rows(&x, w, b);
    }
    let taps = kd * kh * kw;
    let idx = window_indices((od, oh, ow), (h, wd), (kd, kh, kw), x.device())?;
    let p = od * oh * ow;
    // [B, S, Ci] -> [B, P * taps, Ci] -> [B * P, taps * Ci]
    let xl = x.reshape((bsz, ci, d * h * wd))?.transpose(1, 2)?.contiguous()?;
    let cols = xl.index_select(&idx, 1)?.reshape((bsz * p, taps * ci))?;
    // W[co, ci, tap] -> [tap * ci, co]
    let wm = w.reshape((co, ci, taps))?.permute((2, 1, 0))?.reshape((taps * ci, co))?;
    let y = cols.matmul(&wm)?.reshape((bsz, p, co))?.transpose(1, 2)?;
    let y = match b {
        Some(b) => y.broadcast_add(&b.reshape((1, co, 1))?)?,
        None => y,
    };
    y.reshape((bsz, co, od, oh, ow))
}

/// conv3d for few input channels (the first layer): im2col copies whole output rows along x
/// (`index_select` of `ow`-long runs from the `kw` x-shifted copies of the input), then one
/// batched matmul per (sample, output plane). The channel-last im2col above would copy single
/// floats here, which dominated the dense encoder's time.
fn conv3d_rows(x: &Tensor, w: &Tensor, b: Option<&Tensor>) -> Result<Tensor> {
    let (bsz, ci, d, h, wd) = x.dims5()?;
    let (co, _, kd, kh, kw) = w.dims5()?;
    let (od, oh, ow) = (d - kd + 1, h - kh + 1, wd - kw + 1);
    let k = ci * kd * kh * kw;
    // [B, Ci, D, H, kw, ow]: shifted[..., c, ox] = x[..., ox + c]
    let shifted = Tensor::stack(&(0..kw).map(|c| x.narrow(4, c, ow)).collect::<Result<Vec<_>>>()?, 4)?;
    let shifted = shifted.reshape((bsz, ci * d * h * kw, ow))?;
    // Rows (oz, [ci, a, b, c], oy) of length ow.
    let mut idx = Vec::with_capacity(od * k * oh);
    for z in 0..od {
        for c_in in 0..ci {
            for a in 0..kd {
                for bb in 0..kh {
                    for c in 0..kw {
                        for y in 0..oh {
                            idx.push((((c_in * d + z + a) * h + y + bb) * kw + c) as u32);
                        }
                    }
                }
            }
        }
    }
    let idx = Tensor::from_vec(idx, od * k * oh, x.device())?;
    let cols = shifted.index_select(&idx, 1)?.reshape((bsz * od, k, oh * ow))?;
    let y = w.reshape((co, k))?.broadcast_matmul(&cols)?; // [B * od, Co, oh * ow]
    let y = y.reshape((bsz, od, co, oh, ow))?.permute((0, 2, 1, 3, 4))?;
    match b {
        Some(b) => y.broadcast_add(&b.reshape((1, co, 1, 1, 1))?),
        None => Ok(y),
    }
}

/// Transposed 3D convolution, stride 1, no output padding, removing `padding` voxels on every
/// side of the full output (PyTorch's `ConvTranspose3d(stride=1, padding=p)`).
///
/// `x`: `[B, Ci, D, H, W]`, `w`: `[Ci, Co, kd, kh, kw]` (PyTorch's layout), `b`: `[Co]`.
/// Output `[B, Co, D + kd - 1 - 2p, ...]`. One matmul gives every input voxel's kernel-shaped
/// contribution, `index_add` (col2im) sums them into place.
pub fn conv_transpose3d(x: &Tensor, w: &Tensor, b: Option<&Tensor>, padding: usize) -> Result<Tensor> {
    let (bsz, ci, d, h, wd) = x.dims5()?;
    let (ci_w, co, kd, kh, kw) = w.dims5()?;
    if ci != ci_w {
        candle_core::bail!("conv_transpose3d: input has {ci} channels, kernel expects {ci_w}");
    }
    let (fd, fh, fw) = (d + kd - 1, h + kh - 1, wd + kw - 1);
    if 2 * padding >= fd.min(fh).min(fw) {
        candle_core::bail!("conv_transpose3d: padding {padding} leaves no output");
    }
    let taps = kd * kh * kw;
    let idx = window_indices((d, h, wd), (fh, fw), (kd, kh, kw), x.device())?;
    let s = d * h * wd;
    let xl = x.reshape((bsz, ci, s))?.transpose(1, 2)?.contiguous()?.reshape((bsz * s, ci))?;
    // W[ci, co, tap] -> [ci, tap * co]
    let wm = w.reshape((ci, co, taps))?.transpose(1, 2)?.reshape((ci, taps * co))?;
    let contrib = xl.matmul(&wm)?.reshape((bsz, s * taps, co))?;
    let full = Tensor::zeros((bsz, fd * fh * fw, co), x.dtype(), x.device())?.index_add(&idx, &contrib, 1)?.transpose(1, 2)?.reshape((bsz, co, fd, fh, fw))?;
    let y = if padding > 0 { full.narrow(2, padding, fd - 2 * padding)?.narrow(3, padding, fh - 2 * padding)?.narrow(4, padding, fw - 2 * padding)? } else { full };
    match b {
        Some(b) => y.broadcast_add(&b.reshape((1, co, 1, 1, 1))?),
        None => Ok(y),
    }
}

/// `conv_transpose3d(upsample3d_2(x), w, b, 0)` for odd `k`, without the 8x larger upsampled
/// grid. Per dimension, output `2m + r` sees only coarse cells `m - J + 1 ..= m` (`J = (k+1)/2`),
/// each through the sum of the taps of parity `r` that land on it; so it is a transposed conv
/// with kernel `J` and `8 co` output channels (one per parity) on the coarse grid, then an
/// interleave. The folded kernel is a matmul of `w` with a constant 0/1 matrix, so autograd
/// reaches `w` as before. (k = 5: 27 instead of 125 taps per input voxel at a quarter of the
/// inputs; k = 3: 8 instead of 27.)
pub fn upsample_conv_transpose3d(x: &Tensor, w: &Tensor, b: Option<&Tensor>) -> Result<Tensor> {
    let (bsz, ci, d, h, wd) = x.dims5()?;
    let (ci_w, co, k, k2, k3) = w.dims5()?;
    if ci != ci_w || k != k2 || k != k3 || k % 2 == 0 {
        candle_core::bail!("upsample_conv_transpose3d: need {ci} input channels and an odd cubic kernel, got {:?}", w.dims());
    }
    let j = k.div_ceil(2);
    // Per dimension: tap t at output 2m + r reads upsampled 2m + r - t, coarse cell
    // m - ceil((t - r) / 2), so it joins coarse tap ceil((t - r) / 2);
    // fold[((rz, ry, rx), (tz', ty', tx')), (tz, ty, tx)].
    let tap = |r: usize, t: usize| (t + 1 - r) / 2;
    let (j3, k3) = (j * j * j, k * k * k);
    let mut fold = vec![0f64; 8 * j3 * k3];
    for r in 0..8 {
        let (rz, ry, rx) = (r >> 2, (r >> 1) & 1, r & 1);
        for t in 0..k3 {
            let (tz, ty, tx) = (t / (k * k), t / k % k, t % k);
            let jt = (tap(rz, tz) * j + tap(ry, ty)) * j + tap(rx, tx);
            fold[(r * j3 + jt) * k3 + t] = 1.0;
        }
    }
    let fold = Tensor::from_vec(fold, (8 * j3, k3), w.device())?.to_dtype(w.dtype())?;
    // [ci * co, k^3] x [k^3, 8 j^3] -> [ci, co, 8, j^3] -> [ci, 8, co, j^3] (parity-major channels).
    let wf = w.reshape((ci * co, k3))?.matmul(&fold.t()?)?.reshape((ci, co, 8, j3))?.transpose(1, 2)?;
    let wf = wf.contiguous()?.reshape((ci, 8 * co, j, j, j))?;
    let (md, mh, mw) = (d + j - 1, h + j - 1, wd + j - 1);
    // [B, (rz, ry, rx), co, md, mh, mw] -> [B, co, md, rz, mh, ry, mw, rx]
    let y = conv_transpose3d(x, &wf, None, 0)?.reshape(vec![bsz, 2, 2, 2, co, md, mh, mw])?.permute(vec![0, 4, 5, 1, 6, 2, 7, 3])?.contiguous()?.reshape((bsz, co, 2 * md, 2 * mh, 2 * mw))?;
    match b {
        Some(b) => y.broadcast_add(&b.reshape((1, co, 1, 1, 1))?),
        None => Ok(y),
    }
}

/// Max pooling result: the values and, per window, the flat index (within each `[D, H, W]`
/// plane of the input) of the maximum, as [`max_unpool3d_2`] needs them.
#[derive(Debug, Clone)]
pub struct Pooled {
    /// `[B, C, D/2, H/2, W/2]`.
    pub values: Tensor,
    /// `[B, C, D/2 * H/2 * W/2]`, u32 indices into the flattened input plane.
    pub indices: Tensor,
    /// The input's spatial size `(D, H, W)`, for unpooling.
    pub input_size: (usize, usize, usize),
    /// `[B * C * D/2 * H/2 * W/2]`, the same indices into the whole flattened input.
    global: Tensor,
}

/// Max pooling with kernel 2 and stride 2 (even sizes only). Ties go to the first voxel in
/// `(z, y, x)` scan order, as in PyTorch.
pub fn max_pool3d_2(x: &Tensor) -> Result<Pooled> {
    let x = x.contiguous()?;
    let (b, c, d, h, w) = x.dims5()?;
    if d % 2 != 0 || h % 2 != 0 || w % 2 != 0 {
        candle_core::bail!("max_pool3d_2: odd spatial size {d}x{h}x{w}");
    }
    let flat = x.detach().flatten_all()?;
    let idx = match x.dtype() {
        DType::F32 => argmax_windows(&flat.to_vec1::<f32>()?, b * c, d, h, w),
        DType::F64 => argmax_windows(&flat.to_vec1::<f64>()?, b * c, d, h, w),
        dt => candle_core::bail!("max_pool3d_2: unsupported dtype {dt:?}"),
    };
    let (od, oh, ow) = (d / 2, h / 2, w / 2);
    let per = od * oh * ow;
    let global: Vec<u32> = idx.iter().enumerate().map(|(k, &i)| ((k / per) * d * h * w) as u32 + i).collect();
    let indices = Tensor::from_vec(idx, (b, c, per), x.device())?;
    let global = Tensor::from_vec(global, b * c * per, x.device())?;
    let values = x.reshape((b, c, d * h * w))?.gather(&indices, 2)?.reshape((b, c, od, oh, ow))?;
    Ok(Pooled { values, indices, input_size: (d, h, w), global })
}

/// Max unpooling (kernel 2, stride 2): each value goes back to the position its window's maximum
/// came from; every other voxel is zero. `y`: `[B, C, D/2, H/2, W/2]`.
pub fn max_unpool3d_2(y: &Tensor, pooled: &Pooled) -> Result<Tensor> {
    let (b, c, od, oh, ow) = y.dims5()?;
    let (d, h, w) = pooled.input_size;
    if pooled.indices.dims() != [b, c, od * oh * ow] {
        candle_core::bail!("max_unpool3d_2: values {:?} do not match indices {:?}", y.dims(), pooled.indices.dims());
    }
    let zeros = Tensor::zeros(b * c * d * h * w, y.dtype(), y.device())?;
    zeros.index_add(&pooled.global, &y.flatten_all()?, 0)?.reshape((b, c, d, h, w))
}

/// Nearest-neighbour upsampling by 2 in every spatial dimension (a broadcast, so the backward
/// sums each 2x2x2 block).
pub fn upsample3d_2(x: &Tensor) -> Result<Tensor> {
    let (b, c, d, h, w) = x.dims5()?;
    x.reshape(vec![b, c, d, 1, h, 1, w, 1])?.broadcast_as(vec![b, c, d, 2, h, 2, w, 2])?.reshape((b, c, 2 * d, 2 * h, 2 * w))
}

/// Zero padding of the three spatial dimensions.
pub fn pad3d(x: &Tensor, p: usize) -> Result<Tensor> {
    if p == 0 {
        return Ok(x.clone());
    }
    x.pad_with_zeros(2, p, p)?.pad_with_zeros(3, p, p)?.pad_with_zeros(4, p, p)
}

fn argmax_windows<T: PartialOrd + Copy>(v: &[T], planes: usize, d: usize, h: usize, w: usize) -> Vec<u32> {
    let (od, oh, ow) = (d / 2, h / 2, w / 2);
    let mut out = Vec::with_capacity(planes * od * oh * ow);
    for p in 0..planes {
        let plane = &v[p * d * h * w..(p + 1) * d * h * w];
        for z in 0..od {
            for y in 0..oh {
                for x in 0..ow {
                    let mut best = (2 * z * h + 2 * y) * w + 2 * x;
                    for dz in 0..2 {
                        for dy in 0..2 {
                            for dx in 0..2 {
                                let i = ((2 * z + dz) * h + 2 * y + dy) * w + 2 * x + dx;
                                // `>` keeps the first maximum; NaN never wins.
                                if plane[i] > plane[best] {
                                    best = i;
                                }
                            }
                        }
                    }
                    out.push(best as u32);
                }
            }
        }
    }
    out
}

/// Voxel- or element-wise binary cross-entropy on logits, in the stable form
/// `max(x,0) - x t + ln(1 + e^-|x|)`, averaged over all elements.
pub fn bce_with_logits(logits: &Tensor, targets: &Tensor) -> Result<Tensor> {
    let relu = logits.relu()?;
    let softplus_neg_abs = (logits.abs()?.neg()?.exp()? + 1.0)?.log()?;
    ((relu - (logits * targets)?)? + softplus_neg_abs)?.mean_all()
}

#[cfg(test)]
mod tests {
    use super::*;
    use candle_core::{Device, Var};
    use rand::{Rng, SeedableRng};

    fn rand_vec(n: usize, seed: u64) -> Vec<f64> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        (0..n).map(|_| rng.gen_range(-1.0..1.0)).collect()
    }

    fn t(v: &[f64], shape: &[usize]) -> Tensor {
        Tensor::from_slice(v, shape, &Device::Cpu).unwrap()
    }

    fn close(a: &[f64], b: &[f64], tol: f64) {
        assert_eq!(a.len(), b.len());
        for (i, (x, y)) in a.iter().zip(b).enumerate() {
            assert!((x - y).abs() <= tol * (1.0 + y.abs()), "element {i}: {x} vs {y}");
        }
    }

    fn flat(x: &Tensor) -> Vec<f64> {
        x.flatten_all().unwrap().to_vec1::<f64>().unwrap()
    }

    /// Naive cross-correlation over the padded input, the definition PyTorch uses.
    #[allow(clippy::too_many_arguments)]
    fn naive_conv3d(x: &[f64], xs: [usize; 5], w: &[f64], ws: [usize; 5], b: &[f64], p: usize) -> (Vec<f64>, [usize; 5]) {
        let [bn, ci, d, h, wd] = xs;
        let [co, _, kd, kh, kw] = ws;
        let (od, oh, ow) = (d + 2 * p - kd + 1, h + 2 * p - kh + 1, wd + 2 * p - kw + 1);
        let mut out = vec![0.0; bn * co * od * oh * ow];
        for n in 0..bn {
            for o in 0..co {
                for z in 0..od {
                    for y in 0..oh {
                        for xx in 0..ow {
                            let mut s = b[o];
                            for c in 0..ci {
                                for a in 0..kd {
                                    for bb in 0..kh {
                                        for cc in 0..kw {
                                            let (iz, iy, ix) = (z + a, y + bb, xx + cc);
                                            if iz < p || iy < p || ix < p || iz - p >= d || iy - p >= h || ix - p >= wd {
                                                continue;
                                            }
                                            let xi = (((n * ci + c) * d + iz - p) * h + iy - p) * wd + ix - p;
                                            let wi = (((o * ci + c) * kd + a) * kh + bb) * kw + cc;
                                            s += x[xi] * w[wi];
                                        }
                                    }
                                }
                            }
                            out[(((n * co + o) * od + z) * oh + y) * ow + xx] = s;
                        }
                    }
                }
            }
        }
        (out, [bn, co, od, oh, ow])
    }

    /// Naive transposed convolution: every input voxel scatters the kernel.
    fn naive_conv_t3d(x: &[f64], xs: [usize; 5], w: &[f64], ws: [usize; 5], b: &[f64], p: usize) -> Vec<f64> {
        let [bn, ci, d, h, wd] = xs;
        let [_, co, k, _, _] = ws;
        let (fd, fh, fw) = (d + k - 1, h + k - 1, wd + k - 1);
        let (od, oh, ow) = (fd - 2 * p, fh - 2 * p, fw - 2 * p);
        let mut out = vec![0.0; bn * co * od * oh * ow];
        for n in 0..bn {
            for o in 0..co {
                for v in out[(n * co + o) * od * oh * ow..(n * co + o + 1) * od * oh * ow].iter_mut() {
                    *v = b[o];
                }
            }
            for c in 0..ci {
                for z in 0..d {
                    for y in 0..h {
                        for xx in 0..wd {
                            let xv = x[(((n * ci + c) * d + z) * h + y) * wd + xx];
                            for o in 0..co {
                                for a in 0..k {
                                    for bb in 0..k {
                                        for cc in 0..k {
                                            let (fz, fy, fx) = (z + a, y + bb, xx + cc);
                                            if fz < p || fy < p || fx < p || fz - p >= od || fy - p >= oh || fx - p >= ow {
                                                continue;
                                            }
                                            let wi = (((c * co + o) * k + a) * k + bb) * k + cc;
                                            out[(((n * co + o) * od + fz - p) * oh + fy - p) * ow + fx - p] += xv * w[wi];
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        out
    }

    /// Central finite differences of `loss` w.r.t. a few coordinates of `v`, compared with
    /// the autograd gradient `g`.
    fn check_grad(v: &Var, g: &Tensor, loss: &dyn Fn() -> f64, picks: usize) {
        let base = flat(v.as_tensor());
        let g = flat(g);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let h = 1e-5;
        for _ in 0..picks {
            let i = rng.gen_range(0..base.len());
            let mut plus = base.clone();
            plus[i] += h;
            v.set(&t(&plus, v.dims())).unwrap();
            let lp = loss();
            let mut minus = base.clone();
            minus[i] -= h;
            v.set(&t(&minus, v.dims())).unwrap();
            let lm = loss();
            v.set(&t(&base, v.dims())).unwrap();
            let fd = (lp - lm) / (2.0 * h);
            assert!((fd - g[i]).abs() < 1e-6 * (1.0 + fd.abs()), "coordinate {i}: fd {fd} vs autograd {}", g[i]);
        }
    }

    fn weighted_sum(y: &Tensor, r: &Tensor) -> Tensor {
        (y * r).unwrap().sum_all().unwrap()
    }

    #[test]
    fn conv3d_matches_naive_values_and_gradients() {
        // Three input channels take the row path, five the channel-last path.
        for &(p, k, ci) in &[(0usize, 3usize, 3usize), (1, 3, 3), (0, 2, 3), (0, 3, 5), (1, 2, 5)] {
            let xs = [2, ci, 5, 6, 4];
            let ws = [4, ci, k, k, k];
            let xv = rand_vec(xs.iter().product(), 1);
            let wv = rand_vec(ws.iter().product(), 2);
            let bv = rand_vec(4, 3);
            let (want, os) = naive_conv3d(&xv, xs, &wv, ws, &bv, p);
            let x = Var::from_tensor(&t(&xv, &xs)).unwrap();
            let w = Var::from_tensor(&t(&wv, &ws)).unwrap();
            let b = Var::from_tensor(&t(&bv, &[4])).unwrap();
            let y = conv3d(x.as_tensor(), w.as_tensor(), Some(b.as_tensor()), p).unwrap();
            assert_eq!(y.dims(), os);
            close(&flat(&y), &want, 1e-12);
            let r = t(&rand_vec(want.len(), 4), &os);
            let grads = weighted_sum(&y, &r).backward().unwrap();
            let loss = || {
                let y = conv3d(x.as_tensor(), w.as_tensor(), Some(b.as_tensor()), p).unwrap();
                weighted_sum(&y, &r).to_scalar::<f64>().unwrap()
            };
            check_grad(&x, grads.get(&x).unwrap(), &loss, 12);
            check_grad(&w, grads.get(&w).unwrap(), &loss, 12);
            check_grad(&b, grads.get(&b).unwrap(), &loss, 4);
        }
    }

    #[test]
    fn conv_transpose3d_matches_naive_values_and_gradients() {
        for &(p, k) in &[(0usize, 3usize), (0, 2), (1, 3)] {
            let xs = [2, 3, 3, 4, 2];
            let ws = [3, 2, k, k, k];
            let xv = rand_vec(xs.iter().product(), 5);
            let wv = rand_vec(ws.iter().product(), 6);
            let bv = rand_vec(2, 7);
            let want = naive_conv_t3d(&xv, xs, &wv, ws, &bv, p);
            let x = Var::from_tensor(&t(&xv, &xs)).unwrap();
            let w = Var::from_tensor(&t(&wv, &ws)).unwrap();
            let b = Var::from_tensor(&t(&bv, &[2])).unwrap();
            let y = conv_transpose3d(x.as_tensor(), w.as_tensor(), Some(b.as_tensor()), p).unwrap();
            assert_eq!(y.dims(), [2, 2, 3 + k - 1 - 2 * p, 4 + k - 1 - 2 * p, 2 + k - 1 - 2 * p]);
            close(&flat(&y), &want, 1e-12);
            let r = Tensor::from_slice(&rand_vec(want.len(), 8), y.dims(), &Device::Cpu).unwrap();
            let grads = weighted_sum(&y, &r).backward().unwrap();
            let loss = || {
                let y = conv_transpose3d(x.as_tensor(), w.as_tensor(), Some(b.as_tensor()), p).unwrap();
                weighted_sum(&y, &r).to_scalar::<f64>().unwrap()
            };
            check_grad(&x, grads.get(&x).unwrap(), &loss, 12);
            check_grad(&w, grads.get(&w).unwrap(), &loss, 12);
            check_grad(&b, grads.get(&b).unwrap(), &loss, 2);
        }
    }

    #[test]
    fn upsample_conv_transpose_equals_upsample_then_conv_transpose() {
        for &(k, co) in &[(1usize, 2usize), (3, 2), (5, 1), (5, 3)] {
            let xs = [2, 3, 3, 2, 4];
            let x = Var::from_tensor(&t(&rand_vec(xs.iter().product(), 11), &xs)).unwrap();
            let w = Var::from_tensor(&t(&rand_vec(3 * co * k * k * k, 12), &[3, co, k, k, k])).unwrap();
            let b = Var::from_tensor(&t(&rand_vec(co, 13), &[co])).unwrap();
            let want = conv_transpose3d(&upsample3d_2(x.as_tensor()).unwrap(), w.as_tensor(), Some(b.as_tensor()), 0).unwrap();
            let got = upsample_conv_transpose3d(x.as_tensor(), w.as_tensor(), Some(b.as_tensor())).unwrap();
            assert_eq!(got.dims(), want.dims());
            close(&flat(&got), &flat(&want), 1e-12);
            let r = Tensor::from_slice(&rand_vec(want.elem_count(), 14), want.dims(), &Device::Cpu).unwrap();
            let gw = weighted_sum(&want, &r).backward().unwrap();
            let gg = weighted_sum(&got, &r).backward().unwrap();
            for v in [&x, &w, &b] {
                close(&flat(gg.get(v).unwrap()), &flat(gw.get(v).unwrap()), 1e-12);
            }
        }
    }

    #[test]
    fn max_pool_and_unpool_match_naive_values_and_gradients() {
        let xs = [2, 3, 4, 6, 4];
        let mut xv = rand_vec(xs.iter().product(), 9);
        // A tied window: the first voxel of the window must win, as in PyTorch.
        for i in [0usize, 1, 4, 5] {
            xv[i] = 2.0;
        }
        let (b, c, d, h, w) = (2, 3, 4, 6, 4);
        let mut want = vec![];
        let mut want_idx = vec![];
        for p in 0..b * c {
            for z in 0..d / 2 {
                for y in 0..h / 2 {
                    for x in 0..w / 2 {
                        let mut best = f64::NEG_INFINITY;
                        let mut bi = 0;
                        for dz in 0..2 {
                            for dy in 0..2 {
                                for dx in 0..2 {
                                    let i = ((2 * z + dz) * h + 2 * y + dy) * w + 2 * x + dx;
                                    if xv[p * d * h * w + i] > best {
                                        best = xv[p * d * h * w + i];
                                        bi = i;
                                    }
                                }
                            }
                        }
                        want.push(best);
                        want_idx.push(bi as u32);
                    }
                }
            }
        }
        assert_eq!(want_idx[0], 0);
        let x = Var::from_tensor(&t(&xv, &xs)).unwrap();
        let pooled = max_pool3d_2(x.as_tensor()).unwrap();
        close(&flat(&pooled.values), &want, 0.0);
        assert_eq!(pooled.indices.flatten_all().unwrap().to_vec1::<u32>().unwrap(), want_idx);
        // Unpool of the pooled values: each maximum back in place, zeros elsewhere.
        let un = max_unpool3d_2(&pooled.values, &pooled).unwrap();
        let mut want_un = vec![0.0; xv.len()];
        for (k, &i) in want_idx.iter().enumerate() {
            let p = k / (d * h * w / 8);
            want_un[p * d * h * w + i as usize] = want[k];
        }
        close(&flat(&un), &want_un, 0.0);
        // Gradients through pool then unpool, against finite differences.
        let r = t(&rand_vec(xv.len(), 10), &xs);
        let grads = weighted_sum(&max_unpool3d_2(&pooled.values, &pooled).unwrap(), &r).backward().unwrap();
        let gx = flat(grads.get(&x).unwrap());
        // Analytic: d/dx_i = r_i at window maxima, 0 elsewhere.
        let rv = flat(&r);
        for (i, g) in gx.iter().enumerate() {
            let expect = if want_un[i] != 0.0 && (want_un[i] == xv[i]) { rv[i] } else { 0.0 };
            assert!((g - expect).abs() < 1e-12, "grad {i}: {g} vs {expect}");
        }
        let loss = || {
            let p = max_pool3d_2(x.as_tensor()).unwrap();
            weighted_sum(&max_unpool3d_2(&p.values, &p).unwrap(), &r).to_scalar::<f64>().unwrap()
        };
        check_grad(&x, grads.get(&x).unwrap(), &loss, 16);
        // The unpool's own gradient w.r.t. its values (indices fixed).
        let yv = Var::from_tensor(&pooled.values.detach()).unwrap();
        let grads = weighted_sum(&max_unpool3d_2(yv.as_tensor(), &pooled).unwrap(), &r).backward().unwrap();
        let lossy = || weighted_sum(&max_unpool3d_2(yv.as_tensor(), &pooled).unwrap(), &r).to_scalar::<f64>().unwrap();
        check_grad(&yv, grads.get(&yv).unwrap(), &lossy, 12);
    }

    #[test]
    fn upsample_and_bce_are_right() {
        let x = t(&[1.0, 2.0], &[1, 1, 1, 1, 2]);
        let u = upsample3d_2(&x).unwrap();
        assert_eq!(u.dims(), [1, 1, 2, 2, 4]);
        assert_eq!(flat(&u)[..4], [1.0, 1.0, 2.0, 2.0]);
        // Stable BCE equals the textbook form where that is finite, and stays finite at +-1000.
        let l = t(&[0.3, -2.0, 1000.0, -1000.0], &[4]);
        let y = t(&[1.0, 0.0, 0.0, 1.0], &[4]);
        let got = bce_with_logits(&l, &y).unwrap().to_scalar::<f64>().unwrap();
        let s = |x: f64| 1.0 / (1.0 + (-x).exp());
        let want = (-(s(0.3)).ln() - (1.0 - s(-2.0)).ln() + 1000.0 + 1000.0) / 4.0;
        assert!((got - want).abs() < 1e-9, "{got} vs {want}");
    }
}
