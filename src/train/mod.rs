//! `clutterbench train <net>`: trains one network on a collected dataset and writes
//! `weights/next/<net>.safetensors` with its sidecar (config, provenance, validation metrics under
//! `validation`, ROC-AUC as `val_auc`), the learning curve as CSV, and a checkpoint after every
//! epoch (`<weights>.ckpt/`, removed when training ends) so a killed run resumes.
//! - [`collection`]: `clutterbench collect`, caching each arrangement's examples as it lands;
//! - [`examples`]: regenerates observations, grasp graphs and object grids from the dataset;
//! - [`items`]: what is regenerated (graphs, object grids, clouds); [`cache`]: keeps them, one
//!   file per arrangement, so they are built once;
//! - [`split`]: validation by arrangement;
//! - [`tasks`]: what each network trains on;
//! - [`fit`]: the shared loop (Adam, early stopping, curve, checkpoints);
//! - [`optim`]: seeded initialisation and Adam with savable state;
//! - [`metrics`]: ROC-AUC, accuracy, precision;
//! - [`evaluate`]: every scorer on the same held-out candidates (`clutterbench evaluate`);
//! - [`sixdof`]: the 6gn evaluator and sampler on target clouds; [`hard_negatives`] the
//!   evaluator's perturbed failures, as 6-DoF GraspNet's; [`sixdof_eval`] their
//!   held-out AUC, coverage and refinement.
pub mod cache;
pub mod collection;
pub mod evaluate;
pub mod examples;
pub mod fit;
pub mod hard_negatives;
pub mod items;
pub mod metrics;
pub mod optim;
pub mod sixdof;
pub mod sixdof_eval;
pub mod split;
pub mod tasks;

use crate::dataset::arrangement::World;
use crate::nn::checkpoint::{self, Network, Provenance};
use crate::nn::graspnet::{GraspEvaluator, GraspVae};
use crate::nn::{Fcn, Gcn, GraphScorer, Gsp, NetKind, NoMsg, ShapeCompletion, SparseEncoder, VoxelAutoencoder, G2N2};
use crate::objects::ObjectKind;
use anyhow::{bail, Context, Result};
use candle_core::Device;
use candle_nn::VarMap;
use examples::{DatasetFiles, Examples, Needs};
use fit::{Checkpoint, FitConfig, FitReport, Task};
use sixdof::GraspItem;
use std::path::{Path, PathBuf};

/// Where `train` writes learning curves by default: `results/training/<net>/`.
pub fn default_report_dir(net: NetKind) -> PathBuf {
    Path::new("results/training").join(net.name())
}

/// A training request.
pub struct TrainRequest<'a> {
    /// Which network.
    pub net: NetKind,
    /// Dataset folders (one collection, or it and its bootstrap round), trained on as one
    /// set. An arrangement's split side is a function of its index, whichever folder holds it.
    pub data: Vec<PathBuf>,
    /// Weights file to write.
    pub out: PathBuf,
    /// Folder for the learning curve and the summary.
    pub report_dir: PathBuf,
    /// The frozen encoder's weights (the autoencoder), for the graph networks.
    pub encoder: PathBuf,
    /// Start from these weights of the same network instead of the seeded initialisation
    /// (the bootstrap round continues the first round's training).
    pub init: Option<PathBuf>,
    /// Training settings.
    pub fit: FitConfig,
    /// Use only the first N arrangements of each dataset folder.
    pub max_arrangements: Option<usize>,
    /// Use at most N examples (every k-th, in dataset order).
    pub max_examples: Option<usize>,
    /// Worker threads for regeneration.
    pub jobs: usize,
    /// The training blocks.
    pub blocks: &'a [ObjectKind],
    /// The world the dataset was collected in.
    pub world: World,
    /// The command line, for the sidecar.
    pub command: String,
    /// 6gn-evaluator: hard negatives added to the training side ([`hard_negatives`];
    /// `per_positive` 0: none).
    pub hard_negatives: hard_negatives::HardNegativeConfig,
}

/// What a training produced.
pub struct TrainSummary {
    /// The fit.
    pub report: FitReport,
    /// Trainable parameters.
    pub parameters: usize,
    /// Wall seconds (regeneration, encoding, training).
    pub seconds: f64,
    /// Wall seconds regenerating examples.
    pub regenerate_seconds: f64,
}

