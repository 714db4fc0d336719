//! `clutterbench evaluate`: the trained scorers on the same held-out candidates (validation
//! arrangements of the shared split), overall and in dense clutter, so their ranking quality
//! compares on equal terms: the paper's claim in its cheapest form is that G2N2 ranks held-out
//! dense-clutter candidates better than GSP.
use super::examples::{self, DatasetFiles, GraphExample, Needs};
use super::metrics::{evaluate as metrics_of, Metrics};
use super::split::is_validation;
use crate::dataset::arrangement::World;
use crate::nn::checkpoint::{self, Network};
use crate::nn::{Fcn, Gcn, GraphScorer, Gsp, NetKind, NoMsg, SparseEncoder, VoxelAutoencoder, G2N2};
use crate::objects::ObjectKind;
use anyhow::{bail, Context, Result};
use candle_core::{Device, Tensor};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Where `evaluate` writes its table by default.
pub const DEFAULT_OUT: &str = "results/training/heldout.csv";
/// The "dense" subset by default: arrangements with at least this many objects.
pub const DENSE_MIN_OBJECTS: usize = 25;

/// An evaluation request.
pub struct EvalRequest<'a> {
    /// Dataset folders (their held-out arrangements are pooled).
    pub data: Vec<PathBuf>,
    /// (scorer name, weights) pairs; scorer names as in `train`.
    pub nets: Vec<(NetKind, PathBuf)>,
    /// The autoencoder whose encoder makes the graph networks' node features.
    pub encoder: PathBuf,
    /// Split seed and validation share (as in training).
    pub split_seed: u64,
    /// Validation share.
    pub val_fraction: f64,
    /// "Dense" = arrangements with at least this many objects.
    pub dense_min_objects: usize,
    /// Worker threads for regeneration.
    pub jobs: usize,
    /// The training blocks.
    pub blocks: &'a [ObjectKind],
    /// The world the dataset was collected in.
    pub world: World,
}

/// One row: a scorer on a subset of the held-out candidates.
#[derive(Clone, Debug)]
pub struct EvalRow {
    /// Scorer.
    pub net: NetKind,
    /// `all`, `dense`, a sampler name, or `dense/<sampler>`.
    pub subset: String,
    /// Its metrics at threshold 0.5.
    pub metrics: Metrics,
}

fn load<N: Network>(path: &Path) -> Result<N> {
    Ok(checkpoint::load_frozen::<N>(path, &Device::Cpu).with_context(|| format!("loading {}", path.display()))?.0)
}

fn sigmoid(v: Vec<f32>) -> Vec<f32> {
    v.into_iter().map(|x| 1.0 / (1.0 + (-x).exp())).collect()
}

/// Success probabilities of a graph scorer on `graphs` with node features `features` (the
/// frozen encoder's, see [`super::tasks::encode_nodes`]), 256 graphs per batch.
fn graph_scores<N: GraphScorer>(net: &N, graphs: &[GraphExample], features: &[Vec<f32>]) -> Result<Vec<f32>> {
    let mut out = Vec::with_capacity(graphs.len());
    for start in (0..graphs.len()).step_by(256) {
        let items = start..(start + 256).min(graphs.len());
        out.extend(net.score_graphs(&super::tasks::feature_batch(graphs, features, items)?)?);
    }
    Ok(out)
}

/// Success probabilities of GSP on the target grids of `graphs`.
fn gsp_scores(net: &Gsp, graphs: &[GraphExample]) -> Result<Vec<f32>> {
    let enc = SparseEncoder::new(net.trunk())?;
    let mut out = Vec::with_capacity(graphs.len());
    for chunk in graphs.chunks(256) {
        let grids: Vec<_> = chunk.iter().map(|g| g.nodes[0].clone()).collect();
        let logits: Tensor = net.head_logits(&enc.encode(&grids)?)?;
        out.extend(sigmoid(logits.to_vec1()?));
    }
    Ok(out)
}

