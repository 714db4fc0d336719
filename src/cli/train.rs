//! Networks: `train`, `evaluate` (the scorers on held-out candidates), `evaluate-6gn`, and
//! `nn-parity-dump` (for benchmarks/torch_parity.py).
use super::args::TrainingWorldArgs;
use crate::nn::NetKind;
use crate::planner::spec::{weights_file, weights_file_in, WEIGHTS_DIR};
use crate::train::fit::{FitConfig, Selection};
use crate::train::{evaluate, sixdof_eval};
use anyhow::{Context, Result};
use clap::Args;
use std::path::{Path, PathBuf};

/// `train`.
#[derive(Args, Debug)]
pub struct TrainArgs {
    /// Which network.
    net: NetKind,
    /// Dataset folder (from `clutterbench collect`); repeat it to train on several as one
    /// set (a collection and its bootstrap round).
    #[arg(long, default_value = crate::dataset::TRAINING_SET)]
    data: Vec<PathBuf>,
    /// Weights file to write [default: weights/next/<NET>.safetensors].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Folder for curve.csv [default: results/training/<NET>].
    #[arg(long)]
    report_dir: Option<PathBuf>,
    /// The trained autoencoder, whose frozen encoder gives the graph networks' node features.
    #[arg(long, default_value_os_t = weights_file(NetKind::Autoencoder))]
    encoder: PathBuf,
    /// Start from these weights of the same network (e.g. the first round's, for the
    /// bootstrap round) instead of the seeded initialisation.
    #[arg(long)]
    init: Option<PathBuf>,
    /// Most epochs.
    #[arg(long, default_value_t = FitConfig::default().epochs)]
    epochs: usize,
    /// Examples per step.
    #[arg(long, default_value_t = FitConfig::default().batch_size)]
    batch_size: usize,
    /// Adam learning rate.
    #[arg(long, default_value_t = FitConfig::default().lr)]
    lr: f64,
    /// Stop after this many epochs without a better validation --select measure (loss for
    /// the reconstruction networks).
    #[arg(long, default_value_t = FitConfig::default().patience)]
    patience: usize,
    /// What a classifier's best epoch and plateau are judged on: auc (ROC-AUC, threshold-free)
    /// or accuracy (at 0.5; with few successes it rewards calling every grasp a failure).
    #[arg(long, value_enum, default_value_t = FitConfig::default().select)]
    select: Selection,
    /// Share of arrangements held out for validation.
    #[arg(long, default_value_t = FitConfig::default().val_fraction)]
    val_fraction: f64,
    /// Seed of the initial weights and the shuffling.
    #[arg(long, default_value_t = FitConfig::default().seed)]
    seed: u64,
    /// Use only the first N arrangements.
    #[arg(long)]
    max_arrangements: Option<usize>,
    /// Use at most N examples (every k-th in dataset order).
    #[arg(long)]
    max_examples: Option<usize>,
    /// 6gn-sampler: optimiser steps over which the KL weight rises from 0 to 0.01.
    #[arg(long, default_value_t = FitConfig::default().kl_warmup_steps)]
    kl_warmup_steps: u64,
    /// 6gn-evaluator: perturbed copies of each training success tried as hard negatives
    /// (kept when the target's cloud shows they collide or hold nothing), as 6-DoF
    /// GraspNet trains its evaluator; 0: none.
    #[arg(long, default_value_t = 0)]
    hard_negatives: usize,
    /// Worker threads for regenerating the examples.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    #[command(flatten)]
    world: TrainingWorldArgs,
}

