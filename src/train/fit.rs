//! The training loop every network shares: seeded shuffling, Adam, a validation pass per
//! epoch, early stopping when the validation criterion stops improving, the learning curve as
//! CSV, and a checkpoint after every epoch so a killed training resumes where it stopped.
//!
//! Criterion: validation accuracy for the scorers (the paper trains "until validation accuracy
//! plateaus"), validation loss for the reconstruction networks. The weights kept are those of
//! the best epoch.
use super::metrics::{evaluate, Metrics};
use crate::rng;
use anyhow::{bail, Context, Result};
use candle_core::{Tensor, Var};
use candle_nn::VarMap;
use rand::seq::SliceRandom;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What a network is trained to do.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Objective {
    /// Success logits against labels (class-balanced BCE).
    Classify,
    /// Voxel-wise reconstruction (BCE against a target grid).
    Reconstruct,
}

/// One network's examples and how to run the network on them.
pub trait Task {
    /// Classify or reconstruct.
    fn objective(&self) -> Objective;
    /// Number of examples.
    fn len(&self) -> usize;
    /// Arrangement of example `i` (the split unit).
    fn arrangement(&self, i: usize) -> usize;
    /// Label of example `i` (classifiers).
    fn label(&self, i: usize) -> u8;
    /// Differentiable mean training loss over `items`; `pos_weight`/`neg_weight` weigh
    /// classifier examples; `step` is the optimiser's step, counted over the whole training
    /// (so a resumed one continues a schedule such as the 6gn sampler's KL warm-up).
    fn loss(&self, items: &[usize], weights: (f64, f64), step: u64) -> candle_core::Result<Tensor>;
    /// Without gradients: per-example logits (classifiers) or the summed loss (reconstruction).
    fn eval(&self, items: &[usize]) -> candle_core::Result<EvalOut>;
}

/// What an evaluation pass returns.
pub enum EvalOut {
    /// One logit per example.
    Logits(Vec<f32>),
    /// Loss summed over the examples.
    LossSum(f64),
}

/// Training settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FitConfig {
    /// Most epochs.
    pub epochs: usize,
    /// Examples per step.
    pub batch_size: usize,
    /// Adam learning rate.
    pub lr: f64,
    /// Stop after this many epochs without a better validation criterion.
    pub patience: usize,
    /// Seed of the shuffling and the initial weights.
    pub seed: u64,
    /// Share of arrangements held out for validation.
    pub val_fraction: f64,
    /// Seed of the validation split (fixed across networks, so they share held-out scenes).
    pub split_seed: u64,
    /// Steps over which the 6gn sampler's KL weight ramps up from 0 (0: none; other
    /// networks have no KL term).
    #[serde(default)]
    pub kl_warmup_steps: u64,
    /// What a classifier's best epoch and plateau are judged on (reconstruction networks:
    /// validation loss). Checkpoints from before the choice existed were judged on accuracy.
    #[serde(default = "Selection::accuracy")]
    pub select: Selection,
}

/// The validation measure a classifier is kept and stopped on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum Selection {
    /// ROC-AUC: threshold-free, the ranking a planner's choice rests on. With few positives
    /// (13% of the reflex-execution grasps) accuracy at 0.5 rewards calling every grasp a
    /// failure: an untrained g2n2 scores 0.868 on it.
    Auc,
    /// Accuracy at a 0.5 threshold (the paper's wording, on data with about as many
    /// successes as failures).
    Accuracy,
}

impl Selection {
    fn accuracy() -> Selection {
        Selection::Accuracy
    }

    /// Its value for validation metrics (accuracy where the AUC is undefined: one class).
    pub fn value(self, m: &super::metrics::Metrics) -> f64 {
        match self {
            Selection::Auc => m.auc.unwrap_or(m.accuracy),
            Selection::Accuracy => m.accuracy,
        }
    }
}

impl Default for FitConfig {
    fn default() -> Self {
        FitConfig { epochs: 30, batch_size: 64, lr: 1e-3, patience: 5, seed: 1, val_fraction: 0.1, split_seed: 1, kl_warmup_steps: 0, select: Selection::Auc }
    }
}

