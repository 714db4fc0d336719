//! The `FCN` ablation of G2N2 (paper, Sec. IV-D): fully connected layers on the encoded node
//! features instead of the graph network. A graph becomes a fixed-size vector of `slots` node
//! slots in batch order (the target first), each `[x_i (D), centre_i (3), present (1)]`,
//! zero-filled when absent; nodes past the last slot are dropped. Then FC layers with ReLU
//! and the same output MLP as G2N2.
use super::graph::{GraphBatch, GraphScorer};
use super::layers::Mlp;
use candle_core::{Module, Result, Tensor};
use candle_nn::VarBuilder;
use serde::{Deserialize, Serialize};

/// Sizes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FcnConfig {
    /// Node feature width D.
    pub node_dim: usize,
    /// Node slots per graph.
    pub slots: usize,
    /// Width of the FC layers.
    pub hidden: usize,
    /// Number of FC layers.
    pub layers: usize,
    /// Hidden width of the output MLP.
    pub head_hidden: usize,
}

impl Default for FcnConfig {
    fn default() -> Self {
        Self { node_dim: 128, slots: 8, hidden: 512, layers: 3, head_hidden: 256 }
    }
}

/// Weights: `body.lins.{k}`, `head.lins.{0,1}`.
#[derive(Debug, Clone)]
pub struct Fcn {
    body: Mlp,
    head: Mlp,
    cfg: FcnConfig,
}

impl Fcn {
    /// Builds (or loads, depending on `vb`) all weights.
    pub fn new(vb: VarBuilder, cfg: &FcnConfig) -> Result<Self> {
        let mut widths = vec![cfg.slots * (cfg.node_dim + 4)];
        widths.extend(std::iter::repeat_n(cfg.hidden, cfg.layers));
        Ok(Self { body: Mlp::new(vb.pp("body"), &widths)?, head: Mlp::new(vb.pp("head"), &[cfg.hidden, cfg.head_hidden, 1])?, cfg: cfg.clone() })
    }
}

impl GraphScorer for Fcn {
    fn logits(&self, b: &GraphBatch) -> Result<Tensor> {
        let (k, w) = (self.cfg.slots, self.cfg.node_dim + 4);
        let dev = b.x.device();
        let n = b.num_nodes();
        let ones = Tensor::ones((n, 1), b.x.dtype(), dev)?;
        let rows = Tensor::cat(&[&b.x, &b.centres_tensor()?, &ones], 1)?;
        let (mut keep, mut slot) = (Vec::new(), Vec::new());
        for i in 0..n {
            if (b.local[i] as usize) < k {
                keep.push(i as u32);
                slot.push(b.graph_of_node[i] * k as u32 + b.local[i]);
            }
        }
        let keep = Tensor::new(keep.as_slice(), dev)?;
        let slot = Tensor::new(slot.as_slice(), dev)?;
        let flat = Tensor::zeros((b.num_graphs * k, w), b.x.dtype(), dev)?.index_add(&slot, &rows.index_select(&keep, 0)?, 0)?.reshape((b.num_graphs, k * w))?;
        self.head.forward(&self.body.forward(&flat)?.relu()?)?.squeeze(1)
    }
}