/// Every k-th index so that at most `max` remain.
fn thin(n: usize, max: Option<usize>) -> Vec<usize> {
    match max {
        Some(m) if m < n && m > 0 => (0..m).map(|k| k * n / m).collect(),
        _ => (0..n).collect(),
    }
}

/// Trains `req.net`.
pub fn run(req: &TrainRequest<'_>) -> Result<TrainSummary> {
    let t0 = std::time::Instant::now();
    if req.fit.kl_warmup_steps > 0 && req.net != NetKind::SixDofSampler {
        bail!("--kl-warmup-steps: only {} has a KL term (training {})", NetKind::SixDofSampler, req.net);
    }
    if req.hard_negatives.per_positive > 0 && req.net != NetKind::SixDofEvaluator {
        bail!("--hard-negatives: only {} learns from hard negatives (training {})", NetKind::SixDofEvaluator, req.net);
    }
    if req.data.is_empty() {
        bail!("--data: name at least one dataset folder");
    }
    let six = req.net.is_sixdof();
    let needs = Needs { graphs: !six && req.net != NetKind::ShapeCompletion, objects: req.net == NetKind::ShapeCompletion, clouds: six };
    let is_graph_net = req.net.is_graph_scorer();
    // Per folder: its examples, and for the graph networks its node features (cached in the
    // folder, keyed by its own graphs, so adding a folder does not re-encode the others).
    let (mut ex, mut features, mut grasps) = (Examples::default(), Vec::new(), Vec::new());
    for dir in &req.data {
        let files = DatasetFiles::read(dir, &req.world)?;
        let part = examples::regenerate(&files, &req.world, req.blocks, needs, req.max_arrangements, req.jobs)?;
        if is_graph_net {
            features.extend(encoded(req, dir, &part)?);
        }
        if six {
            grasps.extend(sixdof::grasp_items(&files.candidates, &part.clouds, ex.clouds.len()));
        }
        ex.append(part);
    }
    let regenerate_seconds = t0.elapsed().as_secs_f64();
    if six {
        grasps = thin(grasps.len(), req.max_examples).into_iter().map(|i| grasps[i].clone()).collect();
    } else if req.net != NetKind::Autoencoder {
        let keep = thin(if needs.objects { ex.objects.len() } else { ex.graphs.len() }, req.max_examples);
        if needs.objects {
            ex.objects = keep.iter().map(|&i| ex.objects[i].clone()).collect();
        } else {
            ex.graphs = keep.iter().map(|&i| ex.graphs[i].clone()).collect();
            if is_graph_net {
                features = keep.iter().map(|&i| std::mem::take(&mut features[i])).collect();
            }
        }
    }
    let dev = Device::Cpu;
    let varmap = VarMap::new();
    let vb = crate::nn::init::SeededInit::var_builder(&varmap, req.fit.seed, &dev);
    let ckpt = Checkpoint::for_weights(&req.out);
    let progress = |r: &fit::CurveRow| {
        eprintln!(
            "train {}: epoch {} train loss {:.4} val loss {:.4}{} ({:.0} samples/s, {:.0} s; largest batch loss {:.3}, gradient norm {:.3}){}",
            req.net,
            r.epoch,
            r.train_loss,
            r.val_loss,
            r.val_auc.map(|a| format!(" val AUC {a:.3} acc {:.3}", r.val_accuracy.unwrap_or(0.0))).unwrap_or_default(),
            r.train_samples_per_s,
            r.seconds,
            r.max_batch_loss.unwrap_or(f64::NAN),
            r.max_grad_norm.unwrap_or(f64::NAN),
            if r.val_collapsed == Some(true) { "; COLLAPSED: every validation example got the same score" } else { "" }
        )
    };
    let fit_with = |task: &dyn Task| fit::fit(task, &varmap, &req.fit, &ckpt, progress);
    let report = match req.net {
        NetKind::Autoencoder => {
            let net = VoxelAutoencoder::new(vb, &Default::default())?;
            start_from::<VoxelAutoencoder>(&varmap, req)?;
            let all: Vec<(usize, &crate::nn::SparseGrid)> = ex.graphs.iter().flat_map(|g| g.nodes.iter().map(move |n| (g.arrangement, n))).collect();
            let grids = thin(all.len(), req.max_examples).into_iter().map(|i| all[i]).collect::<Vec<_>>();
            let r = fit_with(&tasks::AutoencoderTask { net: &net, grids })?;
            save::<VoxelAutoencoder>(&varmap, req, &r)?;
            r
        }
        NetKind::ShapeCompletion => {
            let net = ShapeCompletion::new(vb, &Default::default())?;
            start_from::<ShapeCompletion>(&varmap, req)?;
            let r = fit_with(&tasks::ShapeCompletionTask { net: &net, objects: &ex.objects })?;
            save::<ShapeCompletion>(&varmap, req, &r)?;
            r
        }
        NetKind::Gsp => {
            let net = Gsp::new(vb, &Default::default())?;
            start_from::<Gsp>(&varmap, req)?;
            let r = fit_with(&tasks::GspTask { net: &net, graphs: &ex.graphs })?;
            save::<Gsp>(&varmap, req, &r)?;
            r
        }
        NetKind::SixDofEvaluator => {
            let net = GraspEvaluator::new(vb, &Default::default())?;
            start_from::<GraspEvaluator>(&varmap, req)?;
            // Hard negatives of the training side's successes only: validation stays the
            // recorded attempts, comparable with an evaluator trained without them.
            let train_side: Vec<GraspItem> = grasps.iter().filter(|g| !split::is_validation(req.fit.split_seed, g.arrangement, req.fit.val_fraction)).cloned().collect();
            let negatives = hard_negatives::hard_negatives(&train_side, &ex.clouds, &crate::grasp::HandGeometry::default(), &req.hard_negatives, req.fit.seed);
            if req.hard_negatives.per_positive > 0 {
                eprintln!(
                    "train {}: {} hard negatives from {} successes ({} tries each)",
                    req.net,
                    negatives.len(),
                    train_side.iter().filter(|g| g.label == 1).count(),
                    req.hard_negatives.per_positive
                );
            }
            let items: Vec<GraspItem> = grasps.iter().cloned().chain(negatives).collect();
            let r = fit_with(&sixdof::EvaluatorTask { net: &net, items: &items, clouds: &ex.clouds })?;
            save::<GraspEvaluator>(&varmap, req, &r)?;
            r
        }
        NetKind::SixDofSampler => {
            let net = GraspVae::new(vb, &Default::default())?;
            start_from::<GraspVae>(&varmap, req)?;
            let items = grasps.iter().filter(|g| g.label == 1).collect();
            let r = fit_with(&sixdof::SamplerTask { net: &net, items, clouds: &ex.clouds, seed: req.fit.seed, kl_warmup_steps: req.fit.kl_warmup_steps })?;
            save::<GraspVae>(&varmap, req, &r)?;
            r
        }
        NetKind::G2n2 => graph_net::<G2N2>(vb, &varmap, req, &ex, &features, &fit_with)?,
        NetKind::G2n2NoMsg => graph_net::<NoMsg>(vb, &varmap, req, &ex, &features, &fit_with)?,
        NetKind::G2n2Fcn => graph_net::<Fcn>(vb, &varmap, req, &ex, &features, &fit_with)?,
        NetKind::G2n2Gcn => graph_net::<Gcn>(vb, &varmap, req, &ex, &features, &fit_with)?,
    };
    ckpt.remove()?;
    std::fs::create_dir_all(&req.report_dir).with_context(|| format!("creating {}", req.report_dir.display()))?;
    let curve_path = req.report_dir.join("curve.csv");
    crate::report::write_atomic(&curve_path, fit::curve_csv(&report.curve).as_bytes())?;
    write_curve_png(&req.report_dir.join("curve.png"), req.net, &report.curve)?;
    Ok(TrainSummary { parameters: checkpoint::parameter_count(&varmap), seconds: t0.elapsed().as_secs_f64(), regenerate_seconds, report })
}

