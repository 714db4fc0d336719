//! G2N2, the grasp graph neural network (Lou, Yang, Choi, ICRA 2022, Sec. III-C).
//!
//! Edge MLP phi_e(4 -> 128 -> 128) on e_ji = (d, |d|); three GENConv layers (DeeperGCN,
//! Li et al. 2020) to H = 512 with ReLU between them; global mean pooling; output MLP
//! phi_o(512 -> 256 -> 1) giving the success logit.
//!
//! One GENConv layer, as torch_geometric's `GENConv(aggr='softmax', learn_t=True, norm=None,
//! bias=True, edge_dim=128)` with a per-channel temperature (`aggr_kwargs={'channels': H}`):
//! `m_ji = ReLU(lin_src(x_j) + lin_edge(y_ji)) + eps`,
//! `a_i = sum_j softmax_j(t * m_ji) * m_ji` (per channel),
//! `x_i' = MLP(a_i + lin_dst(x_i))`, MLP = Linear(H,2H)-ReLU-Linear(2H,H).
//! `lin_src`/`lin_dst`/`lin_edge` exist only where the widths differ. Weight names follow
//! PyG's state dict (the parity script maps `mlp.lins.{0,1}` to PyG's `mlp.{0,3}`).
use super::graph::{GraphBatch, GraphScorer};
use super::layers::{linear, Mlp};
use candle_core::{CpuStorage, CustomOp2, Layout, Module, Result, Shape, Tensor};
use candle_nn::{Init, Linear, VarBuilder};
use serde::{Deserialize, Serialize};

/// How messages are aggregated. Both give the same numbers (tested); `Index` was faster here
/// (see benchmarks/nn_speed.rs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum Aggregation {
    /// Messages per edge, `index_add` onto destinations (PyG's way).
    #[default]
    Index,
    /// Graphs padded to `[G, Nmax, Nmax, H]` with an adjacency mask, reductions over one axis.
    Dense,
}

/// G2N2 sizes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct G2N2Config {
    /// Node feature width D (the encoder's output).
    pub node_dim: usize,
    /// Edge feature width C.
    pub edge_dim: usize,
    /// GENConv width H.
    pub hidden: usize,
    /// Number of GENConv layers.
    pub layers: usize,
    /// Hidden width of the output MLP.
    pub head_hidden: usize,
    /// The message offset eps.
    pub eps: f64,
    /// Message aggregation implementation.
    pub aggregation: Aggregation,
}

impl Default for G2N2Config {
    fn default() -> Self {
        Self { node_dim: 128, edge_dim: 128, hidden: 512, layers: 3, head_hidden: 256, eps: 1e-7, aggregation: Aggregation::Index }
    }
}

/// One GENConv layer with the softmax aggregator.
#[derive(Debug, Clone)]
pub struct GenConv {
    lin_src: Option<Linear>,
    lin_dst: Option<Linear>,
    lin_edge: Option<Linear>,
    t: Tensor,
    mlp: Mlp,
    eps: f64,
}

impl GenConv {
    /// `in_dim -> out_dim`, edge features of width `edge_dim`; temperature initialised to 1.
    pub fn new(vb: VarBuilder, in_dim: usize, out_dim: usize, edge_dim: usize, eps: f64) -> Result<Self> {
        let opt = |name: &str, i: usize| -> Result<Option<Linear>> {
            if i != out_dim {
                Ok(Some(linear(vb.pp(name), i, out_dim)?))
            } else {
                Ok(None)
            }
        };
        Ok(Self {
            lin_src: opt("lin_src", in_dim)?,
            lin_dst: opt("lin_dst", in_dim)?,
            lin_edge: opt("lin_edge", edge_dim)?,
            t: vb.pp("aggr_module").get_with_hints(out_dim, "t", Init::Const(1.0))?,
            mlp: Mlp::new(vb.pp("mlp"), &[out_dim, 2 * out_dim, out_dim])?,
            eps,
        })
    }

    /// `x` `[N, in]`, edge features `y` `[E, edge_dim]` -> `[N, out]`.
    pub fn forward(&self, x: &Tensor, y: &Tensor, b: &GraphBatch, mode: Aggregation) -> Result<Tensor> {
        let apply = |l: &Option<Linear>, t: &Tensor| match l {
            Some(l) => l.forward(t),
            None => Ok(t.clone()),
        };
        let xs = apply(&self.lin_src, x)?;
        let ye = apply(&self.lin_edge, y)?;
        let agg = match mode {
            Aggregation::Index => message_aggregate(&xs, &ye, &self.t, self.eps, b)?,
            Aggregation::Dense => self.softmax_aggregate_dense(&xs, &ye, b)?,
        };
        self.mlp.forward(&(agg + apply(&self.lin_dst, x)?)?)
    }