/// Scores every named network on the held-out candidates; writes nothing.
pub fn run(req: &EvalRequest<'_>) -> Result<Vec<EvalRow>> {
    // Per folder: its held-out arrangements' examples; the graph networks' node features are
    // encoded once per folder (and cached there) on first need.
    let mut parts = Vec::new();
    for dir in &req.data {
        let mut files = DatasetFiles::read(dir, &req.world)?;
        files.arrangements.retain(|a| is_validation(req.split_seed, a.index, req.val_fraction));
        if files.arrangements.is_empty() {
            bail!("{} has no held-out arrangement under this split; collect more", dir.display());
        }
        let ex = examples::regenerate(&files, &req.world, req.blocks, Needs::GRAPHS, None, req.jobs)?;
        parts.push((dir, ex));
    }
    let graphs: Vec<GraphExample> = parts.iter().flat_map(|(_, ex)| ex.graphs.iter().cloned()).collect();
    let labels: Vec<u8> = graphs.iter().map(|g| g.label).collect();
    let dense: Vec<bool> = graphs.iter().map(|g| g.n_objects >= req.dense_min_objects).collect();
    let mut samplers: Vec<String> = graphs.iter().map(|g| g.sampler.clone()).collect();
    samplers.sort();
    samplers.dedup();
    let features = std::cell::OnceCell::new();
    let features = || -> Result<&Vec<Vec<f32>>> {
        if let Some(f) = features.get() {
            return Ok(f);
        }
        if !req.encoder.exists() {
            bail!("{} does not exist: the graph networks need the trained autoencoder (`clutterbench train autoencoder`) or --encoder", req.encoder.display());
        }
        let encoder = SparseEncoder::new(&load::<VoxelAutoencoder>(&req.encoder)?.encoder)?;
        let mut all = Vec::new();
        for (dir, ex) in &parts {
            all.extend(super::cache::node_features(&super::cache::dir_of(dir), &req.encoder, &ex.graphs, || Ok(super::tasks::encode_nodes(&encoder, &ex.graphs)?))?);
        }
        Ok(features.get_or_init(|| all))
    };
    let mut rows = Vec::new();
    for (name, path) in &req.nets {
        let scores = match name {
            NetKind::Gsp => gsp_scores(&load::<Gsp>(path)?, &graphs)?,
            NetKind::G2n2 => graph_scores(&load::<G2N2>(path)?, &graphs, features()?)?,
            NetKind::G2n2NoMsg => graph_scores(&load::<NoMsg>(path)?, &graphs, features()?)?,
            NetKind::G2n2Fcn => graph_scores(&load::<Fcn>(path)?, &graphs, features()?)?,
            NetKind::G2n2Gcn => graph_scores(&load::<Gcn>(path)?, &graphs, features()?)?,
            other => bail!("--nets: '{other}' is not a candidate scorer ({})", NetKind::SCORERS.map(NetKind::name).join(", ")),
        };
        // Per sampler too: the samplers' success rates differ, so a scorer that only told them
        // apart would rank the mixture well; within one sampler it cannot.
        let mut subsets = vec![("all".to_string(), vec![true; scores.len()]), ("dense".to_string(), dense.clone())];
        for s in &samplers {
            subsets.push((s.clone(), graphs.iter().map(|g| &g.sampler == s).collect()));
            subsets.push((format!("dense/{s}"), graphs.iter().zip(&dense).map(|(g, d)| *d && &g.sampler == s).collect()));
        }
        for (subset, keep) in subsets {
            let s: Vec<f32> = scores.iter().zip(&keep).filter(|p| *p.1).map(|p| *p.0).collect();
            let l: Vec<u8> = labels.iter().zip(&keep).filter(|p| *p.1).map(|p| *p.0).collect();
            rows.push(EvalRow { net: *name, subset, metrics: metrics_of(&s, &l, 0.5) });
        }
    }
    Ok(rows)
}

/// The rows as CSV.
pub fn csv(rows: &[EvalRow]) -> String {
    let f = |x: Option<f64>| x.map(|v| format!("{v:.4}")).unwrap_or_default();
    let mut s = String::from("net,subset,candidates,positives,auc,accuracy,precision,recall\n");
    for r in rows {
        let m = &r.metrics;
        let _ = writeln!(s, "{},{},{},{},{},{:.4},{},{}", r.net, r.subset, m.n, m.positives, f(m.auc), m.accuracy, f(m.precision), f(m.recall));
    }
    s
}
