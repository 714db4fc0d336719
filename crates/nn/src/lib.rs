//! The networks, on candle (CPU): 3D convolution building blocks, the voxel autoencoder
//! (node encoder phi_v), the shape-completion network, GSP, G2N2 and its ablations.
//!
//! # Using a trained scorer (what the planners call)
//! ```no_run
//! use clutterbench_nn::{checkpoint, GraphBatch, GraphScorer, SparseEncoder, SparseGrid, G2N2, VoxelAutoencoder};
//! # fn main() -> anyhow::Result<()> {
//! let dev = candle_core::Device::Cpu;
//! let (ae, _, _) = checkpoint::load::<VoxelAutoencoder>("runs/ae.safetensors".as_ref(), &dev)?;
//! let (g2n2, _, _) = checkpoint::load::<G2N2>("runs/g2n2.safetensors".as_ref(), &dev)?;
//! let encoder = SparseEncoder::new(&ae.encoder)?;          // once
//! // Per planning step: one grid and one centre per node, graphs stacked, target node first.
//! let grids: Vec<SparseGrid> = vec![SparseGrid::default(); 12];
//! let centres = vec![[0.0f32; 3]; 12];
//! let batch = GraphBatch::from_grids(&encoder, &grids, centres, &[6, 6])?;
//! let p: Vec<f32> = g2n2.score_graphs(&batch)?;          // P(success) per candidate graph
//! # Ok(()) }
//! ```
//! - Every network: a serde config struct (`Default` = the paper's sizes) and
//!   `Network::new(vb: VarBuilder, &cfg)`; weight names mirror the struct tree (and PyTorch /
//!   PyG's state-dict names).
//! - [`GraphBatch`]: node features `[N, 128]`, node centres, graph of each node, directed edge
//!   list; [`GraphBatch::fully_connected`] builds the paper's complete graphs.
//! - [`GraphScorer`] (`logits`, `score_graphs`): [`G2N2`], [`NoMsg`], [`Fcn`], [`Gcn`].
//! - [`Gsp::score`] for the object-centric baseline; [`ShapeCompletion::forward`] for the sampler.
//! - [`SparseEncoder`]: the fast forward-only phi_v on [`SparseGrid`]s (equal to the dense
//!   `ConvTrunk` forward).
//! - Training on [`SparseGrid`]s: [`ConvTrunk::forward_sparse`], [`Gsp::forward_sparse`],
//!   [`VoxelAutoencoder::loss_sparse`], [`ShapeCompletion::loss_sparse`] ([`sparse_train`]: the
//!   conv layers as one custom op with its own backward; `sparse_decoder`: both decoders after
//!   their FC, with the voxel BCE, as another; values and gradients equal the dense autograd
//!   path). [`ShapeCompletion::forward_sparse`] for inference.
//! - [`checkpoint`]: `save` / `load` safetensors with a JSON sidecar (config, provenance).
//! - [`ops3d::bce_with_logits`]: the stable BCE used by every loss.
//!
//! # Choices where the paper is silent (write-up for the README)
//! - Edge attribute of edge j -> i: `(c_i - c_j, |c_i - c_j|)`, grasp frame, metres.
//! - phi_e = Linear(4,128)-ReLU-Linear(128,128); phi_o = Linear(512,256)-ReLU-Linear(256,1);
//!   GENConv update MLP = Linear(H,2H)-ReLU-Linear(2H,H) without normalisation (PyG's default
//!   is batch norm; without it the scorer's output for one candidate does not depend on the
//!   rest of the batch). ReLU between GENConv layers, none after the last (pooling follows).
//! - Softmax temperature per channel, initialised to 1 (PyG's `learn_t` default is a scalar).
//! - Autoencoder decoder: nearest upsampling, not unpooling with the encoder's indices (they
//!   would leak voxel layout past the bottleneck). Shape completion uses unpooling as given.
//! - GSP head: ReLU-FC(128,64)-ReLU-FC(64,1) on the trunk's 128 features.
//! - FCN: 8 node slots (target first) of `[x, centre, present]`, FC 1056-512-512-512.
//! - GCN: `[x, centre]` node input (GCN has no edge features), symmetric normalisation with
//!   self loops.
//! - The target is the first node of each graph.
//!
//! Files: [`ops3d`] (conv3d, pooling, unpooling, transposed conv), [`layers`] (shared trunk),
//! one file per network, [`kind`] (their names), [`graph`] (batch type), [`sparse`] and [`sparse_train`] (the kernels in
//! `sparse_trunk.rs`, the decoders' in `sparse_decoder.rs`), [`checkpoint`], [`parity`].
#![warn(missing_docs)]

pub mod autoencoder;
pub mod bridge;
pub mod chain_matmul;
pub mod checkpoint;
pub mod fcn;
pub mod fused;
pub mod g2n2;
pub mod gcn;
pub mod graph;
pub mod graspnet;
pub mod gsp;
pub mod init;
pub mod kind;
pub mod layers;
pub mod nomsg;
pub mod ops3d;
pub mod parity;
pub mod point_ops;
pub mod pointnet;
pub mod shape_completion;
pub mod sparse;
mod sparse_decoder;
pub mod sparse_train;
mod sparse_trunk;
#[cfg(test)]
mod tests;

pub use autoencoder::{AutoencoderConfig, VoxelAutoencoder};
pub use checkpoint::{Network, Provenance, Sidecar, WeightsError};
pub use fcn::{Fcn, FcnConfig};
pub use g2n2::{Aggregation, G2N2Config, GenConv, G2N2};
pub use gcn::{Gcn, GcnConfig};
pub use graph::{GraphBatch, GraphScorer};
pub use gsp::{Gsp, GspConfig};
pub use kind::NetKind;
pub use layers::ConvTrunk;
pub use nomsg::{NoMsg, NoMsgConfig};
pub use shape_completion::{ShapeCompletion, ShapeCompletionConfig};
pub use sparse::{SparseEncoder, SparseGrid};
#[doc(hidden)]
pub use sparse_trunk::allow_avx512;