    fn softmax_aggregate_dense(&self, xs: &Tensor, ye: &Tensor, b: &GraphBatch) -> Result<Tensor> {
        let (g, nm, h) = (b.num_graphs, b.max_nodes, xs.dim(1)?);
        let (dt, dev) = (xs.dtype(), xs.device());
        let xp = Tensor::zeros((g * nm, h), dt, dev)?.index_add(&b.node_slot, xs, 0)?.reshape((g, 1, nm, h))?;
        let ed = Tensor::zeros((g * nm * nm, h), dt, dev)?.index_add(&b.pair_slot, ye, 0)?.reshape((g, nm, nm, h))?;
        let m = (xp.broadcast_add(&ed)?.relu()? + self.eps)?;
        let a = m.broadcast_mul(&self.t.reshape((1, 1, 1, h))?)?.broadcast_add(&b.pair_neg)?;
        let amax = a.max_keepdim(2)?.detach();
        let ex = a.broadcast_sub(&amax)?.exp()?.broadcast_mul(&b.pair_mask)?;
        let den = (ex.sum(2)? + 1e-16)?;
        let num = (ex * m)?.sum(2)?;
        (num / den)?.reshape((g * nm, h))?.index_select(&b.node_slot, 0)
    }
}

/// `sum_j softmax_j(t * m_ji) * m_ji` per destination node and channel: one fused candle
/// `CustomOp2` on `(m [E, H], t [H])` with its own backward,
/// `d out / d m_j = w_j (1 + t (m_j - out))`, `d out / d t = sum_j w_j m_j^2 - out^2`.
/// (The same thing composed from candle ops took ~10 passes over `[E, H]`; it is kept as the
/// test reference.)
pub fn softmax_aggregate_index(m: &Tensor, t: &Tensor, b: &GraphBatch) -> Result<Tensor> {
    let op = SoftmaxAggregate { csr: b.in_edges.clone(), n: b.num_nodes() };
    m.contiguous()?.apply_op2(&t.contiguous()?, op)
}

struct SoftmaxAggregate {
    csr: std::sync::Arc<(Vec<u32>, Vec<u32>)>,
    n: usize,
}

fn f32_slice<'a>(s: &'a CpuStorage, l: &Layout) -> Result<&'a [f32]> {
    super::fused::f32_slice(s, l, "softmax aggregation")
}

impl SoftmaxAggregate {
    /// Per-channel maximum of `t * m` and the softmax denominator over node `i`'s edges.
    fn stats(&self, i: usize, m: &[f32], t: &[f32], h: usize) -> (Vec<f32>, Vec<f32>) {
        let (off, ids) = (&self.csr.0, &self.csr.1);
        let edges = &ids[off[i] as usize..off[i + 1] as usize];
        let mut mx = vec![f32::NEG_INFINITY; h];
        for &e in edges {
            let row = &m[e as usize * h..(e as usize + 1) * h];
            for k in 0..h {
                mx[k] = mx[k].max(t[k] * row[k]);
            }
        }
        let mut den = vec![1e-16f32; h];
        for &e in edges {
            let row = &m[e as usize * h..(e as usize + 1) * h];
            for k in 0..h {
                den[k] += (t[k] * row[k] - mx[k]).exp();
            }
        }
        (mx, den)
    }
}

