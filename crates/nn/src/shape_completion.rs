//! The shape-completion network of the paper's sampler (Lou, Yang, Choi, ICRA 2022, Sec. III-A):
//! Conv3D(1,32,5) - ELU - MaxPool(2) - Conv3D(32,32,3) - ELU - MaxPool(2) - FC(6912,128) - ReLU -
//! FC(128,6912) - MaxUnpool(2) - ConvTranspose3D(32,32,3) - MaxUnpool(2) - ConvTranspose3D(32,1,5),
//! exactly in that order (no activation where the paper lists none). The unpooling layers reuse
//! the encoder's pooling indices. Trained with voxel-wise BCE against the complete grid.
use super::layers::{linear, ConvTranspose3d, ConvTrunk, FEATURES, TRUNK_CHANNELS, TRUNK_FLAT};
use super::ops3d;
use super::sparse::SparseGrid;
use super::sparse_decoder::{self, Unpool};
use super::sparse_train::conv_features_pooled;
use super::sparse_trunk::pack;
use candle_core::{Module, Result, Tensor};
use candle_nn::{Linear, VarBuilder};
use serde::{Deserialize, Serialize};

/// No free hyper-parameters (kept for the sidecar).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ShapeCompletionConfig {}

/// Weights: `encoder.{conv1,conv2,fc}`, `fc`, `deconv1`, `deconv2`.
#[derive(Debug, Clone)]
pub struct ShapeCompletion {
    encoder: ConvTrunk,
    fc: Linear,
    deconv1: ConvTranspose3d,
    deconv2: ConvTranspose3d,
}

impl ShapeCompletion {
    /// Builds (or loads, depending on `vb`) all weights.
    pub fn new(vb: VarBuilder, _cfg: &ShapeCompletionConfig) -> Result<Self> {
        Ok(Self {
            encoder: ConvTrunk::new(vb.pp("encoder"))?,
            fc: linear(vb.pp("fc"), FEATURES, TRUNK_FLAT)?,
            deconv1: ConvTranspose3d::new(vb.pp("deconv1"), TRUNK_CHANNELS, TRUNK_CHANNELS, 3)?,
            deconv2: ConvTranspose3d::new(vb.pp("deconv2"), TRUNK_CHANNELS, 1, 5)?,
        })
    }

    /// Partial grids `[B,1,32,32,32]` -> completed-occupancy logits `[B,1,32,32,32]`.
    pub fn forward(&self, partial: &Tensor) -> Result<Tensor> {
        let b = partial.dim(0)?;
        let t = self.encoder.forward_full(partial)?;
        let h = self.fc.forward(&t.features.relu()?)?.reshape((b, TRUNK_CHANNELS, 6, 6, 6))?;
        let h = self.deconv1.forward(&ops3d::max_unpool3d_2(&h, &t.pool2)?)?;
        self.deconv2.forward(&ops3d::max_unpool3d_2(&h, &t.pool1)?)
    }

    /// Voxel-wise BCE against the complete grid.
    pub fn loss(&self, partial: &Tensor, complete: &Tensor) -> Result<Tensor> {
        ops3d::bce_with_logits(&self.forward(partial)?, complete)
    }

    /// The decoder FC's output `[B, 6912]` and the pooling indices, from sparse partial grids.
    fn encode_sparse(&self, partial: &[SparseGrid]) -> Result<(Tensor, Unpool)> {
        let (conv, pools) = conv_features_pooled(&self.encoder, partial)?;
        let features = self.encoder.fc.forward(&conv)?;
        Ok((self.fc.forward(&features.relu()?)?, Unpool::Indices(pools)))
    }

    fn packed_decoder(&self) -> Result<Tensor> {
        pack(&[self.deconv1.weight(), self.deconv1.bias(), self.deconv2.weight(), self.deconv2.bias()])
    }

    /// [`Self::loss`] of sparse grids, the fast training path: the encoder's convs (keeping
    /// the pooling indices) and the decoder after the FC (with the BCE) run as custom ops on
    /// each grid (`sparse_train`, `sparse_decoder`); same value and gradients.
    pub fn loss_sparse(&self, partial: &[SparseGrid], complete: &[SparseGrid]) -> Result<Tensor> {
        if partial.len() != complete.len() {
            candle_core::bail!("shape completion: {} partial and {} complete grids", partial.len(), complete.len());
        }
        let (a0, unpool) = self.encode_sparse(partial)?;
        sparse_decoder::loss(&a0, &self.packed_decoder()?, unpool, complete)
    }

    /// [`Self::forward`] of sparse partial grids (inference: no gradient through the decoder).
    pub fn forward_sparse(&self, partial: &[SparseGrid]) -> Result<Tensor> {
        let (a0, unpool) = self.encode_sparse(partial)?;
        sparse_decoder::logits(&a0, &self.packed_decoder()?, &unpool)
    }
}