/// One row of the learning curve.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CurveRow {
    /// Epoch, 1-based.
    pub epoch: usize,
    /// Mean training loss of the epoch.
    pub train_loss: f64,
    /// Validation loss (mean BCE per example, unweighted for classifiers).
    pub val_loss: f64,
    /// Validation ROC-AUC (classifiers).
    pub val_auc: Option<f64>,
    /// Validation accuracy at 0.5 (classifiers).
    pub val_accuracy: Option<f64>,
    /// Validation precision at 0.5 (classifiers).
    pub val_precision: Option<f64>,
    /// Training examples per second of the epoch (forward, backward, step).
    pub train_samples_per_s: f64,
    /// Wall seconds of the epoch (training and validation).
    pub seconds: f64,
    /// The epoch's largest batch loss and largest gradient L2 norm (before Adam's step): where
    /// a training diverges, the step that did it shows here. Absent in curves from before.
    #[serde(default)]
    pub max_batch_loss: Option<f64>,
    /// See `max_batch_loss`.
    #[serde(default)]
    pub max_grad_norm: Option<f64>,
    /// Whether every validation example got the same logit (a collapsed network: its AUC is
    /// 0.5 whatever the labels). Classifiers only.
    #[serde(default)]
    pub val_collapsed: Option<bool>,
}

/// What a finished (or resumed and finished) training reports.
#[derive(Clone, Debug)]
pub struct FitReport {
    /// The curve, one row per epoch run.
    pub curve: Vec<CurveRow>,
    /// Best epoch (1-based); its weights are in the VarMap at return.
    pub best_epoch: usize,
    /// Validation metrics of the best epoch (classifiers).
    pub best_metrics: Option<Metrics>,
    /// Validation metrics of the untrained network (classifiers).
    pub untrained_metrics: Option<Metrics>,
    /// Training and validation examples.
    pub examples: (usize, usize),
    /// Training arrangements and validation arrangements.
    pub arrangements: (usize, usize),
    /// The epoch whose validation collapsed (every example one score), which ended the
    /// training; `None` when patience or the epoch cap ended it.
    pub collapsed_epoch: Option<usize>,
}

#[derive(Serialize, Deserialize)]
struct State {
    config: FitConfig,
    epochs_done: usize,
    adam_steps: u64,
    best_epoch: usize,
    best_value: f64,
    curve: Vec<CurveRow>,
    untrained: Option<MetricsRecord>,
    stopped: bool,
    /// The files carry their epoch (`weights-e3.safetensors`): state.json, written last and
    /// atomically, is what says which epoch the checkpoint holds, so a kill while the files of
    /// the next epoch are being written leaves the last one whole. Checkpoints written before
    /// this have untagged files and resume from those.
    #[serde(default)]
    tagged: bool,
}

impl State {
    fn file(&self, what: &str, epoch: usize) -> String {
        if self.tagged {
            format!("{what}-e{epoch}.safetensors")
        } else {
            format!("{what}.safetensors")
        }
    }
}

#[derive(Clone, Copy, Serialize, Deserialize)]
struct MetricsRecord {
    auc: Option<f64>,
    accuracy: f64,
    precision: Option<f64>,
    recall: Option<f64>,
    n: usize,
    positives: usize,
}

impl From<Metrics> for MetricsRecord {
    fn from(m: Metrics) -> Self {
        MetricsRecord { auc: m.auc, accuracy: m.accuracy, precision: m.precision, recall: m.recall, n: m.n, positives: m.positives }
    }
}

impl From<MetricsRecord> for Metrics {
    fn from(m: MetricsRecord) -> Self {
        Metrics { auc: m.auc, accuracy: m.accuracy, precision: m.precision, recall: m.recall, n: m.n, positives: m.positives }
    }
}

fn sigmoid(x: f32) -> f32 {
    1.0 / (1.0 + (-x).exp())
}

/// Mean unweighted BCE of logits against labels.
fn bce_of_logits(logits: &[f32], labels: &[u8]) -> f64 {
    let s: f64 = logits.iter().zip(labels).map(|(&x, &y)| (x.max(0.0) - x * y as f32 + (-x.abs()).exp().ln_1p()) as f64).sum();
    s / logits.len().max(1) as f64
}

