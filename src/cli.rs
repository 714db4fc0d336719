//! Command-line interface: clap derive types and dispatch. No logic lives here beyond
//! turning arguments into library calls. [`main`] is the whole `clutterbench` program, so a
//! binary of your own can register planners first and then be the same tool
//! (`examples/custom_planner.rs`).
// Doc comments here are clap's help texts; flattened groups and the command enum have none.
#![allow(missing_docs)]
use crate::harness::object_source::ObjectSource;
use crate::sim::camera::CameraConfig;
use crate::sim::depth_noise::DepthNoise;
use crate::sim::reflex::{ReflexConfig, ReflexThresholds};
use crate::sim::scenario::Scenario;
use crate::sim::scene::{Scene, SettleConfig};
use anyhow::{bail, Context, Result};
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// Benchmark harness for target-driven 6-DoF grasping in dense clutter (MuJoCo).
#[derive(Parser, Debug)]
#[command(name = "clutterbench", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// Where objects come from.
#[derive(Args, Debug, Clone)]
pub struct ObjectArgs {
    /// Object library root holding blocks/ and novel/ folders of URDF files; for the
    /// custom-normal, custom-medium and custom-dense scenarios, your own set: one URDF, or
    /// one subfolder holding a URDF and its meshes, per kind (README: your own objects).
    #[arg(long, value_name = "DIR")]
    pub objects: Option<PathBuf>,
    /// Only this kind is ever the target (default: drawn from every kind on the table).
    #[arg(long, value_name = "KIND")]
    pub target_kind: Option<String>,
    /// Refuse a non-convex collision mesh instead of decomposing it into convex parts.
    #[arg(long)]
    pub exact_collision: bool,
}

impl ObjectArgs {
    fn source(&self) -> ObjectSource {
        let load = crate::objects::LoadOptions { exact_collision: self.exact_collision };
        ObjectSource { root: self.objects.clone(), target_kind: self.target_kind.clone(), load }
    }

    fn load(&self, scenario: Scenario) -> Result<Vec<crate::objects::ObjectKind>> {
        self.source().load(scenario)
    }
}

/// Camera flags.
#[derive(Args, Debug, Clone)]
pub struct CameraArgs {
    /// Image width in pixels.
    #[arg(long, default_value_t = 640, value_parser = clap::value_parser!(u32).range(16..=4096))]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 480, value_parser = clap::value_parser!(u32).range(16..=4096))]
    pub height: u32,
    /// Add depth noise (Gaussian growing with z^2, plus dropout at depth edges): the same as
    /// --noise-model d415.
    #[arg(long, conflicts_with = "noise_model")]
    pub noise: bool,
    /// Depth-noise model: none, d415 (as --noise) or giga (Dex-Net / GIGA: the image scaled by
    /// one Gamma(1000, 0.001) factor, plus spatially correlated noise of 5 mm).
    #[arg(long, value_name = "MODEL", value_parser = |s: &str| DepthNoise::by_name(s).map(NoiseArg).map_err(|e| e.to_string()))]
    pub noise_model: Option<NoiseArg>,
}

/// The collision reflex's flags (`run`).
#[derive(Args, Debug, Clone)]
pub struct ReflexArgs {
    /// Turn the collision reflex off: the arm presses on through any contact (for comparison
    /// with runs made before the reflex; not the real robot).
    #[arg(long)]
    pub no_reflex: bool,
    /// Reflex thresholds on the external torque of joints 1-7, Nm (libfranka's defaults).
    #[arg(long, value_name = "T1,...,T7", value_delimiter = ',', num_args = 7, default_values_t = ReflexThresholds::default().joint_torque_nm)]
    pub reflex_joint_nm: Vec<f64>,
    /// Reflex thresholds on the end-effector wrench: force x, y, z (N), then torque x, y, z (Nm).
    #[arg(long, value_name = "FX,FY,FZ,TX,TY,TZ", value_delimiter = ',', num_args = 6, default_values_t = { let t = ReflexThresholds::default(); [t.force_n, t.torque_nm].concat() })]
    pub reflex_wrench: Vec<f64>,
}

impl ReflexArgs {
    fn config(&self) -> Result<ReflexConfig> {
        let positive = |v: &[f64], flag: &str| -> Result<()> {
            match v.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
                Some(x) => anyhow::bail!("--{flag}: every threshold must be a positive number of Nm or N, got {x}"),
                None => Ok(()),
            }
        };
        positive(&self.reflex_joint_nm, "reflex-joint-nm")?;
        positive(&self.reflex_wrench, "reflex-wrench")?;
        let w = &self.reflex_wrench;
        let thresholds = ReflexThresholds { joint_torque_nm: std::array::from_fn(|i| self.reflex_joint_nm[i]), force_n: [w[0], w[1], w[2]], torque_nm: [w[3], w[4], w[5]] };
        Ok(ReflexConfig { enabled: !self.no_reflex, thresholds })
    }
}

/// A parsed --noise-model (None: no noise).
#[derive(Clone, Debug)]
pub struct NoiseArg(Option<DepthNoise>);

