//! The world and its objects: `planners`, `scenarios`, `scene`, `inspect`, `sample-quality`,
//! `gen-objects`.
use super::args::{ObjectArgs, SceneArgs};
use crate::harness::studies::{inspect, sample_quality};
use crate::sim::scenario::Scenario;
use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

pub(super) fn planners() -> Result<()> {
    for e in crate::planner::registry::entries() {
        println!("{:<10} {}", e.name, e.about);
    }
    Ok(())
}

pub(super) fn scenarios(objects: ObjectArgs) -> Result<()> {
    println!("{:<14} {:<7} {:>7} {:>8}", "scenario", "set", "copies", "objects");
    for c in objects.source().scenario_counts()? {
        let s = c.scenario;
        let total = c.kinds.map(|n| (n * s.copies()).to_string()).unwrap_or_else(|| "--objects DIR".into());
        println!("{:<14} {:<7} {:>7} {:>8}", s.name(), s.object_set(), s.copies(), total);
    }
    Ok(())
}

pub(super) fn scene(args: SceneArgs) -> Result<()> {
    let scene = args.build()?;
    let rec = crate::sim::export::write_scene_dir(&scene, &args.camera.config(), &args.out)?;
    eprintln!(
        "{}: {} objects, target '{}' ({} instances), settled in {:.2} s simulated ({} re-drops), build {:.3} s + settle {:.3} s wall; wrote {}",
        args.scenario,
        rec.objects.len(),
        rec.target_kind,
        rec.target_instances.len(),
        scene.stats.sim_time,
        scene.stats.redrops,
        scene.stats.build_s,
        scene.stats.settle_s,
        args.out.display()
    );
    Ok(())
}

/// `inspect`.
#[derive(Args, Debug)]
pub struct InspectArgs {
    #[command(flatten)]
    scene: SceneArgs,
    /// Candidates per target instance and sampler.
    #[arg(long, default_value_t = inspect::DEFAULT_CANDIDATES, value_parser = clap::value_parser!(u64).range(1..=10000))]
    candidates: u64,
}

pub(super) fn inspect(a: InspectArgs) -> Result<()> {
    let scene = a.scene.build()?;
    let n = inspect::inspect(&scene, &a.scene.camera.config(), a.candidates as usize, &a.scene.out)?;
    println!("{n} candidates on the {} '{}' targets; wrote {}", scene.target_instances.len(), scene.target_kind_name(), a.scene.out.display());
    Ok(())
}

/// `sample-quality`.
#[derive(Args, Debug)]
pub struct SampleQualityArgs {
    /// Scenario name.
    #[arg(long, default_value_t = sample_quality::DEFAULT_SCENARIO)]
    scenario: Scenario,
    /// Number of scenes.
    #[arg(long, default_value_t = sample_quality::DEFAULT_SCENES)]
    scenes: usize,
    /// Base seed.
    #[arg(long, default_value_t = crate::harness::running::split::TrialSeeds::default().seed)]
    seed: u64,
    /// Candidates per target instance and sampler.
    #[arg(long, default_value_t = sample_quality::DEFAULT_CANDIDATES, value_parser = clap::value_parser!(u64).range(1..=10000))]
    candidates: u64,
    /// Worker threads.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    #[command(flatten)]
    objects: ObjectArgs,
}

pub(super) fn sample_quality(a: SampleQualityArgs) -> Result<()> {
    sample_quality::run(a.scenario, &a.objects.load(a.scenario)?, a.scenes, a.seed, a.candidates as usize, a.jobs, &a.out)?;
    Ok(())
}

/// `gen-objects`.
#[derive(Args, Debug)]
pub struct GenObjectsArgs {
    /// Output folder.
    #[arg(long, default_value = crate::objects::LIBRARY_FOLDER)]
    out: PathBuf,
}

pub(super) fn gen_objects(a: GenObjectsArgs) -> Result<()> {
    let kinds = crate::objects::generate::write_library(&a.out)?;
    println!("wrote {} object kinds under {}", kinds.len(), a.out.display());
    Ok(())
}