impl CustomOp2 for SoftmaxAggregate {
    fn name(&self) -> &'static str {
        "softmax-aggregate"
    }

    fn cpu_fwd(&self, s1: &CpuStorage, l1: &Layout, s2: &CpuStorage, l2: &Layout) -> Result<(CpuStorage, Shape)> {
        use rayon::prelude::*;
        let (m, t) = (f32_slice(s1, l1)?, f32_slice(s2, l2)?);
        let h = t.len();
        let mut out = vec![0f32; self.n * h];
        let (off, ids) = (&self.csr.0, &self.csr.1);
        out.par_chunks_mut(h).enumerate().for_each(|(i, o)| {
            let edges = &ids[off[i] as usize..off[i + 1] as usize];
            if edges.is_empty() {
                return;
            }
            let (mx, den) = self.stats(i, m, t, h);
            for &e in edges {
                let row = &m[e as usize * h..(e as usize + 1) * h];
                for k in 0..h {
                    o[k] += (t[k] * row[k] - mx[k]).exp() * row[k];
                }
            }
            for k in 0..h {
                o[k] /= den[k];
            }
        });
        Ok((CpuStorage::F32(out), Shape::from((self.n, h))))
    }

    fn bwd(&self, m: &Tensor, t: &Tensor, res: &Tensor, grad: &Tensor) -> Result<(Option<Tensor>, Option<Tensor>)> {
        let h = t.dim(0)?;
        let mv: Vec<f32> = m.flatten_all()?.to_vec1()?;
        let tv: Vec<f32> = t.to_vec1()?;
        let out: Vec<f32> = res.flatten_all()?.to_vec1()?;
        let g: Vec<f32> = grad.contiguous()?.flatten_all()?.to_vec1()?;
        let mut gm = vec![0f32; mv.len()];
        let mut gt = vec![0f32; h];
        let (off, ids) = (&self.csr.0, &self.csr.1);
        let mut s2 = vec![0f32; h];
        for i in 0..self.n {
            let edges = &ids[off[i] as usize..off[i + 1] as usize];
            if edges.is_empty() {
                continue;
            }
            let (mx, den) = self.stats(i, &mv, &tv, h);
            let (gi, oi) = (&g[i * h..(i + 1) * h], &out[i * h..(i + 1) * h]);
            s2.fill(0.0);
            for &e in edges {
                let e = e as usize;
                let row = &mv[e * h..(e + 1) * h];
                let grow = &mut gm[e * h..(e + 1) * h];
                for k in 0..h {
                    let w = (tv[k] * row[k] - mx[k]).exp() / den[k];
                    grow[k] = gi[k] * w * (1.0 + tv[k] * (row[k] - oi[k]));
                    s2[k] += w * row[k] * row[k];
                }
            }
            for k in 0..h {
                gt[k] += gi[k] * (s2[k] - oi[k] * oi[k]);
            }
        }
        let dev = m.device();
        Ok((Some(Tensor::from_vec(gm, m.dims(), dev)?), Some(Tensor::from_vec(gt, h, dev)?)))
    }
}

/// The messages `m_ji = ReLU(xs_j + ye_ji) + eps` and their softmax aggregation
/// [`softmax_aggregate_index`] in one candle `CustomOp3` on `(xs [N, H], ye [E, H], t [H])`:
/// the `[E, H]` messages are never stored, and each `exp` is taken once a pass. The forward
/// values are those of the composed ops to the bit (the same f32 operations in the same order,
/// tested); the gradients equal theirs up to summation order. (Composed, the messages and
/// their gradients were about a fifth of a G2N2 training step.)
pub fn message_aggregate(xs: &Tensor, ye: &Tensor, t: &Tensor, eps: f64, b: &GraphBatch) -> Result<Tensor> {
    let src: Vec<u32> = b.edges.iter().map(|e| e.0).collect();
    let op = MessageAggregate { csr: b.in_edges.clone(), src: std::sync::Arc::new(src), n: b.num_nodes(), eps: eps as f32 };
    xs.contiguous()?.apply_op3(&ye.contiguous()?, &t.contiguous()?, op)
}

struct MessageAggregate {
    csr: std::sync::Arc<(Vec<u32>, Vec<u32>)>,
    src: std::sync::Arc<Vec<u32>>,
    n: usize,
    eps: f32,
}

/// Node `i`'s incoming messages, their pre-activations and softmax terms, row by row in CSR
/// order: `pre = xs_j + ye_ji`, `m = max(pre, 0) * 1 + eps` (candle's relu, then its affine
/// `+ eps`), `ex = exp(t m - max_j t m)`, `den = 1e-16 + sum_j ex`.
struct NodeMessages {
    pre: Vec<f32>,
    m: Vec<f32>,
    ex: Vec<f32>,
    den: Vec<f32>,
}

impl MessageAggregate {
    fn edges(&self, i: usize) -> &[u32] {
        let (off, ids) = (&self.csr.0, &self.csr.1);
        &ids[off[i] as usize..off[i + 1] as usize]
    }

