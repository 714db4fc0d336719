//! GSP, the grasp stability predictor (Lou et al., ICRA 2020) as the G2N2 paper's baseline: the
//! paper's 3D convolutional trunk on the target's grasp-frame grid, then an MLP head giving a
//! success logit. Object-centric: it sees only the target's voxels.
use super::layers::{ConvTrunk, Mlp, FEATURES};
use super::sparse::SparseGrid;
use candle_core::{Module, Result, Tensor};
use candle_nn::VarBuilder;
use serde::{Deserialize, Serialize};

/// Head widths.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GspConfig {
    /// Hidden width of the head: ReLU - FC(128, hidden) - ReLU - FC(hidden, 1).
    pub head_hidden: usize,
}

impl Default for GspConfig {
    fn default() -> Self {
        Self { head_hidden: 64 }
    }
}

/// Weights `trunk.*`, `head.lins.{0,1}`.
#[derive(Debug, Clone)]
pub struct Gsp {
    trunk: ConvTrunk,
    head: Mlp,
}

impl Gsp {
    /// Builds (or loads, depending on `vb`) all weights.
    pub fn new(vb: VarBuilder, cfg: &GspConfig) -> Result<Self> {
        Ok(Self { trunk: ConvTrunk::new(vb.pp("trunk"))?, head: Mlp::new(vb.pp("head"), &[FEATURES, cfg.head_hidden, 1])? })
    }

    /// `[B,1,32,32,32]` grasp-frame grids -> `[B]` success logits.
    pub fn forward(&self, grids: &Tensor) -> Result<Tensor> {
        self.head_logits(&self.trunk.forward(grids)?)
    }

    /// The trunk (for a [`super::SparseEncoder`] of it: the fast forward path).
    pub fn trunk(&self) -> &ConvTrunk {
        &self.trunk
    }

    /// Success logits `[B]` from trunk features `[B, 128]`.
    pub fn head_logits(&self, features: &Tensor) -> Result<Tensor> {
        self.head.forward(&features.relu()?)?.squeeze(1)
    }

    /// [`Self::forward`] on sparse grids, the fast training path (same logits).
    pub fn forward_sparse(&self, grids: &[SparseGrid]) -> Result<Tensor> {
        self.head_logits(&self.trunk.forward_sparse(grids)?)
    }

    /// Success probabilities.
    pub fn score(&self, grids: &Tensor) -> Result<Vec<f32>> {
        candle_nn::ops::sigmoid(&self.forward(grids)?)?.to_dtype(candle_core::DType::F32)?.to_vec1()
    }
}