pub(super) fn train(a: TrainArgs) -> Result<()> {
    use crate::train;
    let blocks = a.world.blocks()?;
    let fit = FitConfig {
        epochs: a.epochs,
        batch_size: a.batch_size,
        lr: a.lr,
        patience: a.patience,
        seed: a.seed,
        val_fraction: a.val_fraction,
        kl_warmup_steps: a.kl_warmup_steps,
        select: a.select,
        ..Default::default()
    };
    let req = train::TrainRequest {
        out: a.out.unwrap_or_else(|| weights_file(a.net)),
        report_dir: a.report_dir.unwrap_or_else(|| train::default_report_dir(a.net)),
        net: a.net,
        data: a.data,
        encoder: a.encoder,
        init: a.init,
        fit,
        max_arrangements: a.max_arrangements,
        max_examples: a.max_examples,
        jobs: a.jobs,
        blocks: &blocks,
        world: a.world.world(),
        command: std::env::args().collect::<Vec<_>>().join(" "),
        hard_negatives: train::hard_negatives::HardNegativeConfig { per_positive: a.hard_negatives, ..Default::default() },
    };
    let s = train::run(&req)?;
    let r = &s.report;
    println!(
        "{}: {} parameters, {} epochs (best {}), {} training / {} validation examples ({} / {} arrangements), {:.0} s ({:.0} s regenerating)",
        req.net,
        s.parameters,
        r.curve.len(),
        r.best_epoch,
        r.examples.0,
        r.examples.1,
        r.arrangements.0,
        r.arrangements.1,
        s.seconds,
        s.regenerate_seconds
    );
    if let Some(row) = r.curve.last() {
        println!("training speed: {:.0} samples/s (last epoch)", row.train_samples_per_s);
    }
    if let Some(e) = r.collapsed_epoch {
        println!("stopped on a collapse: epoch {e} gave every validation example the same score (the weights kept are epoch {}'s)", r.best_epoch);
    }
    let show = |m: &crate::train::metrics::Metrics| {
        format!("AUC {} accuracy {:.3} precision {}", m.auc.map(|a| format!("{a:.3}")).unwrap_or("-".into()), m.accuracy, m.precision.map(|p| format!("{p:.3}")).unwrap_or("-".into()))
    };
    if let (Some(b), Some(u)) = (&r.best_metrics, &r.untrained_metrics) {
        let before = if req.init.is_some() { "the --init weights" } else { "untrained" };
        println!("validation (threshold 0.5): trained {}; {before} {}", show(b), show(u));
    }
    println!("weights: {}; curve: {}", req.out.display(), req.report_dir.join("curve.csv").display());
    Ok(())
}

/// `evaluate`.
#[derive(Args, Debug)]
pub struct EvaluateArgs {
    /// Dataset folder; repeat it to pool several (their held-out arrangements).
    #[arg(long, default_value = crate::dataset::TRAINING_SET)]
    data: Vec<PathBuf>,
    /// Scorers, comma separated, each loaded from weights/next/<net>.safetensors.
    #[arg(long, value_delimiter = ',', default_values_t = NetKind::SCORERS, value_parser = scorer)]
    nets: Vec<NetKind>,
    /// The trained autoencoder (node features of the graph networks).
    #[arg(long, default_value_os_t = weights_file(NetKind::Autoencoder))]
    encoder: PathBuf,
    /// Folder of the weights files.
    #[arg(long, default_value = WEIGHTS_DIR)]
    weights_dir: PathBuf,
    /// Validation share, as in training.
    #[arg(long, default_value_t = FitConfig::default().val_fraction)]
    val_fraction: f64,
    /// "Dense" subset: arrangements with at least this many objects.
    #[arg(long, default_value_t = evaluate::DENSE_MIN_OBJECTS)]
    dense_min_objects: usize,
    /// Write the table here as CSV.
    #[arg(long, default_value = evaluate::DEFAULT_OUT)]
    out: PathBuf,
    /// Worker threads for regenerating the examples.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    #[command(flatten)]
    world: TrainingWorldArgs,
}

/// A candidate scorer's name (`--nets` lists only those).
fn scorer(s: &str) -> Result<NetKind, String> {
    let names = NetKind::SCORERS.map(NetKind::name);
    NetKind::SCORERS.into_iter().find(|k| k.name() == s).ok_or_else(|| format!("not a candidate scorer; one of: {}", names.join(", ")))
}

