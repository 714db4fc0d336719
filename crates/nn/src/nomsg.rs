//! The `noMsg` ablation of G2N2 (paper, Sec. IV-D): message passing switched off. Each layer is
//! a GENConv without its aggregation term, `x_i' = MLP(lin_dst(x_i))`, so every node is
//! transformed alone; then the same mean pooling and output MLP as G2N2.
use super::graph::{GraphBatch, GraphScorer};
use super::layers::{linear, Mlp};
use candle_core::{Module, Result, Tensor};
use candle_nn::{Linear, VarBuilder};
use serde::{Deserialize, Serialize};

/// Sizes (G2N2's defaults).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NoMsgConfig {
    /// Node feature width D.
    pub node_dim: usize,
    /// Layer width H.
    pub hidden: usize,
    /// Number of node layers.
    pub layers: usize,
    /// Hidden width of the output MLP.
    pub head_hidden: usize,
}

impl Default for NoMsgConfig {
    fn default() -> Self {
        Self { node_dim: 128, hidden: 512, layers: 3, head_hidden: 256 }
    }
}

#[derive(Debug, Clone)]
struct NodeLayer {
    lin_dst: Option<Linear>,
    mlp: Mlp,
}

/// Weights: `layers.{l}.{lin_dst,mlp}`, `head.lins.{0,1}`.
#[derive(Debug, Clone)]
pub struct NoMsg {
    layers: Vec<NodeLayer>,
    head: Mlp,
}

impl NoMsg {
    /// Builds (or loads, depending on `vb`) all weights.
    pub fn new(vb: VarBuilder, cfg: &NoMsgConfig) -> Result<Self> {
        let mut layers = Vec::new();
        for l in 0..cfg.layers {
            let v = vb.pp(format!("layers.{l}"));
            let i = if l == 0 { cfg.node_dim } else { cfg.hidden };
            let lin_dst = if i != cfg.hidden { Some(linear(v.pp("lin_dst"), i, cfg.hidden)?) } else { None };
            layers.push(NodeLayer { lin_dst, mlp: Mlp::new(v.pp("mlp"), &[cfg.hidden, 2 * cfg.hidden, cfg.hidden])? });
        }
        Ok(Self { layers, head: Mlp::new(vb.pp("head"), &[cfg.hidden, cfg.head_hidden, 1])? })
    }
}

impl GraphScorer for NoMsg {
    fn logits(&self, b: &GraphBatch) -> Result<Tensor> {
        let mut h = b.x.clone();
        for (l, layer) in self.layers.iter().enumerate() {
            if l > 0 {
                h = h.relu()?;
            }
            if let Some(lin) = &layer.lin_dst {
                h = lin.forward(&h)?;
            }
            h = layer.mlp.forward(&h)?;
        }
        self.head.forward(&b.mean_pool(&h)?)?.squeeze(1)
    }
}
