//! Grasp data: `collect` (labelled attempts on random clutter of the training blocks) and
//! `dataset-stats`.
use super::args::TrainingWorldArgs;
use crate::dataset::CollectConfig;
use crate::shard::Shard;
use anyhow::Result;
use clap::Args;
use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

/// `--objects-per-scene MIN-MAX`.
#[derive(Clone, Copy, Debug)]
pub struct ObjectRange(usize, usize);

impl fmt::Display for ObjectRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}-{}", self.0, self.1)
    }
}

impl FromStr for ObjectRange {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let parsed = s.split_once('-').and_then(|(a, b)| Some((a.trim().parse().ok()?, b.trim().parse().ok()?)));
        parsed.map(|(a, b)| ObjectRange(a, b)).ok_or_else(|| format!("'{s}': expected MIN-MAX, e.g. 10-35"))
    }
}

/// `--samplers NAME=SHARE,...`.
#[derive(Clone, Debug)]
pub struct SamplerShares(Vec<(String, f64)>);

impl fmt::Display for SamplerShares {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0.iter().map(|(n, s)| format!("{n}={s}")).collect::<Vec<_>>().join(","))
    }
}

impl FromStr for SamplerShares {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        s.split(',')
            .map(|part| {
                let (name, share) = part.split_once('=').ok_or_else(|| format!("'{part}': expected NAME=SHARE, e.g. uniform=0.5"))?;
                let share: f64 = share.trim().parse().map_err(|_| format!("'{part}': SHARE must be a number"))?;
                Ok((name.trim().to_string(), share))
            })
            .collect::<Result<_, String>>()
            .map(SamplerShares)
    }
}

/// `collect`.
#[derive(Args, Debug)]
pub struct CollectArgs {
    /// Output folder (rerun the same command to resume).
    #[arg(long)]
    out: PathBuf,
    /// Arrangements 0..N to collect (the paper: 3000).
    #[arg(long, default_value_t = CollectConfig::default().arrangements)]
    arrangements: usize,
    /// Grasp attempts per arrangement, all from the same settled state (the paper: 32).
    #[arg(long, default_value_t = CollectConfig::default().attempts)]
    attempts: usize,
    /// Base seed.
    #[arg(long, default_value_t = CollectConfig::default().seed)]
    seed: u64,
    /// Object count range per arrangement, MIN-MAX.
    #[arg(long, default_value_t = { let c = CollectConfig::default(); ObjectRange(c.min_objects, c.max_objects) })]
    objects_per_scene: ObjectRange,
    /// Samplers and their shares of the attempts, NAME=SHARE,... (uniform, normal_partial,
    /// normal_truth, normal_completed).
    #[arg(long, default_value_t = SamplerShares(CollectConfig::default().samplers))]
    samplers: SamplerShares,
    /// Shape-completion weights of the normal_completed sampler [default:
    /// weights/next/shape-completion.safetensors]; its sha256 goes into the manifest.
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
}

pub(super) fn collect(a: CollectArgs) -> Result<()> {
    let config = CollectConfig {
        seed: a.seed,
        arrangements: a.arrangements,
        attempts: a.attempts,
        min_objects: a.objects_per_scene.0,
        max_objects: a.objects_per_scene.1,
        samplers: a.samplers.0,
        shortcut: !a.no_shortcut,
        sleep: !a.no_sleep,
        verify_shortcut: a.verify_shortcut,
        completion: None,
    };
    let blocks = a.world.blocks()?;
    let job =
        crate::train::collection::CollectJob { config, completion: a.completion, shard: Shard::parse_one_based(&a.shard)?, out: a.out.clone(), jobs: a.jobs, blocks: &blocks, world: a.world.world() };
    let done = crate::train::collection::run(job)?;
    let s = &done.summary;
    println!(
        "{} arrangements, {} attempts, {} positive ({:.1}%) in {}; this run: {} attempts in {:.0} s ({:.2} grasps/s)",
        s.arrangements,
        s.candidates,
        s.positives,
        100.0 * s.positives as f64 / s.candidates.max(1) as f64,
        a.out.display(),
        s.new_candidates,
        s.seconds,
        s.new_candidates as f64 / s.seconds.max(1e-9)
    );
    if let Some(path) = &done.timing {
        println!("worker time by phase (this run): {}", path.display());
        print!("{}", s.times.csv());
    }
    Ok(())
}

/// `dataset-stats`.
#[derive(Args, Debug)]
pub struct DatasetStatsArgs {
    /// Dataset folder.
    dir: PathBuf,
}

pub(super) fn dataset_stats(a: DatasetStatsArgs) -> Result<()> {
    crate::dataset::stats::run(&a.dir)?;
    Ok(())
}