pub(super) fn evaluate(a: EvaluateArgs) -> Result<()> {
    let blocks = a.world.blocks()?;
    let nets = a.nets.iter().map(|&n| (n, weights_file_in(&a.weights_dir, n))).collect();
    let split_seed = FitConfig::default().split_seed;
    let req = evaluate::EvalRequest {
        data: a.data,
        nets,
        encoder: a.encoder,
        split_seed,
        val_fraction: a.val_fraction,
        dense_min_objects: a.dense_min_objects,
        jobs: a.jobs,
        blocks: &blocks,
        world: a.world.world(),
    };
    let text = evaluate::csv(&evaluate::run(&req)?);
    print!("{text}");
    write_creating_parent(&a.out, &text)
}

/// `evaluate-6gn`.
#[derive(Args, Debug)]
pub struct EvaluateSixDofArgs {
    /// Dataset folder; repeat it to pool several (their held-out arrangements).
    #[arg(long, default_value = crate::dataset::TRAINING_SET)]
    data: Vec<PathBuf>,
    /// Sampler weights.
    #[arg(long, default_value_os_t = weights_file(NetKind::SixDofSampler))]
    sampler: PathBuf,
    /// Evaluator weights.
    #[arg(long, default_value_os_t = weights_file(NetKind::SixDofEvaluator))]
    evaluator: PathBuf,
    /// Validation share, as in training.
    #[arg(long, default_value_t = FitConfig::default().val_fraction)]
    val_fraction: f64,
    /// Grasps sampled per held-out cloud.
    #[arg(long, default_value_t = sixdof_eval::DEFAULT_SAMPLES)]
    samples: usize,
    /// Held-out clouds sampled for coverage (the first ones with a successful attempt).
    #[arg(long, default_value_t = sixdof_eval::DEFAULT_MAX_CLOUDS)]
    max_clouds: usize,
    /// Clouds whose samples are refined.
    #[arg(long, default_value_t = sixdof_eval::DEFAULT_REFINE_CLOUDS)]
    refine_clouds: usize,
    /// Samples of each refined cloud executed with the arm as sampled and as refined, in
    /// the arrangement's recorded state (0: none): whether refinement helps in the physics.
    #[arg(long, default_value_t = sixdof_eval::DEFAULT_EXECUTE)]
    execute: usize,
    /// Write the metrics here as CSV.
    #[arg(long, default_value = sixdof_eval::DEFAULT_OUT)]
    out: PathBuf,
    /// Worker threads for regenerating the examples.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    #[command(flatten)]
    world: TrainingWorldArgs,
}

pub(super) fn evaluate_sixdof(a: EvaluateSixDofArgs) -> Result<()> {
    let blocks = a.world.blocks()?;
    let split_seed = FitConfig::default().split_seed;
    let req = sixdof_eval::SixDofEvalRequest {
        data: a.data,
        sampler: a.sampler,
        evaluator: a.evaluator,
        split_seed,
        val_fraction: a.val_fraction,
        samples: a.samples,
        max_clouds: a.max_clouds,
        refine_clouds: a.refine_clouds,
        execute: a.execute,
        jobs: a.jobs,
        blocks: &blocks,
        world: a.world.world(),
    };
    let text = sixdof_eval::csv(&sixdof_eval::run(&req)?);
    print!("{text}");
    write_creating_parent(&a.out, &text)
}

/// `nn-parity-dump`.
#[derive(Args, Debug)]
pub struct ParityDumpArgs {
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// Seed of the weights and graphs.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Grasps (and latents) per 6gn pass, as the planner's passes take them.
    #[arg(long, default_value_t = 25)]
    graspnet_batch: usize,
    /// Timed repetitions of each 6gn pass (the median is kept).
    #[arg(long, default_value_t = 5)]
    graspnet_reps: usize,
}

pub(super) fn parity_dump(a: ParityDumpArgs) -> Result<()> {
    if a.graspnet_batch == 0 || a.graspnet_reps == 0 {
        anyhow::bail!("--graspnet-batch and --graspnet-reps must be at least 1");
    }
    crate::nn::parity::dump(&a.out, a.seed)?;
    crate::nn::parity::dump_graspnet(&a.out, a.seed, a.graspnet_batch, a.graspnet_reps)
}

/// Writes `text` to `out` (atomically), creating its folder.
fn write_creating_parent(out: &Path, text: &str) -> Result<()> {
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    Ok(crate::report::write_atomic(out, text.as_bytes())?)
}