/// Validation pass: (loss, metrics, whether every logit was the same; the last two for
/// classifiers).
fn validate(task: &dyn Task, val: &[usize], batch: usize) -> candle_core::Result<(f64, Option<Metrics>, Option<bool>)> {
    match task.objective() {
        Objective::Classify => {
            let mut logits = Vec::with_capacity(val.len());
            for chunk in val.chunks(batch.max(1)) {
                match task.eval(chunk)? {
                    EvalOut::Logits(l) => logits.extend(l),
                    EvalOut::LossSum(_) => candle_core::bail!("a classifier returned a loss"),
                }
            }
            let labels: Vec<u8> = val.iter().map(|&i| task.label(i)).collect();
            let scores: Vec<f32> = logits.iter().map(|&x| sigmoid(x)).collect();
            // (One example is not a collapse: it has nothing to be told apart from.)
            let collapsed = logits.len() > 1 && logits.windows(2).all(|w| w[0] == w[1]);
            Ok((bce_of_logits(&logits, &labels), Some(evaluate(&scores, &labels, 0.5)), Some(collapsed)))
        }
        Objective::Reconstruct => {
            let mut sum = 0.0;
            for chunk in val.chunks(batch.max(1)) {
                match task.eval(chunk)? {
                    EvalOut::LossSum(s) => sum += s,
                    EvalOut::Logits(_) => candle_core::bail!("a reconstruction network returned logits"),
                }
            }
            Ok((sum / val.len().max(1) as f64, None, None))
        }
    }
}

/// Checkpoint files of a training whose weights go to `out`.
pub struct Checkpoint {
    dir: PathBuf,
}

impl Checkpoint {
    /// `OUT.ckpt/` beside the weights.
    pub fn for_weights(out: &Path) -> Checkpoint {
        let mut s = out.as_os_str().to_owned();
        s.push(".ckpt");
        Checkpoint { dir: PathBuf::from(s) }
    }

    /// The checkpoint folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    fn path(&self, f: &str) -> PathBuf {
        self.dir.join(f)
    }

    /// Removes the checkpoint (after the final weights are written).
    pub fn remove(&self) -> Result<()> {
        if self.dir.exists() {
            std::fs::remove_dir_all(&self.dir).with_context(|| format!("removing {}", self.dir.display()))?;
        }
        Ok(())
    }
}

fn snapshot(varmap: &VarMap) -> candle_core::Result<HashMap<String, Tensor>> {
    varmap.data().lock().expect("varmap lock").iter().map(|(k, v)| Ok((k.clone(), v.as_tensor().copy()?))).collect()
}

fn restore(varmap: &VarMap, snap: &HashMap<String, Tensor>) -> candle_core::Result<()> {
    let data = varmap.data().lock().expect("varmap lock");
    for (k, v) in data.iter() {
        let t = snap.get(k).ok_or_else(|| candle_core::Error::Msg(format!("snapshot lacks {k}")))?;
        Var::set(v, t)?;
    }
    Ok(())
}

