//! Saving and loading network weights: `NAME.safetensors` plus a JSON sidecar
//! `NAME.safetensors.json` that says what the weights are and where they came from.
//!
//! Loading builds the network from the sidecar's config, then checks every tensor the network
//! asks for against the file (present, same shape) before copying it, so a wrong or corrupt
//! file is an error naming the file and the tensor, never a panic.
use super::autoencoder::{AutoencoderConfig, VoxelAutoencoder};
use super::fcn::{Fcn, FcnConfig};
use super::g2n2::{G2N2Config, G2N2};
use super::gcn::{Gcn, GcnConfig};
use super::gsp::{Gsp, GspConfig};
use super::nomsg::{NoMsg, NoMsgConfig};
use super::shape_completion::{ShapeCompletion, ShapeCompletionConfig};
use candle_core::{DType, Device, Tensor};
use candle_nn::{VarBuilder, VarMap};
use serde::{de::DeserializeOwned, Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

/// Why weights could not be saved or loaded.
#[derive(Debug, thiserror::Error)]
pub enum WeightsError {
    /// The file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// The file is not a valid safetensors file (truncated, overwritten, not safetensors).
    #[error("{path}: not a readable safetensors file ({reason})")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// What the parser said.
        reason: String,
    },
    /// The network needs a tensor the file lacks (a file for another network or config).
    #[error("{path}: tensor `{name}` is missing (weights for another network or config?)")]
    Missing {
        /// The file.
        path: PathBuf,
        /// The tensor name.
        name: String,
    },
    /// A tensor has another shape than the network's config gives.
    #[error("{path}: tensor `{name}` has shape {found:?}, the network expects {expected:?}")]
    Shape {
        /// The file.
        path: PathBuf,
        /// The tensor name.
        name: String,
        /// Shape the network was built with.
        expected: Vec<usize>,
        /// Shape in the file.
        found: Vec<usize>,
    },
    /// The sidecar is missing, unreadable, for another network, or its config does not parse.
    #[error("{path}: bad sidecar: {reason}")]
    Sidecar {
        /// The sidecar file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// candle failed while building the network or copying values.
    #[error("{path}: {source}")]
    Candle {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: candle_core::Error,
    },
}

/// What is stored next to the weights.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sidecar {
    /// Which network ([`crate::NetKind::name`] of [`Network::KIND`]).
    pub network: String,
    /// The network's config as JSON.
    pub config: serde_json::Value,
    /// How the weights were trained (flattened into the sidecar's top level).
    #[serde(flatten)]
    pub provenance: Provenance,
}

/// Provenance of a training run: everything in a [`Sidecar`] but the network and config.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// Training examples used.
    pub training_examples: usize,
    /// Epochs trained.
    pub epochs: usize,
    /// Validation metrics by name.
    pub validation: BTreeMap<String, f64>,
    /// Seed of the training run.
    pub seed: u64,
    /// Command line that produced the weights.
    pub command: String,
    /// Git commit of the training code.
    pub git_commit: String,
}

/// A network that can be saved and loaded.
pub trait Network: Sized {
    /// Its config, stored in the sidecar.
    type Config: Serialize + DeserializeOwned + Clone;
    /// Which network: its name is stored in the sidecar, and loading checks it.
    const KIND: crate::NetKind;
    /// Builds the network from `vb`.
    fn build(vb: VarBuilder, cfg: &Self::Config) -> candle_core::Result<Self>;
}

macro_rules! network {
    ($t:ty, $c:ty, $k:ident) => {
        impl Network for $t {
            type Config = $c;
            const KIND: crate::NetKind = crate::NetKind::$k;
            fn build(vb: VarBuilder, cfg: &$c) -> candle_core::Result<Self> {
                <$t>::new(vb, cfg)
            }
        }
    };
}
network!(VoxelAutoencoder, AutoencoderConfig, Autoencoder);
network!(ShapeCompletion, ShapeCompletionConfig, ShapeCompletion);
network!(super::graspnet::GraspEvaluator, super::graspnet::GraspNetConfig, SixDofEvaluator);
network!(super::graspnet::GraspVae, super::graspnet::GraspNetConfig, SixDofSampler);
network!(Gsp, GspConfig, Gsp);
network!(G2N2, G2N2Config, G2n2);
network!(NoMsg, NoMsgConfig, G2n2NoMsg);
network!(Fcn, FcnConfig, G2n2Fcn);
network!(Gcn, GcnConfig, G2n2Gcn);

/// The sidecar's path: the weights path with `.json` appended.
pub fn sidecar_path(weights: &Path) -> PathBuf {
    let mut s = weights.as_os_str().to_owned();
    s.push(".json");
    PathBuf::from(s)
}

