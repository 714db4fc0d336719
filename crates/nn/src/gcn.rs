//! The `GCN` ablation of G2N2 (paper, Sec. IV-D): Graph Convolutional Network layers
//! (Kipf and Welling, ICLR 2017) instead of GENConv:
//! `H' = D^-1/2 (A + I) D^-1/2 H W + b`, degrees counting the self loop.
//! A GCN layer has no edge features, so each node's input is `[x_i, centre_i]` (D + 3) to keep
//! the geometry in view. ReLU between layers, then the same mean pooling and output MLP.
use super::graph::{GraphBatch, GraphScorer};
use super::layers::Mlp;
use candle_core::{Module, Result, Tensor};
use candle_nn::{Init, Linear, VarBuilder};
use serde::{Deserialize, Serialize};

/// Sizes (G2N2's defaults).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GcnConfig {
    /// Node feature width D (the centre is appended to it).
    pub node_dim: usize,
    /// Layer width H.
    pub hidden: usize,
    /// Number of GCN layers.
    pub layers: usize,
    /// Hidden width of the output MLP.
    pub head_hidden: usize,
}

impl Default for GcnConfig {
    fn default() -> Self {
        Self { node_dim: 128, hidden: 512, layers: 3, head_hidden: 256 }
    }
}

/// One Kipf-Welling layer: `lin` (no bias, glorot) then normalised propagation plus `bias`.
#[derive(Debug, Clone)]
pub struct GcnConv {
    lin: Linear,
    bias: Tensor,
}

impl GcnConv {
    /// Weights `lin.weight` `[o, i]`, `bias` `[o]` (PyG's names).
    pub fn new(vb: VarBuilder, i: usize, o: usize) -> Result<Self> {
        let a = (6.0 / (i + o) as f64).sqrt();
        let w = vb.pp("lin").get_with_hints((o, i), "weight", Init::Uniform { lo: -a, up: a })?;
        Ok(Self { lin: Linear::new(w, None), bias: vb.get_with_hints(o, "bias", Init::Const(0.0))? })
    }

    /// `[N, i]` -> `[N, o]` over the batch's edges plus self loops.
    pub fn forward(&self, h: &Tensor, b: &GraphBatch) -> Result<Tensor> {
        let n = b.num_nodes();
        let mut deg = vec![1f32; n];
        for &(_, d) in &b.edges {
            deg[d as usize] += 1.0;
        }
        let coef: Vec<f32> = b.edges.iter().map(|&(s, d)| 1.0 / (deg[s as usize] * deg[d as usize]).sqrt()).collect();
        let dev = h.device();
        let coef = Tensor::from_vec(coef, (b.edges.len(), 1), dev)?.to_dtype(h.dtype())?;
        let self_coef = Tensor::from_vec(deg.iter().map(|d| 1.0 / d).collect::<Vec<f32>>(), (n, 1), dev)?.to_dtype(h.dtype())?;
        let hw = self.lin.forward(h)?;
        let msgs = hw.index_select(&b.src, 0)?.broadcast_mul(&coef)?;
        let out = hw.broadcast_mul(&self_coef)?.index_add(&b.dst, &msgs, 0)?;
        out.broadcast_add(&self.bias)
    }
}

/// Weights: `convs.{l}.{lin.weight,bias}`, `head.lins.{0,1}`.
#[derive(Debug, Clone)]
pub struct Gcn {
    convs: Vec<GcnConv>,
    head: Mlp,
}

impl Gcn {
    /// Builds (or loads, depending on `vb`) all weights.
    pub fn new(vb: VarBuilder, cfg: &GcnConfig) -> Result<Self> {
        let convs = (0..cfg.layers)
            .map(|l| {
                let i = if l == 0 { cfg.node_dim + 3 } else { cfg.hidden };
                GcnConv::new(vb.pp(format!("convs.{l}")), i, cfg.hidden)
            })
            .collect::<Result<_>>()?;
        Ok(Self { convs, head: Mlp::new(vb.pp("head"), &[cfg.hidden, cfg.head_hidden, 1])? })
    }
}

impl GraphScorer for Gcn {
    fn logits(&self, b: &GraphBatch) -> Result<Tensor> {
        let mut h = Tensor::cat(&[&b.x, &b.centres_tensor()?], 1)?;
        for (l, conv) in self.convs.iter().enumerate() {
            if l > 0 {
                h = h.relu()?;
            }
            h = conv.forward(&h, b)?;
        }
        self.head.forward(&b.mean_pool(&h)?)?.squeeze(1)
    }
}