/// Trains the variables of `varmap` on `task`. Resumes from `ckpt` when it holds a training
/// with the same settings (a different one is refused, naming the checkpoint to delete).
/// `on_epoch` sees every curve row as it is made (progress for people).
pub fn fit(task: &dyn Task, varmap: &VarMap, cfg: &FitConfig, ckpt: &Checkpoint, mut on_epoch: impl FnMut(&CurveRow)) -> Result<FitReport> {
    if cfg.batch_size == 0 || cfg.epochs == 0 {
        bail!("--batch-size and --epochs must be at least 1");
    }
    if !(0.0..1.0).contains(&cfg.val_fraction) || cfg.val_fraction == 0.0 {
        bail!("--val-fraction {} must be in (0, 1)", cfg.val_fraction);
    }
    let (train, val) = super::split::split_indices((0..task.len()).map(|i| task.arrangement(i)), cfg.split_seed, cfg.val_fraction);
    if train.is_empty() || val.is_empty() {
        bail!("the split left {} training and {} validation examples: collect more arrangements or change --val-fraction", train.len(), val.len());
    }
    let count_arr = |ix: &[usize]| {
        let mut a: Vec<usize> = ix.iter().map(|&i| task.arrangement(i)).collect();
        a.sort_unstable();
        a.dedup();
        a.len()
    };
    let arrangements = (count_arr(&train), count_arr(&val));
    let weights = match task.objective() {
        Objective::Classify => {
            let pos = train.iter().filter(|&&i| task.label(i) == 1).count();
            if pos == 0 || pos == train.len() {
                bail!("the training split holds only one class ({pos} positives of {}); collect more arrangements", train.len());
            }
            // Each class carries half the loss: mean weight 1.
            let p = pos as f64 / train.len() as f64;
            (0.5 / p, 0.5 / (1.0 - p))
        }
        Objective::Reconstruct => (1.0, 1.0),
    };
    let mut adam = super::optim::Adam::new(varmap, cfg.lr)?;
    std::fs::create_dir_all(&ckpt.dir).with_context(|| format!("creating {}", ckpt.dir.display()))?;
    let state_path = ckpt.path("state.json");
    let mut state = if state_path.exists() {
        let s: State = serde_json::from_str(&std::fs::read_to_string(&state_path)?).with_context(|| format!("{} is not a training state", state_path.display()))?;
        // More epochs may be asked of a resumed training; everything else must match.
        if (FitConfig { epochs: cfg.epochs, ..s.config.clone() }) != *cfg {
            bail!("{} holds a training with other settings; delete {} to start again, or pass the same flags", ckpt.dir.display(), ckpt.dir.display());
        }
        crate::nn::checkpoint::load_into(varmap, &ckpt.path(&s.file("weights", s.epochs_done)), &candle_core::Device::Cpu)?;
        adam.load(&ckpt.path(&s.file("adam", s.epochs_done)), s.adam_steps)?;
        s
    } else {
        let (_, m, _) = validate(task, &val, cfg.batch_size)?;
        State { config: cfg.clone(), epochs_done: 0, adam_steps: 0, best_epoch: 0, best_value: f64::NEG_INFINITY, curve: Vec::new(), untrained: m.map(Into::into), stopped: false, tagged: true }
    };
    let mut best = if state.best_epoch > 0 { Some(load_snapshot(&ckpt.path(&state.file("best", state.best_epoch)))?) } else { None };
    state.config = cfg.clone();
    // A checkpoint written before collapses ended a training may hold one still running.
    state.stopped |= collapsed_epoch(&state.curve).is_some();
    while !state.stopped && state.epochs_done < cfg.epochs {
        let epoch = state.epochs_done + 1;
        let t0 = Instant::now();
        let mut order = train.clone();
        order.shuffle(&mut rng::stream(rng::derive_index(rng::derive(cfg.seed, "epoch-order"), epoch as u64)));
        let (mut loss_sum, mut max_loss, mut max_norm) = (0.0, f64::NEG_INFINITY, 0.0f64);
        for chunk in order.chunks(cfg.batch_size) {
            let loss = task.loss(chunk, weights, adam.t)?;
            let l = loss.to_scalar::<f32>()? as f64;
            loss_sum += l * chunk.len() as f64;
            max_loss = max_loss.max(l);
            max_norm = max_norm.max(adam.backward_step(&loss)?);
        }
        let train_s = t0.elapsed().as_secs_f64();
        let (val_loss, m, collapsed) = validate(task, &val, cfg.batch_size)?;
        let row = CurveRow {
            epoch,
            train_loss: loss_sum / train.len() as f64,
            val_loss,
            val_auc: m.and_then(|m| m.auc),
            val_accuracy: m.map(|m| m.accuracy),
            val_precision: m.and_then(|m| m.precision),
            train_samples_per_s: train.len() as f64 / train_s.max(1e-9),
            seconds: t0.elapsed().as_secs_f64(),
            max_batch_loss: Some(max_loss),
            max_grad_norm: Some(max_norm),
            val_collapsed: collapsed,
        };
        on_epoch(&row);
        let value = match m {
            Some(m) => cfg.select.value(&m),
            None => -val_loss,
        };
        // This epoch's files under new names, then the state that points at them, then the
        // files it no longer names.
        let (last_best, last_tagged) = (state.best_epoch, state.tagged);
        state.tagged = true;
        if value > state.best_value {
            state.best_value = value;
            state.best_epoch = epoch;
            let snap = snapshot(varmap)?;
            candle_core::safetensors::save(&snap, ckpt.path(&state.file("best", epoch)))?;
            best = Some(snap);
        } else if !last_tagged {
            if let Some(snap) = &best {
                candle_core::safetensors::save(snap, ckpt.path(&state.file("best", last_best)))?;
            }
        }
        state.curve.push(row);
        state.epochs_done = epoch;
        state.adam_steps = adam.t;
        // A collapsed network (one score for every validation example) has no active path
        // from its input to its output, and a dead ReLU layer passes no gradient back to
        // revive it: its later epochs cannot beat the best, so patience would only spend them.
        state.stopped = epoch - state.best_epoch >= cfg.patience || collapsed_epoch(&state.curve).is_some();
        varmap.save(ckpt.path(&state.file("weights", epoch)))?;
        adam.save(&ckpt.path(&state.file("adam", epoch)))?;
        crate::report::write_atomic(&state_path, serde_json::to_string_pretty(&state)?.as_bytes())?;
        let keep = [state.file("weights", epoch), state.file("adam", epoch), state.file("best", state.best_epoch)];
        for entry in std::fs::read_dir(&ckpt.dir).with_context(|| format!("reading {}", ckpt.dir.display()))? {
            let name = entry?.file_name().to_string_lossy().into_owned();
            if name.ends_with(".safetensors") && !keep.contains(&name) {
                std::fs::remove_file(ckpt.path(&name)).with_context(|| format!("removing {}", ckpt.path(&name).display()))?;
            }
        }
    }
    if let Some(snap) = &best {
        restore(varmap, snap)?;
    }
    let best_metrics = match task.objective() {
        Objective::Classify => validate(task, &val, cfg.batch_size)?.1,
        Objective::Reconstruct => None,
    };
    let collapsed_epoch = collapsed_epoch(&state.curve);
    Ok(FitReport {
        curve: state.curve,
        best_epoch: state.best_epoch,
        best_metrics,
        untrained_metrics: state.untrained.map(Into::into),
        examples: (train.len(), val.len()),
        arrangements,
        collapsed_epoch,
    })
}