impl CameraArgs {
    fn config(&self) -> CameraConfig {
        let noise = match &self.noise_model {
            Some(NoiseArg(model)) => *model,
            None => self.noise.then(|| DepthNoise::D415(Default::default())),
        };
        CameraConfig { width: self.width as usize, height: self.height as usize, noise, ..CameraConfig::default() }
    }
}

/// The training blocks and the camera: what collection, training and evaluation share (a
/// dataset is regenerated in the world it was collected in).
#[derive(Args, Debug, Clone)]
pub struct TrainingWorldArgs {
    #[command(flatten)]
    pub objects: ObjectArgs,
    #[command(flatten)]
    pub camera: CameraArgs,
}

impl TrainingWorldArgs {
    fn blocks(&self) -> Result<Vec<crate::objects::ObjectKind>> {
        self.objects.load(Scenario::BlockNormal)
    }

    fn world(&self) -> crate::dataset::arrangement::World {
        crate::dataset::arrangement::World { camera: self.camera.config(), settle: SettleConfig::default(), exec: Default::default() }
    }
}

/// One scene: which, from which seed, written where.
#[derive(Args, Debug, Clone)]
pub struct SceneArgs {
    /// Scenario name (see `clutterbench scenarios`).
    #[arg(long)]
    pub scenario: Scenario,
    /// Scene seed.
    #[arg(long)]
    pub seed: u64,
    /// Output folder (created if missing).
    #[arg(long)]
    pub out: PathBuf,
    #[command(flatten)]
    pub objects: ObjectArgs,
    #[command(flatten)]
    pub camera: CameraArgs,
}