    fn messages(&self, i: usize, xs: &[f32], ye: &[f32], t: &[f32]) -> NodeMessages {
        let h = t.len();
        let edges = self.edges(i);
        let mut pre = Vec::with_capacity(edges.len() * h);
        for &e in edges {
            let (j, e) = (self.src[e as usize] as usize, e as usize);
            pre.extend(xs[j * h..(j + 1) * h].iter().zip(&ye[e * h..(e + 1) * h]).map(|(a, b)| a + b));
        }
        let m: Vec<f32> = pre.iter().map(|&p| p.max(0.0) * 1.0 + self.eps).collect();
        let mut mx = vec![f32::NEG_INFINITY; h];
        for row in m.chunks_exact(h) {
            for k in 0..h {
                mx[k] = mx[k].max(t[k] * row[k]);
            }
        }
        let mut ex = vec![0f32; m.len()];
        let mut den = vec![1e-16f32; h];
        for (row, erow) in m.chunks_exact(h).zip(ex.chunks_exact_mut(h)) {
            for k in 0..h {
                erow[k] = (t[k] * row[k] - mx[k]).exp();
                den[k] += erow[k];
            }
        }
        NodeMessages { pre, m, ex, den }
    }
}

impl candle_core::CustomOp3 for MessageAggregate {
    fn name(&self) -> &'static str {
        "message-aggregate"
    }

    fn cpu_fwd(&self, s1: &CpuStorage, l1: &Layout, s2: &CpuStorage, l2: &Layout, s3: &CpuStorage, l3: &Layout) -> Result<(CpuStorage, Shape)> {
        use rayon::prelude::*;
        let (xs, ye, t) = (f32_slice(s1, l1)?, f32_slice(s2, l2)?, f32_slice(s3, l3)?);
        let h = t.len();
        let mut out = vec![0f32; self.n * h];
        out.par_chunks_mut(h).enumerate().for_each(|(i, o)| {
            if self.edges(i).is_empty() {
                return;
            }
            let nm = self.messages(i, xs, ye, t);
            for (row, erow) in nm.m.chunks_exact(h).zip(nm.ex.chunks_exact(h)) {
                for k in 0..h {
                    o[k] += erow[k] * row[k];
                }
            }
            for k in 0..h {
                o[k] /= nm.den[k];
            }
        });
        Ok((CpuStorage::F32(out), Shape::from((self.n, h))))
    }

    fn bwd(&self, xs: &Tensor, ye: &Tensor, t: &Tensor, res: &Tensor, grad: &Tensor) -> Result<(Option<Tensor>, Option<Tensor>, Option<Tensor>)> {
        use rayon::prelude::*;
        let h = t.dim(0)?;
        let e_count = ye.dim(0)?;
        let v = |x: &Tensor| -> Result<Vec<f32>> { x.contiguous()?.flatten_all()?.to_vec1() };
        let (xv, yv, tv, out, g) = (v(xs)?, v(ye)?, v(t)?, v(res)?, v(grad)?);
        // Per node: the gradients of its incoming pre-activations (CSR order) and its share of
        // the temperature's gradient.
        let per_node: Vec<(Vec<f32>, Vec<f32>)> = (0..self.n)
            .into_par_iter()
            .map(|i| {
                if self.edges(i).is_empty() {
                    return (Vec::new(), Vec::new());
                }
                let nm = self.messages(i, &xv, &yv, &tv);
                let (gi, oi) = (&g[i * h..(i + 1) * h], &out[i * h..(i + 1) * h]);
                let mut gpre = vec![0f32; nm.m.len()];
                let mut s2 = vec![0f32; h];
                for (r, row) in nm.m.chunks_exact(h).enumerate() {
                    let (erow, prow) = (&nm.ex[r * h..(r + 1) * h], &nm.pre[r * h..(r + 1) * h]);
                    for k in 0..h {
                        let w = erow[k] / nm.den[k];
                        let gm = gi[k] * w * (1.0 + tv[k] * (row[k] - oi[k]));
                        // Back through the affine (* 1 + 0) and the relu (1 where pre >= 0).
                        let mask = if prow[k] >= 0.0 { 1.0 } else { 0.0 };
                        gpre[r * h + k] = (gm * 1.0 + 0.0) * mask;
                        s2[k] += w * row[k] * row[k];
                    }
                }
                let gt: Vec<f32> = (0..h).map(|k| gi[k] * (s2[k] - oi[k] * oi[k])).collect();
                (gpre, gt)
            })
            .collect();
        let mut gye = vec![0f32; e_count * h];
        let mut gt = vec![0f32; h];
        for (i, (gpre, gti)) in per_node.iter().enumerate() {
            for (r, &e) in self.edges(i).iter().enumerate() {
                gye[e as usize * h..(e as usize + 1) * h].copy_from_slice(&gpre[r * h..(r + 1) * h]);
            }
            for (a, b) in gt.iter_mut().zip(gti) {
                *a += b;
            }
        }
        // xs_j's gradient: its outgoing edges' pre-activation gradients, in edge order (as
        // index_select's backward adds them).
        let mut gxs = vec![0f32; xv.len()];
        for (e, &j) in self.src.iter().enumerate() {
            let j = j as usize;
            for (a, b) in gxs[j * h..(j + 1) * h].iter_mut().zip(&gye[e * h..(e + 1) * h]) {
                *a += b;
            }
        }
        let dev = xs.device();
        Ok((Some(Tensor::from_vec(gxs, xs.dims(), dev)?), Some(Tensor::from_vec(gye, ye.dims(), dev)?), Some(Tensor::from_vec(gt, h, dev)?)))
    }
}