/// The learning curve as PNG: losses, and for the scorers validation AUC and accuracy.
fn write_curve_png(path: &Path, net: NetKind, curve: &[fit::CurveRow]) -> Result<()> {
    use crate::report::plot::{write_panels, Panel, Series};
    let xy = |f: &dyn Fn(&fit::CurveRow) -> Option<f64>| curve.iter().filter_map(|r| f(r).map(|y| (r.epoch as f64, y))).collect::<Vec<_>>();
    let title = format!("{net} loss");
    let mut panels = vec![Panel {
        title: &title,
        y_range: None,
        series: vec![Series { label: "train", colour: [30, 90, 200], points: xy(&|r| Some(r.train_loss)) }, Series { label: "validation", colour: [220, 80, 30], points: xy(&|r| Some(r.val_loss)) }],
    }];
    if curve.iter().any(|r| r.val_auc.is_some()) {
        panels.push(Panel {
            title: "validation",
            y_range: Some((0.0, 1.0)),
            series: vec![Series { label: "auc", colour: [20, 150, 60], points: xy(&|r| r.val_auc) }, Series { label: "accuracy", colour: [140, 60, 160], points: xy(&|r| r.val_accuracy) }],
        });
    }
    write_panels(path, "epoch", &panels)
}

/// Node features of every graph of one dataset folder's examples from the frozen encoder of
/// the trained autoencoder (cached in the folder).
fn encoded(req: &TrainRequest<'_>, dir: &Path, ex: &Examples) -> Result<Vec<Vec<f32>>> {
    if !req.encoder.exists() {
        bail!(
            "{} does not exist: the graph networks use the frozen encoder of the trained autoencoder; run `clutterbench train autoencoder --data {}` first (or pass --encoder)",
            req.encoder.display(),
            dir.display()
        );
    }
    cache::node_features(&cache::dir_of(dir), &req.encoder, &ex.graphs, || {
        let (ae, _) = checkpoint::load_frozen::<VoxelAutoencoder>(&req.encoder, &Device::Cpu)?;
        let encoder = SparseEncoder::new(&ae.encoder)?;
        Ok(tasks::encode_nodes(&encoder, &ex.graphs)?)
    })
}