/// The first epoch of `curve` whose validation collapsed.
fn collapsed_epoch(curve: &[CurveRow]) -> Option<usize> {
    curve.iter().find(|r| r.val_collapsed == Some(true)).map(|r| r.epoch)
}

fn load_snapshot(path: &Path) -> Result<HashMap<String, Tensor>> {
    candle_core::safetensors::load(path, &candle_core::Device::Cpu).with_context(|| format!("reading {}", path.display()))
}

/// The learning curve as CSV.
pub fn curve_csv(curve: &[CurveRow]) -> String {
    let f = |x: Option<f64>| x.map(|v| format!("{v:.5}")).unwrap_or_default();
    let mut s = String::from("epoch,train_loss,val_loss,val_auc,val_accuracy,val_precision,train_samples_per_s,seconds,max_batch_loss,max_grad_norm,val_collapsed\n");
    for r in curve {
        let collapsed = r.val_collapsed.map(|c| c.to_string()).unwrap_or_default();
        s.push_str(&format!(
            "{},{:.6},{:.6},{},{},{},{:.1},{:.1},{},{},{}\n",
            r.epoch,
            r.train_loss,
            r.val_loss,
            f(r.val_auc),
            f(r.val_accuracy),
            f(r.val_precision),
            r.train_samples_per_s,
            r.seconds,
            f(r.max_batch_loss),
            f(r.max_grad_norm),
            collapsed
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::train::metrics::Metrics;

    /// A one-feature linear scorer, logit `w x + b`, trained on the mean logit: its gradient
    /// is `(mean x, 1)`, known without the network.
    struct Linear1 {
        x: Vec<f32>,
        w: Tensor,
        b: Tensor,
    }

    impl Linear1 {
        fn logits(&self, items: &[usize]) -> candle_core::Result<Tensor> {
            let x = Tensor::new(items.iter().map(|&i| self.x[i]).collect::<Vec<_>>(), &candle_core::Device::Cpu)?;
            x.broadcast_mul(&self.w)?.broadcast_add(&self.b)
        }
    }

    impl Task for Linear1 {
        fn objective(&self) -> Objective {
            Objective::Classify
        }
        fn len(&self) -> usize {
            self.x.len()
        }
        fn arrangement(&self, i: usize) -> usize {
            i
        }
        fn label(&self, i: usize) -> u8 {
            (i % 2) as u8
        }
        fn loss(&self, items: &[usize], _: (f64, f64), _: u64) -> candle_core::Result<Tensor> {
            self.logits(items)?.mean_all()
        }
        fn eval(&self, items: &[usize]) -> candle_core::Result<EvalOut> {
            Ok(EvalOut::Logits(self.logits(items)?.to_vec1()?))
        }
    }

    fn fit_linear(x: Vec<f32>, epochs: usize) -> (Vec<f32>, Vec<usize>, FitReport) {
        let varmap = VarMap::new();
        let dev = candle_core::Device::Cpu;
        let w = varmap.get(1, "w", candle_nn::Init::Const(0.5), candle_core::DType::F32, &dev).unwrap();
        let b = varmap.get(1, "b", candle_nn::Init::Const(0.1), candle_core::DType::F32, &dev).unwrap();
        let task = Linear1 { x, w, b };
        let scratch = tempfile::tempdir().unwrap();
        let ckpt = Checkpoint::for_weights(&scratch.path().join("lin.safetensors"));
        let cfg = FitConfig { epochs, batch_size: 1000, val_fraction: 0.5, patience: 5, ..Default::default() };
        let (train, _) = super::super::split::split_indices((0..task.len()).map(|i| task.arrangement(i)), cfg.split_seed, cfg.val_fraction);
        let report = fit(&task, &varmap, &cfg, &ckpt, |_| {}).unwrap();
        (task.x.clone(), train, report)
    }

    #[test]
    fn the_curve_records_the_largest_gradient_norm_and_batch_loss_and_a_collapse() {
        // One step on the whole training split: gradient (mean x, 1), loss 0.5 mean x + 0.1.
        let (x, train, report) = fit_linear((0..20).map(|i| i as f32 / 10.0).collect(), 1);
        let row = report.curve[0].clone();
        let mean_x = train.iter().map(|&i| x[i] as f64).sum::<f64>() / train.len() as f64;
        let norm = (mean_x * mean_x + 1.0).sqrt();
        assert!((row.max_grad_norm.unwrap() - norm).abs() < 1e-5, "{:?} vs {norm}", row.max_grad_norm);
        assert!((row.max_batch_loss.unwrap() - (0.5 * mean_x + 0.1)).abs() < 1e-5, "{:?}", row.max_batch_loss);
        assert_eq!(row.val_collapsed, Some(false), "distinct features give distinct logits");
        assert!(curve_csv(std::slice::from_ref(&row)).lines().nth(1).unwrap().ends_with(",false"));
        // Every feature zero: one logit (b) for every example, whatever was learnt.
        let (_, _, report) = fit_linear(vec![0.0; 20], 1);
        assert_eq!(report.curve[0].val_collapsed, Some(true));
        assert_eq!(report.curve[0].val_auc, Some(0.5));
    }

    #[test]
    fn a_collapse_ends_the_training_and_is_reported_patience_alone_does_not() {
        // Collapsed from its first epoch: stopped there, though 5 epochs and patience 5 allow more.
        let (_, _, collapsed) = fit_linear(vec![0.0; 20], 5);
        assert_eq!((collapsed.curve.len(), collapsed.collapsed_epoch), (1, Some(1)));
        // A working scorer runs every epoch it is given.
        let (_, _, working) = fit_linear((0..20).map(|i| i as f32 / 10.0).collect(), 3);
        assert_eq!((working.curve.len(), working.collapsed_epoch), (3, None));
    }

    #[test]
    fn selection_judges_on_auc_or_accuracy_and_old_checkpoints_read_as_accuracy() {
        // An all-negative scorer on 13% positives: high accuracy, chance AUC.
        let trivial = Metrics { auc: Some(0.5), accuracy: 0.87, ..Default::default() };
        let ranking = Metrics { auc: Some(0.93), accuracy: 0.86, ..Default::default() };
        assert!(Selection::Auc.value(&ranking) > Selection::Auc.value(&trivial));
        assert!(Selection::Accuracy.value(&ranking) < Selection::Accuracy.value(&trivial));
        // One class in validation: no AUC, accuracy stands in.
        assert_eq!(Selection::Auc.value(&Metrics { auc: None, accuracy: 0.7, ..Default::default() }), 0.7);
        assert_eq!(FitConfig::default().select, Selection::Auc);
        // A state.json written before the choice existed was judged on accuracy, and resumes so.
        let mut old = serde_json::to_value(FitConfig::default()).unwrap();
        old.as_object_mut().unwrap().remove("select");
        assert_eq!(serde_json::from_value::<FitConfig>(old).unwrap().select, Selection::Accuracy);
    }
}
