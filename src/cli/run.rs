//! Running trials: `run` (N trials of one planner on one scenario) and `observe` (one trial's
//! observation as an external planner receives it).
use super::args::{CameraArgs, ObjectArgs, ReflexArgs};
use crate::harness::running::split::{Split, TrialSeeds};
use crate::harness::running::trial_set::{TrialSet, PAPER_TRIALS};
use crate::planner::PlanConfig;
use crate::sim::scenario::Scenario;
use crate::sim::scene::SettleConfig;
use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

/// `run`.
#[derive(Args, Debug)]
pub struct RunArgs {
    /// Planner spec NAME[:KEY=VALUE,...] (see `clutterbench planners`); learned planners load
    /// weights/next/<net>.safetensors unless e.g. `g2n2:weights=PATH,encoder=PATH,completion=PATH`.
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
    #[arg(long, default_value_t = PAPER_TRIALS, value_parser = clap::value_parser!(u64).range(1..))]
    trials: u64,
    /// Seed split: dev (debugging, tests, tuning) or test (published tables only; never
    /// tune on it).
    #[arg(long, default_value_t = TrialSeeds::default().split)]
    split: Split,
    /// Base seed S0 within the split.
    #[arg(long, default_value_t = TrialSeeds::default().seed)]
    seed: u64,
    /// Output folder: trials.csv, summary.csv, run.json, errors.log. Rerunning resumes.
    #[arg(long)]
    out: PathBuf,
    /// Worker threads (trials in parallel). Never changes an outcome.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    /// Candidates sampled per target instance.
    #[arg(long, default_value_t = PlanConfig::default().candidates_per_instance as u64, value_parser = clap::value_parser!(u64).range(1..=100000))]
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
    /// MuJoCo's sleeping in settling and in the trial's execution: objects at rest are not
    /// simulated until touched (off by default; recorded in run.json; it failed the
    /// sleeping study's agreement rule, results/speed/sleeping/summary.md).
    #[arg(long)]
    sleep: bool,
    /// MuJoCo's sleeping in the trial's execution only: the settled scene is the one a run
    /// without sleeping settles (recorded in run.json as exec.sleep; the published suites
    /// use it, results/speed/sleeping/summary-execution.md).
    #[arg(long, conflicts_with = "sleep")]
    sleep_execution: bool,
}

pub(super) fn run(a: RunArgs) -> Result<()> {
    let reflex = a.reflex.config()?;
    let planner = crate::planner::by_name(&a.planner)?;
    let kinds = a.objects.load(a.scenario)?;
    let req = crate::harness::running::runner::RunRequest {
        planner: planner.as_ref(),
        label: a.label,
        scenario: a.scenario,
        trials: TrialSet::all(a.trials),
        seeds: TrialSeeds { split: a.split, seed: a.seed },
        out: a.out.clone(),
        jobs: a.jobs,
        plan: PlanConfig { candidates_per_instance: a.candidates as usize },
        camera: a.camera.config(),
        settle: SettleConfig { sleep: a.sleep, ..SettleConfig::default() },
        exec: crate::sim::execute::ExecConfig { reflex, sleep: a.sleep || a.sleep_execution, ..Default::default() },
        kinds: &kinds,
        objects_dir: a.objects.source().manifest_dir(a.scenario),
        force_resume: a.force_resume,
        save_candidates: a.save_candidates,
        scenes: None,
        memo: None,
    };
    let s = crate::harness::running::runner::run(&req)?;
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
        a.out.display()
    );
    Ok(())
}

/// `observe`.
#[derive(Args, Debug)]
pub struct ObserveArgs {
    /// Scenario name (see `clutterbench scenarios`).
    #[arg(long)]
    scenario: Scenario,
    /// Seed split, as `run --split`.
    #[arg(long, default_value_t = TrialSeeds::default().split)]
    split: Split,
    /// Base seed, as `run --seed`.
    #[arg(long)]
    seed: u64,
    /// Trial index, as in trials.csv.
    #[arg(long)]
    trial: u64,
    /// Candidates per target instance, as `run --candidates`.
    #[arg(long, default_value_t = PlanConfig::default().candidates_per_instance)]
    candidates: usize,
    /// Output folder (created if missing).
    #[arg(long)]
    out: PathBuf,
    #[command(flatten)]
    objects: ObjectArgs,
    #[command(flatten)]
    camera: CameraArgs,
}

pub(super) fn observe(a: ObserveArgs) -> Result<()> {
    let kinds = a.objects.load(a.scenario)?;
    let req = crate::harness::running::observe::ObservationRequest {
        scenario: a.scenario,
        seeds: TrialSeeds { split: a.split, seed: a.seed },
        trial: a.trial,
        candidates: a.candidates,
        kinds,
        camera: a.camera.config(),
    };
    let w = crate::harness::running::observe::write_observation(req, &a.out)?;
    eprintln!("{} trial {} (seed {}): {} targets, {} instances seen; wrote {} ({} bytes)", a.scenario, a.trial, w.seed, w.targets, w.instances, w.path.display(), w.bytes);
    Ok(())
}