/// Overwrites the freshly initialised variables with those of `req.init` (when given),
/// which must be weights of the same network at the same sizes.
fn start_from<N: Network>(varmap: &VarMap, req: &TrainRequest<'_>) -> Result<()> {
    let Some(path) = &req.init else { return Ok(()) };
    let (_, init, _) = checkpoint::load::<N>(path, &Device::Cpu).map_err(|e| anyhow::anyhow!("--init {}: {e} (are these `{}` weights?)", path.display(), req.net))?;
    let from = init.data().lock().map_err(|_| anyhow::anyhow!("a poisoned lock"))?;
    for (name, var) in varmap.data().lock().map_err(|_| anyhow::anyhow!("a poisoned lock"))?.iter() {
        let Some(src) = from.get(name) else { bail!("--init {}: has no variable '{name}'", path.display()) };
        if src.shape() != var.shape() {
            bail!("--init {}: variable '{name}' is {:?}, the network's is {:?}", path.display(), src.shape().dims(), var.shape().dims());
        }
        var.set(src.as_tensor())?;
    }
    Ok(())
}

/// A graph network at the paper's sizes (its config's `Default`) on precomputed features.
fn graph_net<N: Network + GraphScorer>(
    vb: candle_nn::VarBuilder<'static>,
    varmap: &VarMap,
    req: &TrainRequest<'_>,
    ex: &Examples,
    features: &[Vec<f32>],
    fit_with: &dyn Fn(&dyn Task) -> Result<FitReport>,
) -> Result<FitReport>
where
    N::Config: Default,
{
    let cfg = N::Config::default();
    let net = N::build(vb, &cfg)?;
    start_from::<N>(varmap, req)?;
    let r = fit_with(&tasks::GraphTask { net: &net, graphs: &ex.graphs, features })?;
    save_with::<N>(varmap, &cfg, req, &r)?;
    Ok(r)
}