impl SceneArgs {
    fn build(&self) -> Result<Scene> {
        Scene::build(self.scenario, self.seed, self.objects.load(self.scenario)?, &SettleConfig::default())
    }
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// List the planners, one line each.
    Planners,
    /// Paired comparison of two run folders (same scenario, split and --seed): success counts
    /// on the shared trials and the exact McNemar p-value; given two planners' folders of run
    /// folders (e.g. OUT/runs/g2n2 and OUT/runs/gsp), one comparison per scenario in both, with
    /// p also adjusted by Holm's correction across them.
    Compare {
        /// First run folder (holding trials.csv), or a folder of scenario run folders.
        a: PathBuf,
        /// Second run folder, or folder of scenario run folders.
        b: PathBuf,
    },
    /// Write a random G2N2, graph batches and our outputs for benchmarks/torch_parity.py.
    NnParityDump {
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
        /// Seed of the weights and graphs.
        #[arg(long, default_value_t = 0)]
        seed: u64,
    },
    /// Execute every sampler's candidates in simulation on a few scenes: the fraction that
    /// succeeds per sampler (candidates.csv, summary.csv).
    SampleQuality {
        /// Scenario name.
        #[arg(long, default_value = "block-dense")]
        scenario: Scenario,
        /// Number of scenes.
        #[arg(long, default_value_t = 5)]
        scenes: usize,
        /// Base seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Candidates per target instance and sampler.
        #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u64).range(1..=10000))]
        candidates: u64,
        /// Worker threads.
        #[arg(long, default_value_t = 1)]
        jobs: usize,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
        #[command(flatten)]
        objects: ObjectArgs,
    },
    /// One scene's candidates from every sampler with collision flags: candidates.csv,
    /// candidates.png (over the RGB image), grid_slices.png, plus the scene files.
    Inspect {
        #[command(flatten)]
        scene: SceneArgs,
        /// Candidates per target instance and sampler.
        #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u64).range(1..=10000))]
        candidates: u64,
    },
    /// Generate the object library (URDF + OBJ files) from the built-in catalogue.
    GenObjects {
        /// Output folder.
        #[arg(long, default_value = "objects")]
        out: PathBuf,
    },
    /// Collect every summary.csv under --runs into CSV, Markdown and LaTeX tables.
    Table {
        /// Folder searched (recursively) for summary.csv files.
        #[arg(long)]
        runs: PathBuf,
        /// Output folder for NAME.csv, NAME.md, NAME.tex.
        #[arg(long)]
        out: PathBuf,
        /// File stem of the tables.
        #[arg(long, default_value = "results")]
        name: String,
        /// Row order of planners (comma separated); others follow.
        #[arg(long, value_delimiter = ',')]
        order: Vec<String>,
        /// Put runs of one label whose run.json record different weights (sha256) in one
        /// table anyway; the table's notes say so. Refused without it.
        #[arg(long)]
        allow_mixed_weights: bool,
    },
    /// Run (or resume) every (planner, scenario) pair of a suite file into
    /// OUT/runs/LABEL/SCENARIO (as `run` would), then write OUT/table.md, table.tex and
    /// summary.csv. Every planner is built before the first trial.
    Suite {
        /// The suite file (TOML; see benchmarks/suites/).
        file: PathBuf,
        /// Suite folder (rerunning resumes).
        #[arg(long)]
        out: PathBuf,
        /// Worker threads (trials of one pair in parallel). Never changes an outcome.
        #[arg(long, default_value_t = 1)]
        jobs: usize,
        /// Run only the K-th of N disjoint slices of every pair's trials (K from 1: trial i
        /// goes to shard i mod N + 1); join the shard folders with `merge`. No tables.
        #[arg(long, value_name = "K/N")]
        shard: Option<String>,
        /// Resume past a changed suite file or run.json (recorded in run.json).
        #[arg(long)]
        force_resume: bool,
        #[command(flatten)]
        objects: ObjectArgs,
    },
    /// Join the shard folders of one suite into the folder one unsharded run writes, tables
    /// included; refuses shards of different suites, code, weights or settings, and missing
    /// or overlapping trials.
    Merge {
        /// The shard folders (`suite --shard K/N --out DIR`), every K once.
        #[arg(required = true)]
        shards: Vec<PathBuf>,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
    },
    /// A page to browse for every run under --runs: OUT/index.html with the success table,
    /// the success chart (plots/success.svg, .png), one scene per scenario (scenes/strip.png)
    /// and per cell its first trials, failures first, re-rendered from their seeds with the
    /// executed grasp drawn (cells/PLANNER/SCENARIO/trial_NNNN.png).
    Report {
        /// Folder searched (recursively) for run folders holding summary.csv.
        #[arg(long)]
        runs: PathBuf,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
        /// Trials shown per cell (failures first).
        #[arg(long, default_value_t = 12)]
        per_cell: usize,
        /// Width of the trial pictures in pixels (the height keeps the camera's aspect).
        #[arg(long, default_value_t = 320, value_parser = clap::value_parser!(u32).range(16..=4096))]
        image_width: u32,
        /// Row order of planners (comma separated); others follow.
        #[arg(long, value_delimiter = ',')]
        order: Vec<String>,
        /// Worker threads building and rendering the scenes.
        #[arg(long, default_value_t = 1)]
        jobs: usize,
        /// Heading of the page.
        #[arg(long, default_value = "clutterbench report")]
        title: String,
        /// Show runs of one label whose run.json record different weights (sha256) in one
        /// table anyway; the table's notes say so. Refused without it.
        #[arg(long)]
        allow_mixed_weights: bool,
    },
    /// Run (or resume) N trials of one planner on one scenario into DIR.
    Run {
        /// Planner spec NAME[:KEY=VALUE,...] (see `clutterbench planners`); learned planners load
        /// weights/<net>.safetensors unless e.g. `g2n2:weights=PATH,encoder=PATH,completion=PATH`.
        #[arg(long)]
        planner: String,
        /// The planner's name in trials.csv, summary.csv and tables [default: its own name]
        /// (e.g. to tell two weights of one planner apart).
        #[arg(long)]
        label: Option<String>,
        /// Scenario name (see `clutterbench scenarios`).
        #[arg(long)]
        scenario: Scenario,
        /// Number of trials (0..N); trial i's seed depends only on (--split, --seed, scenario, i).
        #[arg(long, default_value_t = 101, value_parser = clap::value_parser!(u64).range(1..))]
        trials: u64,
        /// Seed split: dev (debugging, tests, tuning) or test (published tables only; never
        /// tune on it).
        #[arg(long, default_value = "dev")]
        split: crate::harness::split::Split,
        /// Base seed S0 within the split.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Output folder: trials.csv, summary.csv, run.json, errors.log. Rerunning resumes.
        #[arg(long)]
        out: PathBuf,
        /// Worker threads (trials in parallel). Never changes an outcome.
        #[arg(long, default_value_t = 1)]
        jobs: usize,
        /// Candidates sampled per target instance.
        #[arg(long, default_value_t = 100, value_parser = clap::value_parser!(u64).range(1..=100000))]
        candidates: u64,
        #[command(flatten)]
        objects: ObjectArgs,
        #[command(flatten)]
        camera: CameraArgs,
        /// Resume into a folder whose run.json was made by other code or configuration; the
        /// differences are recorded in run.json (forced_resumes).
        #[arg(long)]
        force_resume: bool,
        /// Also write every trial's ranked candidates (sampler, score, collision verdict,
        /// which one was executed) to OUT/candidates/trial_NNNN.csv.
        #[arg(long)]
        save_candidates: bool,
        #[command(flatten)]
        reflex: ReflexArgs,
    },
    /// List the six scenarios with their object counts.
    Scenarios(ObjectArgs),
    /// Build, settle and render one scene; write scene.xml, rgb.png, depth.png, mask.png, scene.json.
    Scene(SceneArgs),
    /// Write one trial's observation exactly as an external planner receives it
    /// (OUT/observation.msg, docs/planner-protocol.md), for developing a planner offline.
    Observe {
        /// Scenario name (see `clutterbench scenarios`).
        #[arg(long)]
        scenario: Scenario,
        /// Seed split, as `run --split`.
        #[arg(long, default_value = "dev")]
        split: crate::harness::split::Split,
        /// Base seed, as `run --seed`.
        #[arg(long)]
        seed: u64,
        /// Trial index, as in trials.csv.
        #[arg(long)]
        trial: u64,
        /// Candidates per target instance, as `run --candidates`.
        #[arg(long, default_value_t = 100)]
        candidates: usize,
        /// Output folder (created if missing).
        #[arg(long)]
        out: PathBuf,
        #[command(flatten)]
        objects: ObjectArgs,
        #[command(flatten)]
        camera: CameraArgs,
    },
    /// Collect labelled grasp attempts on random clutter of the training blocks (resumable
    /// per arrangement): OUT/manifest.json, arrangements.jsonl, candidates.csv.
    Collect {
        /// Output folder (rerun the same command to resume).
        #[arg(long)]
        out: PathBuf,
        /// Arrangements 0..N to collect (the paper: 3000).
        #[arg(long, default_value_t = 3000)]
        arrangements: usize,
        /// Grasp attempts per arrangement, all from the same settled state (the paper: 32).
        #[arg(long, default_value_t = 32)]
        attempts: usize,
        /// Base seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Object count range per arrangement, MIN-MAX.
        #[arg(long, default_value = "10-35")]
        objects_per_scene: String,
        /// Samplers and their shares of the attempts, NAME=SHARE,... (uniform, normal_partial,
        /// normal_truth, normal_completed).
        #[arg(long, default_value = "uniform=0.5,normal_truth=0.5")]
        samplers: String,
        /// Shape-completion weights of the normal_completed sampler [default:
        /// weights/shape-completion.safetensors]; its sha256 goes into the manifest.
        #[arg(long)]
        completion: Option<PathBuf>,
        /// Execute every attempt in full (no stop once no target is between the pads).
        #[arg(long)]
        no_shortcut: bool,
        /// Attempt without MuJoCo's sleeping (every object simulated every step).
        #[arg(long)]
        no_sleep: bool,
        /// Also execute every attempt in full and record both labels (checks the shortcut).
        #[arg(long)]
        verify_shortcut: bool,
        /// Take the K-th of N disjoint slices of the arrangements, K from 1 as in `suite
        /// --shard` (a cluster job array's task id): arrangement a goes to shard a mod N + 1.
        #[arg(long, default_value = "1/1")]
        shard: String,
        /// Worker threads.
        #[arg(long, default_value_t = 1)]
        jobs: usize,
        #[command(flatten)]
        world: TrainingWorldArgs,
    },
    /// Train one network on a collected dataset (resumable per epoch): weights/<NET>.safetensors
    /// with its sidecar, and the learning curve in --report-dir.
    Train {
        /// autoencoder, shape-completion, gsp, g2n2, g2n2-nomsg, g2n2-fcn, g2n2-gcn, 6gn-evaluator or 6gn-sampler.
        net: String,
        /// Dataset folder (from `clutterbench collect`); repeat it to train on several as one
        /// set (a collection and its bootstrap round).
        #[arg(long, default_value = "data/train-blocks")]
        data: Vec<PathBuf>,
        /// Weights file to write [default: weights/<NET>.safetensors].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Folder for curve.csv [default: results/training/<NET>].
        #[arg(long)]
        report_dir: Option<PathBuf>,
        /// The trained autoencoder, whose frozen encoder gives the graph networks' node features.
        #[arg(long, default_value = "weights/autoencoder.safetensors")]
        encoder: PathBuf,
        /// Start from these weights of the same network (e.g. the first round's, for the
        /// bootstrap round) instead of the seeded initialisation.
        #[arg(long)]
        init: Option<PathBuf>,
        /// Most epochs.
        #[arg(long, default_value_t = 30)]
        epochs: usize,
        /// Examples per step.
        #[arg(long, default_value_t = 64)]
        batch_size: usize,
        /// Adam learning rate.
        #[arg(long, default_value_t = 1e-3)]
        lr: f64,
        /// Stop after this many epochs without better validation accuracy (loss for the
        /// reconstruction networks).
        #[arg(long, default_value_t = 5)]
        patience: usize,
        /// Share of arrangements held out for validation.
        #[arg(long, default_value_t = 0.1)]
        val_fraction: f64,
        /// Seed of the initial weights and the shuffling.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Use only the first N arrangements.
        #[arg(long)]
        max_arrangements: Option<usize>,
        /// Use at most N examples (every k-th in dataset order).
        #[arg(long)]
        max_examples: Option<usize>,
        /// 6gn-sampler: optimiser steps over which the KL weight rises from 0 to 0.01.
        #[arg(long, default_value_t = 0)]
        kl_warmup_steps: u64,
        /// Worker threads for regenerating the examples.
        #[arg(long, default_value_t = 1)]
        jobs: usize,
        #[command(flatten)]
        world: TrainingWorldArgs,
    },
    /// The trained scorers on the same held-out candidates (the validation arrangements of
    /// training's split): ROC-AUC, accuracy and precision, overall and in dense clutter.
    Evaluate {
        /// Dataset folder; repeat it to pool several (their held-out arrangements).
        #[arg(long, default_value = "data/train-blocks")]
        data: Vec<PathBuf>,
        /// Scorers, comma separated (gsp, g2n2, g2n2-nomsg, g2n2-fcn, g2n2-gcn), each loaded from
        /// weights/<net>.safetensors.
        #[arg(long, default_value = "gsp,g2n2,g2n2-nomsg,g2n2-fcn,g2n2-gcn")]
        nets: String,
        /// The trained autoencoder (node features of the graph networks).
        #[arg(long, default_value = "weights/autoencoder.safetensors")]
        encoder: PathBuf,
        /// Folder of the weights files.
        #[arg(long, default_value = "weights")]
        weights_dir: PathBuf,
        /// Validation share, as in training.
        #[arg(long, default_value_t = 0.1)]
        val_fraction: f64,
        /// "Dense" subset: arrangements with at least this many objects.
        #[arg(long, default_value_t = 25)]
        dense_min_objects: usize,
        /// Write the table here as CSV.
        #[arg(long, default_value = "results/training/heldout.csv")]
        out: PathBuf,
        /// Worker threads for regenerating the examples.
        #[arg(long, default_value_t = 1)]
        jobs: usize,
        #[command(flatten)]
        world: TrainingWorldArgs,
    },
    /// The trained 6gn networks on the held-out arrangements: the evaluator's AUC on every
    /// attempt, the sampler's coverage of the successful ones (1 cm, 15 degrees) and the
    /// evaluator's mean score before and after refinement.
    #[command(name = "evaluate-6gn")]
    EvaluateSixDof {
        /// Dataset folder; repeat it to pool several (their held-out arrangements).
        #[arg(long, default_value = "data/train-blocks")]
        data: Vec<PathBuf>,
        /// Sampler weights.
        #[arg(long, default_value = "weights/6gn-sampler.safetensors")]
        sampler: PathBuf,
        /// Evaluator weights.
        #[arg(long, default_value = "weights/6gn-evaluator.safetensors")]
        evaluator: PathBuf,
        /// Validation share, as in training.
        #[arg(long, default_value_t = 0.1)]
        val_fraction: f64,
        /// Grasps sampled per held-out cloud.
        #[arg(long, default_value_t = 100)]
        samples: usize,
        /// Held-out clouds sampled for coverage (the first ones with a successful attempt).
        #[arg(long, default_value_t = 100)]
        max_clouds: usize,
        /// Clouds whose samples are refined.
        #[arg(long, default_value_t = 10)]
        refine_clouds: usize,
        /// Write the metrics here as CSV.
        #[arg(long, default_value = "results/training/6gn-heldout.csv")]
        out: PathBuf,
        /// Worker threads for regenerating the examples.
        #[arg(long, default_value_t = 1)]
        jobs: usize,
        #[command(flatten)]
        world: TrainingWorldArgs,
    },
    /// Simulate one recorded trial again (its scene from the recorded seed, then the recorded
    /// executed grasp, not a new plan) and film it: OUT/frames/{camera,side}_NNNN.png,
    /// OUT/{camera,side}.mp4 when ffmpeg is on PATH, and OUT/replay.json with the replayed
    /// outcome and disturbance beside the recorded ones. Fails when they differ.
    Replay {
        /// Run folder (holding run.json and trials.csv).
        run: PathBuf,
        /// Trial index.
        #[arg(long)]
        trial: u64,
        /// Output folder.
        #[arg(long)]
        out: PathBuf,
        /// A frame every N simulation steps (20 steps of 2 ms: 25 frames per simulated second).
        #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u64).range(1..=100000))]
        every: u64,
        /// Frame width in pixels [default: the run's camera width]; the height keeps the aspect.
        #[arg(long, value_parser = clap::value_parser!(u32).range(16..=4096))]
        width: Option<u32>,
    },
    /// Arrangements, attempts and positives per sampler and per density of a dataset folder
    /// (printed and written to DIR/stats.csv).
    DatasetStats {
        /// Dataset folder.
        dir: PathBuf,
    },
}

