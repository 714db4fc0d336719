//! `clutterbench collect` as one call: a [`crate::dataset::collect`] run whose every
//! arrangement's training examples are cached as it finishes (so `train` need not rebuild and
//! settle it again), with the shape-completion network the `normal_completed` sampler needs,
//! and this run's worker time by phase in `OUT/timing_last_run.csv` (timings vary run to run,
//! so they stay out of the dataset's own files).
use crate::dataset::arrangement::World;
use crate::dataset::collect::{self, CollectRequest, CollectSummary};
use crate::dataset::{CollectConfig, WeightsRef};
use crate::nn::{NetKind, ShapeCompletion};
use crate::objects::ObjectKind;
use crate::shard::Shard;
use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};

/// A collection for training.
pub struct CollectJob<'a> {
    /// What to collect; its `completion` is filled in from [`CollectJob::completion`].
    pub config: CollectConfig,
    /// Shape-completion weights for the `normal_completed` sampler [default: the committed
    /// ones]; refused when no sampler uses them.
    pub completion: Option<PathBuf>,
    /// Which slice of the arrangements.
    pub shard: Shard,
    /// Output folder.
    pub out: PathBuf,
    /// Worker threads.
    pub jobs: usize,
    /// The training blocks.
    pub blocks: &'a [ObjectKind],
    /// Camera, settling and execution settings.
    pub world: World,
}

/// What [`run`] did: the collection's summary and where this run's timings went.
pub struct Collected {
    /// The folder's totals and this run's.
    pub summary: CollectSummary,
    /// `OUT/timing_last_run.csv`, when this run attempted anything.
    pub timing: Option<PathBuf>,
}

/// The name of a collection's per-run timing file.
pub const TIMING_FILE: &str = "timing_last_run.csv";

/// Collects (or resumes) `job`, caching every arrangement's training examples.
pub fn run(job: CollectJob<'_>) -> Result<Collected> {
    let uses_completion = job.config.samplers.iter().any(|s| s.0 == "normal_completed");
    let completion = match (uses_completion, &job.completion) {
        (true, path) => Some(load_completion(&path.clone().unwrap_or_else(|| crate::planner::spec::committed_weights(NetKind::ShapeCompletion)))?),
        (false, Some(p)) => bail!("--completion {}: no sampler in --samplers uses it (add normal_completed=SHARE)", p.display()),
        (false, None) => None,
    };
    let config = CollectConfig { completion: completion.as_ref().map(|c| c.0.clone()), ..job.config };
    let (cache_dir, cache_world) = (job.out.clone(), job.world.clone());
    let cache = move |scene: &_, obs: &_, record: &_, cands: &[_]| super::examples::cache_collected(&cache_dir, &cache_world, scene, obs, record, cands);
    let req = CollectRequest {
        config,
        shard: job.shard,
        out: job.out.clone(),
        jobs: job.jobs,
        blocks: job.blocks,
        world: job.world,
        on_collected: Some(&cache),
        completion: completion.as_ref().map(|c| &c.1),
    };
    let summary = collect::run(&req)?;
    let timing = if summary.new_candidates > 0 {
        let path = job.out.join(TIMING_FILE);
        crate::report::write_atomic(&path, summary.times.csv().as_bytes()).with_context(|| format!("writing {}", path.display()))?;
        Some(path)
    } else {
        None
    };
    Ok(Collected { summary, timing })
}

/// The shape-completion weights at `path` and their record for a collection's manifest.
fn load_completion(path: &Path) -> Result<(WeightsRef, ShapeCompletion)> {
    if !path.exists() {
        bail!("--completion {}: no such file; train it with `clutterbench train {}` (or `make weights`)", path.display(), NetKind::ShapeCompletion);
    }
    let (net, _) = crate::nn::checkpoint::load_frozen::<ShapeCompletion>(path, &candle_core::Device::Cpu)
        .map_err(|e| anyhow::anyhow!("--completion {}: {e} (are these the weights of `clutterbench train {}`?)", path.display(), NetKind::ShapeCompletion))?;
    let sha256 = crate::provenance::weights_sha256(&[path.to_path_buf()])?.into_values().next().unwrap_or_default();
    Ok((WeightsRef { path: path.display().to_string(), sha256 }, net))
}