fn save<N: Network>(varmap: &VarMap, req: &TrainRequest<'_>, r: &FitReport) -> Result<()>
where
    N::Config: Default,
{
    save_with::<N>(varmap, &N::Config::default(), req, r)
}

/// Writes the weights and the sidecar (validation metrics of the best epoch, provenance).
fn save_with<N: Network>(varmap: &VarMap, cfg: &N::Config, req: &TrainRequest<'_>, r: &FitReport) -> Result<()> {
    let mut validation = std::collections::BTreeMap::new();
    if let Some(m) = r.best_metrics {
        if let Some(a) = m.auc {
            validation.insert("val_auc".to_string(), a);
        }
        validation.insert("val_accuracy".to_string(), m.accuracy);
        if let Some(p) = m.precision {
            validation.insert("val_precision".to_string(), p);
        }
        validation.insert("val_examples".to_string(), m.n as f64);
        validation.insert("val_positives".to_string(), m.positives as f64);
    }
    if let Some(m) = r.untrained_metrics {
        // Before training: the seeded initialisation, or the --init weights.
        let before = if req.init.is_some() { "init" } else { "untrained" };
        if let Some(a) = m.auc {
            validation.insert(format!("{before}_val_auc"), a);
        }
        validation.insert(format!("{before}_val_accuracy"), m.accuracy);
    }
    if let Some(row) = r.curve.iter().find(|c| c.epoch == r.best_epoch) {
        validation.insert("val_loss".to_string(), row.val_loss);
    }
    validation.insert("best_epoch".to_string(), r.best_epoch as f64);
    if let Some(e) = r.collapsed_epoch {
        // The training ended on this epoch's collapse, not on a plateau.
        validation.insert("collapsed_epoch".to_string(), e as f64);
    }
    if r.best_metrics.is_some() {
        // 1: the best epoch is the one of highest validation AUC; 0: of highest accuracy.
        validation.insert("selected_on_auc".to_string(), (req.fit.select == fit::Selection::Auc) as u8 as f64);
    }
    validation.insert("train_arrangements".to_string(), r.arrangements.0 as f64);
    validation.insert("val_arrangements".to_string(), r.arrangements.1 as f64);
    let prov = Provenance {
        training_examples: r.examples.0,
        epochs: r.curve.len(),
        validation,
        seed: req.fit.seed,
        command: req.command.clone(),
        git_commit: format!("{}{}", crate::provenance::GIT_COMMIT, if crate::provenance::git_dirty() == Some(false) { "" } else { "+dirty" }),
    };
    if let Some(dir) = req.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    checkpoint::save::<N>(varmap, cfg, &prov, &req.out)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dataset::{collect, CollectConfig};
    use crate::shard::Shard;
    use crate::sim::camera::CameraConfig;
    use crate::sim::execute::ExecConfig;
    use crate::sim::scene::{test_kinds, SettleConfig};

    /// A split seed whose training side holds both classes and whose validation side is not
    /// empty, for a tiny dataset.
    fn workable_split(files: &DatasetFiles, val_fraction: f64) -> u64 {
        (1..200)
            .find(|&seed| {
                let (train, val): (Vec<_>, Vec<_>) = files.candidates.iter().partition(|c| !split::is_validation(seed, c.arrangement, val_fraction));
                !val.is_empty() && train.iter().any(|c| c.label == 1) && train.iter().any(|c| c.label == 0)
            })
            .expect("some split of the tiny dataset has both classes")
    }

    #[test]
    fn every_network_trains_two_epochs_on_a_tiny_dataset_and_its_weights_load() {
        let blocks = test_kinds::three();
        let world = World { camera: CameraConfig { width: 160, height: 120, ..Default::default() }, settle: SettleConfig::default(), exec: ExecConfig::default() };
        let tmp_scratch = tempfile::tempdir().unwrap();
        let tmp = tmp_scratch.path().join("cb_train");
        let _ = std::fs::remove_dir_all(&tmp);
        let data = tmp.join("data");
        let config = CollectConfig { arrangements: 4, attempts: 4, min_objects: 4, max_objects: 7, ..Default::default() };
        collect::run(&collect::CollectRequest { config, shard: Shard::ALL, out: data.clone(), jobs: 2, blocks: &blocks, world: world.clone(), on_collected: None, completion: None }).unwrap();
        let files = DatasetFiles::read(&data, &world).unwrap();
        let split_seed = workable_split(&files, 0.5);
        let req = |net: NetKind| TrainRequest {
            net,
            data: vec![data.clone()],
            out: tmp.join(format!("w/{net}.safetensors")),
            report_dir: tmp.join(format!("r/{net}")),
            encoder: tmp.join("w/autoencoder.safetensors"),
            init: None,
            fit: FitConfig { epochs: 2, batch_size: 4, patience: 5, val_fraction: 0.5, split_seed, ..Default::default() },
            max_arrangements: None,
            max_examples: Some(8),
            jobs: 2,
            blocks: &blocks,
            world: world.clone(),
            command: "test".into(),
            hard_negatives: Default::default(),
        };
        // The graph networks need the encoder first.
        let err = run(&req(NetKind::G2n2)).err().expect("no encoder yet").to_string();
        assert!(err.contains("train autoencoder"), "{err}");
        for net in NetKind::ALL {
            let r = req(net);
            let s = run(&r).unwrap_or_else(|e| panic!("{net}: {e:#}"));
            assert_eq!(s.report.curve.len(), 2, "{net}: two epochs");
            assert!(!Checkpoint::for_weights(&r.out).dir().exists(), "{net}: checkpoint left behind");
            let curve = std::fs::read_to_string(r.report_dir.join("curve.csv")).unwrap();
            assert_eq!(curve.lines().count(), 3, "{net}: header and two rows");
            let dev = Device::Cpu;
            let side = match net {
                NetKind::Autoencoder => checkpoint::load::<VoxelAutoencoder>(&r.out, &dev).map(|x| x.2),
                NetKind::ShapeCompletion => checkpoint::load::<ShapeCompletion>(&r.out, &dev).map(|x| x.2),
                NetKind::Gsp => checkpoint::load::<Gsp>(&r.out, &dev).map(|x| x.2),
                NetKind::G2n2 => checkpoint::load::<G2N2>(&r.out, &dev).map(|x| x.2),
                NetKind::G2n2NoMsg => checkpoint::load::<NoMsg>(&r.out, &dev).map(|x| x.2),
                NetKind::G2n2Fcn => checkpoint::load::<Fcn>(&r.out, &dev).map(|x| x.2),
                NetKind::G2n2Gcn => checkpoint::load::<Gcn>(&r.out, &dev).map(|x| x.2),
                NetKind::SixDofEvaluator => checkpoint::load::<GraspEvaluator>(&r.out, &dev).map(|x| x.2),
                NetKind::SixDofSampler => checkpoint::load::<GraspVae>(&r.out, &dev).map(|x| x.2),
            }
            .unwrap_or_else(|e| panic!("{net}: weights do not load: {e}"));
            assert_eq!(side.network, net.name(), "the sidecar says which network");
            assert_eq!(side.provenance.validation.contains_key("val_auc"), net.is_classifier(), "{net}: {:?}", side.provenance.validation);
        }
        // The bootstrap round: two folders as one set, starting from the first round's weights.
        let round2 = |init: &Path| TrainRequest {
            data: vec![data.clone(), data.clone()],
            init: Some(init.to_path_buf()),
            out: tmp.join("w2/gsp.safetensors"),
            report_dir: tmp.join("r2/gsp"),
            max_examples: None,
            ..req(NetKind::Gsp)
        };
        let s = run(&round2(&req(NetKind::Gsp).out)).unwrap();
        let one = examples::regenerate(&DatasetFiles::read(&data, &world).unwrap(), &world, &blocks, Needs::GRAPHS, None, 1).unwrap();
        assert_eq!(s.report.examples.0 + s.report.examples.1, 2 * one.graphs.len(), "both folders are used");
        let side = checkpoint::load::<Gsp>(&tmp.join("w2/gsp.safetensors"), &Device::Cpu).unwrap().2;
        assert!(side.provenance.validation.contains_key("init_val_auc") && !side.provenance.validation.contains_key("untrained_val_auc"), "{:?}", side.provenance.validation);
        let err = run(&round2(&req(NetKind::G2n2).out)).err().expect("g2n2 weights are not gsp's").to_string();
        assert!(err.contains("--init") && err.contains("gsp"), "{err}");
        let _ = std::fs::remove_dir_all(&tmp);
    }

    #[test]
    fn a_resumed_training_ends_where_an_uninterrupted_one_does() {
        // Synthetic graphs: the label is whether the target's first feature is positive.
        let graphs: Vec<examples::GraphExample> = (0..48)
            .map(|i| examples::GraphExample {
                arrangement: i / 4,
                n_objects: 10,
                sampler: "uniform".into(),
                label: (i % 3 == 0) as u8,
                nodes: vec![Default::default(); 1 + i % 3],
                centres: (0..1 + i % 3).map(|k| [0.01 * k as f32, 0.0, 0.0]).collect(),
            })
            .collect();
        let features: Vec<Vec<f32>> = graphs
            .iter()
            .enumerate()
            .map(|(i, g)| (0..g.nodes.len() * crate::nn::layers::FEATURES).map(|k| if k == 0 { g.label as f32 - 0.5 } else { ((i * 31 + k) % 7) as f32 * 0.01 }).collect())
            .collect();
        let tmp_scratch = tempfile::tempdir().unwrap();
        let tmp = tmp_scratch.path().join("cb_resume");
        let _ = std::fs::remove_dir_all(&tmp);
        let cfg = FitConfig { epochs: 3, batch_size: 8, patience: 10, val_fraction: 0.3, ..Default::default() };
        let train = |epochs_first: Option<usize>, dir: &str, torn: bool, legacy: bool| {
            let varmap = VarMap::new();
            let net = Fcn::new(crate::nn::init::SeededInit::var_builder(&varmap, 5, &Device::Cpu), &Default::default()).unwrap();
            let task = tasks::GraphTask { net: &net, graphs: &graphs, features: &features };
            let ckpt = Checkpoint::for_weights(&tmp.join(dir).join("w.safetensors"));
            if let Some(e) = epochs_first {
                // The first run "is killed" after e epochs: its checkpoint stays.
                fit::fit(&task, &varmap, &FitConfig { epochs: e, ..cfg.clone() }, &ckpt, |_| {}).unwrap();
                if legacy {
                    // A checkpoint of a build before the files carried their epoch.
                    for what in ["weights", "adam", "best"] {
                        std::fs::rename(ckpt.dir().join(format!("{what}-e{e}.safetensors")), ckpt.dir().join(format!("{what}.safetensors"))).unwrap();
                    }
                    let state = ckpt.dir().join("state.json");
                    let mut v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&state).unwrap()).unwrap();
                    v.as_object_mut().unwrap().remove("tagged").unwrap();
                    std::fs::write(&state, v.to_string()).unwrap();
                }
                if torn {
                    // Killed again while writing the next epoch's files, before its state.
                    std::fs::write(ckpt.dir().join(format!("weights-e{}.safetensors", e + 1)), b"torn").unwrap();
                    std::fs::write(ckpt.dir().join(format!("adam-e{}.safetensors", e + 1)), b"torn").unwrap();
                }
            }
            let r = fit::fit(&task, &varmap, &cfg, &ckpt, |_| {}).unwrap();
            let mut w: Vec<(String, Vec<f32>)> = varmap.data().lock().unwrap().iter().map(|(k, v)| (k.clone(), v.flatten_all().unwrap().to_vec1().unwrap())).collect();
            w.sort_by(|a, b| a.0.cmp(&b.0));
            (r.curve, w)
        };
        let (curve_a, w_a) = train(None, "a", false, false);
        let (curve_b, w_b) = train(Some(1), "b", false, false);
        let (curve_c, w_c) = train(Some(1), "c", true, false);
        let (curve_d, w_d) = train(Some(1), "d", false, true);
        assert_eq!(curve_a.len(), 3);
        let losses = |c: &[fit::CurveRow]| c.iter().map(|r| (r.train_loss, r.val_loss)).collect::<Vec<_>>();
        assert_eq!(losses(&curve_a), losses(&curve_b), "same curve");
        assert_eq!(w_a, w_b, "same final weights");
        assert_eq!((losses(&curve_a), &w_a), (losses(&curve_c), &w_c), "a kill while the next epoch's files were written changed the training");
        assert_eq!((losses(&curve_a), &w_a), (losses(&curve_d), &w_d), "a checkpoint with untagged files resumed differently");
        let _ = std::fs::remove_dir_all(&tmp);
    }
}