/// Writes `varmap` to `path` and its sidecar next to it.
pub fn save<N: Network>(varmap: &VarMap, cfg: &N::Config, prov: &Provenance, path: &Path) -> Result<(), WeightsError> {
    varmap.save(path).map_err(|source| WeightsError::Candle { path: path.into(), source })?;
    let side =
        Sidecar { network: N::KIND.name().into(), config: serde_json::to_value(cfg).map_err(|e| WeightsError::Sidecar { path: sidecar_path(path), reason: e.to_string() })?, provenance: prov.clone() };
    let sp = sidecar_path(path);
    let text = serde_json::to_string_pretty(&side).expect("sidecar serialises");
    std::fs::write(&sp, text).map_err(|source| WeightsError::Io { path: sp, source })
}

/// Reads a sidecar and checks that it belongs to network `N`.
pub fn read_sidecar<N: Network>(weights: &Path) -> Result<(Sidecar, N::Config), WeightsError> {
    let sp = sidecar_path(weights);
    let bad = |reason: String| WeightsError::Sidecar { path: sp.clone(), reason };
    let text = std::fs::read_to_string(&sp).map_err(|e| bad(e.to_string()))?;
    let side: Sidecar = serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?;
    if side.network != N::KIND.name() && side.network != N::KIND.former_sidecar_name() {
        return Err(bad(format!("weights are for `{}`, not `{}`", side.network, N::KIND)));
    }
    let cfg = serde_json::from_value(side.config.clone()).map_err(|e| bad(format!("config: {e}")))?;
    Ok((side, cfg))
}

/// Loads network `N` from `path` and its sidecar. The returned `VarMap` holds the weights
/// (trainable, e.g. for fine-tuning).
pub fn load<N: Network>(path: &Path, dev: &Device) -> Result<(N, VarMap, Sidecar), WeightsError> {
    let (net, varmap, side, _) = load_trainable::<N>(path, dev)?;
    Ok((net, varmap, side))
}

/// [`load`], with the sidecar's config.
fn load_trainable<N: Network>(path: &Path, dev: &Device) -> Result<(N, VarMap, Sidecar, N::Config), WeightsError> {
    let (side, cfg) = read_sidecar::<N>(path)?;
    let varmap = VarMap::new();
    let net = N::build(VarBuilder::from_varmap(&varmap, DType::F32, dev), &cfg).map_err(|source| WeightsError::Candle { path: path.into(), source })?;
    load_into(&varmap, path, dev)?;
    Ok((net, varmap, side, cfg))
}

/// Loads network `N` from `path` for inference: the same checks as [`load`], but the weights
/// are plain tensors, not trainable variables. (A candle op on a variable records its inputs
/// for the backward pass, so a forward pass over trainable weights keeps every intermediate
/// tensor alive until its output is dropped: 600 MB of G2N2's activations on a block-dense
/// trial.) The outputs are the same to the bit.
pub fn load_frozen<N: Network>(path: &Path, dev: &Device) -> Result<(N, Sidecar), WeightsError> {
    // Built over variables first, so names and shapes are checked as `load` checks them.
    let (_, varmap, side, cfg) = load_trainable::<N>(path, dev)?;
    let net = N::build(frozen(&varmap, dev), &cfg).map_err(|source| WeightsError::Candle { path: path.into(), source })?;
    Ok((net, side))
}

/// A builder over plain-tensor copies of `varmap`'s variables: a network built on it holds
/// its weights as [`load_frozen`] gives them (no variable, so no gradient of its own).
pub fn frozen(varmap: &VarMap, dev: &Device) -> VarBuilder<'static> {
    let tensors: HashMap<String, Tensor> = varmap.data().lock().expect("varmap lock").iter().map(|(k, v)| (k.clone(), v.as_tensor().detach())).collect();
    VarBuilder::from_tensors(tensors, DType::F32, dev)
}

/// Copies every variable of `varmap` from the safetensors file at `path`, after checking names
/// and shapes. Extra tensors in the file are ignored.
pub fn load_into(varmap: &VarMap, path: &Path, dev: &Device) -> Result<(), WeightsError> {
    let bytes = std::fs::read(path).map_err(|source| WeightsError::Io { path: path.into(), source })?;
    let tensors = candle_core::safetensors::load_buffer(&bytes, dev).map_err(|e| WeightsError::Corrupt { path: path.into(), reason: e.to_string() })?;
    let data = varmap.data().lock().expect("varmap lock");
    let mut names: Vec<&String> = data.keys().collect();
    names.sort();
    for name in names {
        let var = &data[name];
        let t = tensors.get(name).ok_or_else(|| WeightsError::Missing { path: path.into(), name: name.clone() })?;
        if t.dims() != var.dims() {
            return Err(WeightsError::Shape { path: path.into(), name: name.clone(), expected: var.dims().to_vec(), found: t.dims().to_vec() });
        }
        let t = t.to_dtype(var.dtype()).map_err(|source| WeightsError::Candle { path: path.into(), source })?;
        var.set(&t).map_err(|source| WeightsError::Candle { path: path.into(), source })?;
    }
    Ok(())
}

/// Number of scalar parameters in `varmap`.
pub fn parameter_count(varmap: &VarMap) -> usize {
    varmap.all_vars().iter().map(|v| v.elem_count()).sum()
}
