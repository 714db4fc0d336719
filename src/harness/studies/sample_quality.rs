//! The sample-quality study: what fraction of each sampler's candidates succeed when executed
//! in the simulation (oracle-style rehearsal from the settled state), on a few scenes. This is
//! the figure the paper's normal-constrained, shape-completion-assisted sampler is meant to
//! raise. Writes candidates.csv (one row per candidate) and summary.csv (per sampler).
use crate::objects::ObjectKind;
use crate::outcome::Outcome;
use crate::planner::sampling::{sample_all, SamplerKind, Sources};
use crate::report::table::SummaryRow;
use crate::rng;
use crate::sim::camera::{self, CameraConfig};
use crate::sim::execute::ExecConfig;
use crate::sim::rehearsal::Rehearsal;
use crate::sim::scenario::Scenario;
use crate::sim::scene::{Scene, SettleConfig};
use crate::workspace::TABLE_HEIGHT;
use anyhow::{anyhow, Context, Result};
use rayon::prelude::*;
use std::fmt::Write as _;
use std::path::Path;

/// One executed candidate.
#[derive(Clone, Debug)]
pub struct SampleOutcome {
    /// Scene index.
    pub scene: usize,
    /// Sampler.
    pub sampler: SamplerKind,
    /// Target instance.
    pub instance: usize,
    /// IK reached the pre-grasp, approach and lift.
    pub reachable: bool,
    /// Outcome of the rehearsal (`ik_failed` when unreachable).
    pub outcome: Outcome,
}

/// `sample-quality`'s defaults: the scenario, scenes per run, candidates per target instance and sampler.
pub const DEFAULT_SCENARIO: Scenario = Scenario::BlockDense;
/// See [`DEFAULT_SCENARIO`].
pub const DEFAULT_SCENES: usize = 5;
/// See [`DEFAULT_SCENARIO`].
pub const DEFAULT_CANDIDATES: u64 = 10;

/// Runs the study and writes `out/candidates.csv` and `out/summary.csv`.
pub fn run(scenario: Scenario, kinds: &[ObjectKind], scenes: usize, seed: u64, k: usize, jobs: usize, out: &Path) -> Result<Vec<SummaryRow>> {
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs.max(1)).build().map_err(|e| anyhow!("{e}"))?;
    let exec = ExecConfig { stop_when_hopeless: true, ..Default::default() };
    let mut all = Vec::new();
    for s in 0..scenes {
        let scene_seed = rng::derive_index(rng::derive(seed, "sample-quality"), s as u64);
        let scene = Scene::build(scenario, scene_seed, kinds.to_vec(), &SettleConfig::default())?;
        let mut data = scene.settled_data();
        let frame = camera::render(&mut data, &scene.layout, &CameraConfig::default(), &mut rng::stream(0))?;
        let obs = camera::observation(&frame, &scene.target_instances, TABLE_HEIGHT);
        let candidates = sample_all(&SamplerKind::GEOMETRIC, &obs, Sources::scene(&scene), k, scene_seed)?;
        let results: Vec<SampleOutcome> = pool.install(|| {
            candidates
                .par_iter()
                .map_init(
                    || Rehearsal::new(&scene, exec).expect("mjcf/panda.xml loads"),
                    |rehearsal, (sampler, inst, g)| {
                        let outcome = rehearsal.attempt(&g.pose, g.width).outcome;
                        SampleOutcome { scene: s, sampler: *sampler, instance: *inst, reachable: outcome != Outcome::IkFailed, outcome }
                    },
                )
                .collect()
        });
        eprintln!("scene {s}: {} candidates on {} targets ('{}')", results.len(), scene.target_instances.len(), scene.target_kind_name());
        all.extend(results);
    }
    let mut csv = String::from("scene,sampler,instance,reachable,outcome,success\n");
    for r in &all {
        let _ = writeln!(csv, "{},{},{},{},{},{}", r.scene, r.sampler.name(), r.instance, r.reachable as u8, r.outcome, (r.outcome == Outcome::Success) as u8);
    }
    std::fs::write(out.join("candidates.csv"), csv)?;
    let mut summary = String::from("sampler,candidates,reachable,successes,success_pct,ci95_low,ci95_high,success_pct_of_reachable\n");
    let mut rows = Vec::new();
    for sampler in SamplerKind::GEOMETRIC {
        let rs: Vec<_> = all.iter().filter(|r| r.sampler == sampler).collect();
        let reach = rs.iter().filter(|r| r.reachable).count() as u64;
        let succ = rs.iter().filter(|r| r.outcome == Outcome::Success).count() as u64;
        let row = SummaryRow::from_counts(scenario.name(), sampler.name(), succ, rs.len() as u64, 0.0);
        let of_reach = if reach > 0 { 100.0 * succ as f64 / reach as f64 } else { 0.0 };
        let _ = writeln!(summary, "{},{},{reach},{succ},{:.2},{:.2},{:.2},{:.2}", sampler.name(), rs.len(), row.success_pct, row.ci95_low, row.ci95_high, of_reach);
        rows.push(row);
    }
    std::fs::write(out.join("summary.csv"), &summary)?;
    print!("{summary}");
    Ok(rows)
}