/// The composed-ops version of [`softmax_aggregate_index`] (PyG's recipe: per-node maximum
/// outside the graph, `exp`, two `index_add`s), the reference in tests.
#[cfg(test)]
pub(crate) fn softmax_aggregate_reference(m: &Tensor, t: &Tensor, b: &GraphBatch) -> Result<Tensor> {
    let (n, h) = (b.num_nodes(), m.dim(1)?);
    let a = m.broadcast_mul(&t.unsqueeze(0)?)?;
    let amax = group_max(&a, &b.edges, n)?;
    let ex = (a - amax.index_select(&b.dst, 0)?)?.exp()?;
    let zeros = Tensor::zeros((n, h), m.dtype(), m.device())?;
    let den = (zeros.index_add(&b.dst, &ex, 0)? + 1e-16)?;
    let num = zeros.index_add(&b.dst, &(ex * m)?, 0)?;
    num / den
}

/// Per-destination maximum of edge rows, a constant (no gradient); 0 for nodes without edges.
#[cfg(test)]
fn group_max(a: &Tensor, edges: &[(u32, u32)], n: usize) -> Result<Tensor> {
    let h = a.dim(1)?;
    let v = a.detach().to_dtype(candle_core::DType::F32)?.flatten_all()?.to_vec1::<f32>()?;
    let mut out = vec![f32::NEG_INFINITY; n * h];
    for (e, &(_, d)) in edges.iter().enumerate() {
        let row = &v[e * h..(e + 1) * h];
        let dst = &mut out[d as usize * h..(d as usize + 1) * h];
        for (o, &x) in dst.iter_mut().zip(row) {
            if x > *o {
                *o = x;
            }
        }
    }
    for o in out.iter_mut() {
        if !o.is_finite() {
            *o = 0.0;
        }
    }
    Tensor::from_vec(out, (n, h), a.device())?.to_dtype(a.dtype())
}

/// Weights: `edge_mlp.lins.{0,1}`, `convs.{l}.*`, `head.lins.{0,1}`.
#[derive(Debug, Clone)]
pub struct G2N2 {
    edge_mlp: Mlp,
    convs: Vec<GenConv>,
    head: Mlp,
    cfg: G2N2Config,
}

impl G2N2 {
    /// Builds (or loads, depending on `vb`) all weights.
    pub fn new(vb: VarBuilder, cfg: &G2N2Config) -> Result<Self> {
        let convs = (0..cfg.layers)
            .map(|l| {
                let i = if l == 0 { cfg.node_dim } else { cfg.hidden };
                GenConv::new(vb.pp(format!("convs.{l}")), i, cfg.hidden, cfg.edge_dim, cfg.eps)
            })
            .collect::<Result<_>>()?;
        Ok(Self { edge_mlp: Mlp::new(vb.pp("edge_mlp"), &[4, cfg.edge_dim, cfg.edge_dim])?, convs, head: Mlp::new(vb.pp("head"), &[cfg.hidden, cfg.head_hidden, 1])?, cfg: cfg.clone() })
    }

    /// The same network with another aggregation implementation (weights shared).
    pub fn with_aggregation(&self, aggregation: Aggregation) -> Self {
        let mut s = self.clone();
        s.cfg.aggregation = aggregation;
        s
    }

    /// The configuration.
    pub fn config(&self) -> &G2N2Config {
        &self.cfg
    }
}

impl GraphScorer for G2N2 {
    fn logits(&self, b: &GraphBatch) -> Result<Tensor> {
        let y = self.edge_mlp.forward(&b.edge_attr)?;
        let mut h = b.x.clone();
        for (l, conv) in self.convs.iter().enumerate() {
            if l > 0 {
                h = h.relu()?;
            }
            h = conv.forward(&h, &y, b, self.cfg.aggregation)?;
        }
        self.head.forward(&b.mean_pool(&h)?)?.squeeze(1)
    }
}