/// Parses `MIN-MAX`.
fn parse_range(s: &str, flag: &str) -> Result<(usize, usize)> {
    let parsed = s.split_once('-').and_then(|(a, b)| Some((a.trim().parse().ok()?, b.trim().parse().ok()?)));
    parsed.ok_or_else(|| anyhow::anyhow!("{flag} '{s}': expected MIN-MAX, e.g. 10-35"))
}

/// Parses `NAME=SHARE,...`.
fn parse_shares(s: &str, flag: &str) -> Result<Vec<(String, f64)>> {
    s.split(',')
        .map(|part| {
            let (name, share) = part.split_once('=').ok_or_else(|| anyhow::anyhow!("{flag} '{part}': expected NAME=SHARE, e.g. uniform=0.5"))?;
            let share: f64 = share.trim().parse().map_err(|_| anyhow::anyhow!("{flag} '{part}': SHARE must be a number"))?;
            Ok((name.trim().to_string(), share))
        })
        .collect()
}

/// The shape-completion weights at `path` and their record for a collection's manifest.
fn load_completion(path: &std::path::Path) -> Result<(crate::dataset::WeightsRef, crate::nn::ShapeCompletion)> {
    if !path.exists() {
        bail!("--completion {}: no such file; train it with `clutterbench train shape-completion` (or `make weights`)", path.display());
    }
    let (net, _) = crate::nn::checkpoint::load_frozen::<crate::nn::ShapeCompletion>(path, &candle_core::Device::Cpu)
        .map_err(|e| anyhow::anyhow!("--completion {}: {e} (are these the weights of `clutterbench train shape-completion`?)", path.display()))?;
    let sha256 = crate::provenance::weights_sha256(&[path.to_path_buf()])?.into_values().next().unwrap_or_default();
    Ok((crate::dataset::WeightsRef { path: path.display().to_string(), sha256 }, net))
}

