//! The voxel autoencoder whose encoder half is G2N2's node encoder phi_v (Lou, Yang, Choi,
//! ICRA 2022, Sec. III-B): Conv3D(1,32,5)-ELU-MaxPool-Conv3D(32,32,3)-ELU-MaxPool-FC(6912,128).
//!
//! The decoder mirrors it with FC(128,6912)-ELU-Upsample-ConvT(32,32,3)-ELU-Upsample-ConvT(32,1,5).
//! It upsamples by nearest neighbour rather than max-unpooling with the encoder's indices:
//! the indices would carry the voxel layout past the 128-d bottleneck, and the features are
//! what the graph network gets.
use super::layers::{linear, ConvTranspose3d, ConvTrunk, FEATURES, TRUNK_CHANNELS, TRUNK_FLAT};
use super::ops3d;
use super::sparse::SparseGrid;
use super::sparse_decoder::{self, Unpool};
use super::sparse_trunk::pack;
use candle_core::{Module, Result, Tensor};
use candle_nn::{Linear, VarBuilder};
use serde::{Deserialize, Serialize};

/// The autoencoder has no free hyper-parameters; the struct exists so that every network is
/// saved with a config in its sidecar.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct AutoencoderConfig {}

/// Encoder (`encoder.*`) and decoder (`decoder.*`).
#[derive(Debug, Clone)]
pub struct VoxelAutoencoder {
    /// phi_v: `[B,1,32,32,32]` -> `[B,128]`.
    pub encoder: ConvTrunk,
    fc: Linear,
    deconv1: ConvTranspose3d,
    deconv2: ConvTranspose3d,
}

impl VoxelAutoencoder {
    /// Builds (or loads, depending on `vb`) all weights.
    pub fn new(vb: VarBuilder, _cfg: &AutoencoderConfig) -> Result<Self> {
        let d = vb.pp("decoder");
        Ok(Self {
            encoder: ConvTrunk::new(vb.pp("encoder"))?,
            fc: linear(d.pp("fc"), FEATURES, TRUNK_FLAT)?,
            deconv1: ConvTranspose3d::new(d.pp("deconv1"), TRUNK_CHANNELS, TRUNK_CHANNELS, 3)?,
            deconv2: ConvTranspose3d::new(d.pp("deconv2"), TRUNK_CHANNELS, 1, 5)?,
        })
    }

    /// `[B,128]` features -> `[B,1,32,32,32]` occupancy logits.
    pub fn decode(&self, z: &Tensor) -> Result<Tensor> {
        let b = z.dim(0)?;
        let h = self.fc.forward(z)?.elu(1.0)?.reshape((b, TRUNK_CHANNELS, 6, 6, 6))?;
        let h = self.deconv1.forward_upsampled(&h)?.elu(1.0)?;
        self.deconv2.forward_upsampled(&h)
    }

    /// Reconstruction logits of `[B,1,32,32,32]` grids.
    pub fn forward(&self, grids: &Tensor) -> Result<Tensor> {
        self.decode(&self.encoder.forward(grids)?)
    }

    /// Voxel-wise BCE of the reconstruction.
    pub fn loss(&self, grids: &Tensor) -> Result<Tensor> {
        ops3d::bce_with_logits(&self.forward(grids)?, grids)
    }

    /// [`Self::loss`] of sparse grids, the fast training path: the encoder's convs and the
    /// decoder after its FC (with the BCE) run as custom ops on each grid (`sparse_train`,
    /// `sparse_decoder`); same value and gradients.
    pub fn loss_sparse(&self, grids: &[SparseGrid]) -> Result<Tensor> {
        let a0 = self.fc.forward(&self.encoder.forward_sparse(grids)?)?;
        sparse_decoder::loss(&a0, &self.packed_decoder()?, Unpool::Upsample, grids)
    }

    /// The decoder's FC layer.
    #[cfg(test)]
    pub(crate) fn decoder_fc(&self) -> &Linear {
        &self.fc
    }

    /// The decoder's transposed-conv weights packed for `sparse_decoder`.
    pub(crate) fn packed_decoder(&self) -> Result<Tensor> {
        pack(&[self.deconv1.weight(), self.deconv1.bias(), self.deconv2.weight(), self.deconv2.bias()])
    }
}