/// One line per (planner, scenario) summary.
fn print_summaries(rows: &[crate::report::SummaryRow]) {
    for s in rows {
        println!("{} on {}: {}/{} successes = {:.1}% (95% Wilson CI {:.1}-{:.1})", s.planner, s.scenario, s.successes, s.trials, s.success_pct, s.ci95_low, s.ci95_high);
    }
}

/// The `clutterbench` program: parses the process's arguments, runs the command, prints the
/// error chain and exits with status 1 on an error. Call [`crate::planner::register`] first
/// to add planners of your own.
pub fn main() {
    crate::alloc::keep_freed_memory();
    let cli = Cli::parse();
    if let Err(err) = run(cli) {
        eprintln!("error: {err}");
        for cause in err.chain().skip(1) {
            eprintln!("  caused by: {cause}");
        }
        std::process::exit(1);
    }
}

/// Runs one parsed command.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Collect { out, arrangements, attempts, seed, objects_per_scene, samplers, completion, no_shortcut, no_sleep, verify_shortcut, shard, jobs, world } => {
            use crate::dataset::{collect, CollectConfig};
            use crate::shard::Shard;
            let (min_objects, max_objects) = parse_range(&objects_per_scene, "--objects-per-scene")?;
            let samplers = parse_shares(&samplers, "--samplers")?;
            // The bootstrap sampler runs the trained shape completion; others need no network.
            let completion = match (samplers.iter().any(|s| s.0 == "normal_completed"), completion) {
                (true, path) => Some(load_completion(&path.unwrap_or_else(|| crate::planner::spec::committed_weights("shape-completion")))?),
                (false, Some(p)) => bail!("--completion {}: no sampler in --samplers uses it (add normal_completed=SHARE)", p.display()),
                (false, None) => None,
            };
            let config = CollectConfig {
                seed,
                arrangements,
                attempts,
                min_objects,
                max_objects,
                samplers,
                shortcut: !no_shortcut,
                sleep: !no_sleep,
                verify_shortcut,
                completion: completion.as_ref().map(|c| c.0.clone()),
            };
            let (blocks, world) = (world.blocks()?, world.world());
            // Each arrangement's training examples are cached as it finishes, so `train`
            // need not rebuild and settle it again.
            let (cache_dir, cache_world) = (out.clone(), world.clone());
            let cache = move |scene: &_, obs: &_, record: &_, cands: &[_]| crate::train::examples::cache_collected(&cache_dir, &cache_world, scene, obs, record, cands);
            let req = collect::CollectRequest {
                config,
                shard: Shard::parse_one_based(&shard)?,
                out: out.clone(),
                jobs,
                blocks: &blocks,
                world,
                on_collected: Some(&cache),
                completion: completion.as_ref().map(|c| &c.1),
            };
            let s = collect::run(&req)?;
            println!(
                "{} arrangements, {} attempts, {} positive ({:.1}%) in {}; this run: {} attempts in {:.0} s ({:.2} grasps/s)",
                s.arrangements,
                s.candidates,
                s.positives,
                100.0 * s.positives as f64 / s.candidates.max(1) as f64,
                out.display(),
                s.new_candidates,
                s.seconds,
                s.new_candidates as f64 / s.seconds.max(1e-9)
            );
            if s.new_candidates > 0 {
                // Timings vary run to run, so they stay out of the dataset's own files.
                let path = out.join("timing_last_run.csv");
                std::fs::write(&path, s.times.csv()).with_context(|| format!("writing {}", path.display()))?;
                println!("worker time by phase (this run): {}", path.display());
                print!("{}", s.times.csv());
            }
            Ok(())
        }
        Command::Replay { run, trial, out, every, width } => {
            use crate::harness::replay;
            let r = replay::replay(&replay::ReplayRequest { run_dir: run.clone(), trial, out: out.clone(), every: every as usize, width: width.map(|w| w as usize) })?;
            let videos = if r.videos.is_empty() { String::new() } else { format!(", {}", r.videos.join(", ")) };
            println!(
                "{} on {} trial {}: recorded {}, replayed {}; {} frames per view{videos}; wrote {}",
                r.planner,
                r.scenario,
                r.trial,
                r.recorded.outcome,
                r.replayed.outcome,
                r.frames,
                out.join("replay.json").display()
            );
            if !r.reproduced {
                bail!("the replay of trial {trial} of {} differs from its record (see {}): was the run made by other code?", run.display(), out.join("replay.json").display());
            }
            Ok(())
        }
        Command::DatasetStats { dir } => {
            crate::dataset::stats::run(&dir)?;
            Ok(())
        }
        Command::Train { net, data, out, report_dir, encoder, init, epochs, batch_size, lr, patience, val_fraction, seed, max_arrangements, max_examples, kl_warmup_steps, jobs, world } => {
            use crate::train;
            let (blocks, world) = (world.blocks()?, world.world());
            if kl_warmup_steps > 0 && net != "6gn-sampler" {
                bail!("--kl-warmup-steps: only 6gn-sampler has a KL term (training {net})");
            }
            let fit = train::fit::FitConfig { epochs, batch_size, lr, patience, seed, val_fraction, kl_warmup_steps, ..Default::default() };
            let req = train::TrainRequest {
                out: out.unwrap_or_else(|| train::default_weights(&net)),
                report_dir: report_dir.unwrap_or_else(|| PathBuf::from("results/training").join(&net)),
                net,
                data,
                encoder,
                init,
                fit,
                max_arrangements,
                max_examples,
                jobs,
                blocks: &blocks,
                world,
                command: std::env::args().collect::<Vec<_>>().join(" "),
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
        Command::Evaluate { data, nets, encoder, weights_dir, val_fraction, dense_min_objects, out, jobs, world } => {
            use crate::train::evaluate;
            let (blocks, world) = (world.blocks()?, world.world());
            let nets = nets.split(',').map(|n| n.trim().to_string()).filter(|n| !n.is_empty()).map(|n| (n.clone(), weights_dir.join(format!("{n}.safetensors")))).collect();
            let split_seed = crate::train::fit::FitConfig::default().split_seed;
            let rows = evaluate::run(&evaluate::EvalRequest { data, nets, encoder, split_seed, val_fraction, dense_min_objects, jobs, blocks: &blocks, world })?;
            let text = evaluate::csv(&rows);
            print!("{text}");
            write_creating_parent(&out, &text)
        }
        Command::EvaluateSixDof { data, sampler, evaluator, val_fraction, samples, max_clouds, refine_clouds, out, jobs, world } => {
            use crate::train::sixdof_eval;
            let (blocks, world) = (world.blocks()?, world.world());
            let split_seed = crate::train::fit::FitConfig::default().split_seed;
            let e = sixdof_eval::run(&sixdof_eval::SixDofEvalRequest { data, sampler, evaluator, split_seed, val_fraction, samples, max_clouds, refine_clouds, jobs, blocks: &blocks, world })?;
            let text = sixdof_eval::csv(&e);
            print!("{text}");
            write_creating_parent(&out, &text)
        }
        Command::Table { runs, out, name, order, allow_mixed_weights } => {
            use crate::harness::tables::{write_tables, TableNames, TableOptions};
            crate::harness::merge::refuse_unfinished(&runs)?;
            for p in write_tables(&runs, &out, &TableNames::stem(&name), &TableOptions { order, allow_mixed_weights })? {
                println!("wrote {}", p.display());
            }
            Ok(())
        }
        Command::Report { runs, out, per_cell, image_width, order, jobs, title, allow_mixed_weights } => {
            use crate::harness::report_page::{write_report, ReportOptions};
            crate::harness::merge::refuse_unfinished(&runs)?;
            let options = ReportOptions { per_cell, image_width: image_width as usize, order, jobs, title, allow_mixed_weights };
            let s = write_report(&runs, &out, &options)?;
            for n in &s.notes {
                eprintln!("not shown: {n}");
            }
            println!("{} cells, {} trial pictures from {} scenes; open {}", s.cells, s.pictures, s.scenes, s.index.display());
            Ok(())
        }
        Command::GenObjects { out } => {
            let kinds = crate::objects::generate::write_library(&out)?;
            println!("wrote {} object kinds under {}", kinds.len(), out.display());
            Ok(())
        }
        Command::Inspect { scene: args, candidates } => {
            let scene = args.build()?;
            let n = crate::harness::inspect::inspect(&scene, &args.camera.config(), candidates as usize, &args.out)?;
            println!("{n} candidates on the {} '{}' targets; wrote {}", scene.target_instances.len(), scene.target_kind_name(), args.out.display());
            Ok(())
        }
        Command::SampleQuality { scenario, scenes, seed, candidates, jobs, out, objects } => {
            crate::harness::sample_quality::run(scenario, &objects.load(scenario)?, scenes, seed, candidates as usize, jobs, &out)?;
            Ok(())
        }
        Command::NnParityDump { out, seed } => crate::nn::parity::dump(&out, seed),
        Command::Compare { a, b } => {
            let all = crate::harness::compare::compare_planner_dirs(&a, &b).with_context(|| format!("comparing {} with {}", a.display(), b.display()))?;
            let p = |p: f64| if p >= 1e-4 { format!("{p:.4}") } else { format!("{p:.2e}") };
            for (c, holm) in &all {
                println!(
                    "{}: {} vs {} on {} paired trials: {} vs {} successes; only {} {}, only {} {}, both {}, neither {}; exact McNemar p = {}, Holm-adjusted over {} scenario{} = {}",
                    c.scenario,
                    c.planner_a,
                    c.planner_b,
                    c.paired,
                    c.both + c.only_a,
                    c.both + c.only_b,
                    c.planner_a,
                    c.only_a,
                    c.planner_b,
                    c.only_b,
                    c.both,
                    c.neither,
                    p(c.p_value),
                    all.len(),
                    if all.len() == 1 { "" } else { "s" },
                    p(*holm)
                );
            }
            Ok(())
        }
        Command::Planners => {
            for e in crate::planner::registry::entries() {
                println!("{:<10} {}", e.name, e.about);
            }
            Ok(())
        }
        Command::Suite { file, out, jobs, shard, force_resume, objects } => {
            use crate::harness::suite_run;
            let suite = crate::harness::suite::Suite::load(&file)?;
            let shard = shard.as_deref().map(crate::shard::Shard::parse_one_based).transpose()?.unwrap_or(crate::shard::Shard::ALL);
            let rows = suite_run::run(&suite_run::SuiteRequest { suite: &suite, out: out.clone(), jobs, shard, force_resume, objects: objects.source() })?;
            print_summaries(&rows);
            if shard.count > 1 {
                println!("shard {} of {} in {}; join the shards with `clutterbench merge`", shard.one_based(), file.display(), out.display());
            } else {
                println!("tables: {}", ["table.md", "table.tex", "summary.csv"].map(|f| out.join(f).display().to_string()).join(", "));
            }
            Ok(())
        }
        Command::Merge { shards, out } => {
            let rows = crate::harness::merge::merge(&shards, &out)?;
            print_summaries(&rows);
            println!("merged {} shards into {}; tables: {}", shards.len(), out.display(), out.join("table.md").display());
            Ok(())
        }
        Command::Run { planner, label, scenario, trials, split, seed, out, jobs, candidates, objects, camera, force_resume, save_candidates, reflex } => {
            let reflex = reflex.config()?;
            let planner = crate::planner::by_name(&planner)?;
            let kinds = objects.load(scenario)?;
            let req = crate::harness::runner::RunRequest {
                planner: planner.as_ref(),
                label,
                scenario,
                trials: crate::harness::trial_set::TrialSet::all(trials),
                seeds: crate::harness::split::TrialSeeds { split, seed },
                out: out.clone(),
                jobs,
                plan: crate::planner::PlanConfig { candidates_per_instance: candidates as usize },
                camera: camera.config(),
                settle: SettleConfig::default(),
                exec: crate::sim::execute::ExecConfig { reflex, ..Default::default() },
                kinds: &kinds,
                objects_dir: objects.source().manifest_dir(scenario),
                force_resume,
                save_candidates,
                scenes: None,
            };
            let s = crate::harness::runner::run(&req)?;
            println!(
                "{} on {}: {}/{} successes = {:.1}% (95% Wilson CI {:.1}-{:.1}), mean plan {:.0} ms; results in {}",
                s.planner,
                s.scenario,
                s.successes,
                s.trials,
                s.success_pct,
                s.ci95_low,
                s.ci95_high,
                s.mean_plan_ms,
                out.display()
            );
            Ok(())
        }
        Command::Scenarios(objects) => {
            println!("{:<14} {:<7} {:>7} {:>8}", "scenario", "set", "copies", "objects");
            // --objects is a library root for the paper's six, a set of your own for the
            // custom three: list whichever it is (the shipped library when it is neither).
            let custom = objects.objects.as_ref().is_some_and(|d| !d.join("blocks").is_dir() && !d.join("novel").is_dir());
            let paper = if custom { ObjectArgs { objects: None, ..objects.clone() } } else { objects.clone() };
            for s in Scenario::ALL {
                let n = paper.load(s)?.len();
                println!("{:<14} {:<7} {:>7} {:>8}", s.name(), s.object_set(), s.copies(), n * s.copies());
            }
            for s in Scenario::EVERY.into_iter().filter(|s| s.is_custom()) {
                let n = if custom { objects.load(s)?.len().to_string() } else { "-".into() };
                let total = n.parse::<usize>().map(|n| (n * s.copies()).to_string()).unwrap_or_else(|_| "--objects DIR".into());
                println!("{:<14} {:<7} {:>7} {:>8}", s.name(), s.object_set(), s.copies(), total);
            }
            Ok(())
        }
        Command::Observe { scenario, split, seed, trial, candidates, out, objects, camera } => {
            use crate::planner::{protocol, TrialInfo};
            let scene_seed = crate::harness::split::TrialSeeds { split, seed }.trial(scenario, trial);
            let scene = Scene::build(scenario, scene_seed, objects.load(scenario)?, &SettleConfig::default())?;
            let mut rehearsal = crate::sim::rehearsal::Rehearsal::new(&scene, Default::default())?;
            let (_, obs) = scene.observe(rehearsal.data_mut(), &camera.config())?;
            let info = TrialInfo { scenario: scenario.name(), index: trial, seed: scene_seed };
            let bytes = protocol::plan_message(&obs, &info, candidates);
            std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
            let path = out.join("observation.msg");
            crate::report::write_atomic(&path, &bytes)?;
            eprintln!("{scenario} trial {trial} (seed {scene_seed}): {} targets, {} instances seen; wrote {} ({} bytes)", obs.target_instances.len(), obs.clouds.len(), path.display(), bytes.len());
            Ok(())
        }
        Command::Scene(args) => {
            let scene = args.build()?;
            let (scenario, out) = (args.scenario, &args.out);
            let rec = crate::sim::export::write_scene_dir(&scene, &args.camera.config(), out)?;
            eprintln!(
                "{}: {} objects, target '{}' ({} instances), settled in {:.2} s simulated ({} re-drops), build {:.3} s + settle {:.3} s wall; wrote {}",
                scenario,
                rec.objects.len(),
                rec.target_kind,
                rec.target_instances.len(),
                scene.stats.sim_time,
                scene.stats.redrops,
                scene.stats.build_s,
                scene.stats.settle_s,
                out.display()
            );
            Ok(())
        }
    }
}

/// Writes `text` to `out` (atomically), creating its folder.
fn write_creating_parent(out: &std::path::Path, text: &str) -> Result<()> {
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    Ok(crate::report::write_atomic(out, text.as_bytes())?)
}
