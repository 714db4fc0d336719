//! Command-line interface: clap types and dispatch, one file per command group, each turning
//! its arguments into one library call and printing what came back. Defaults come from the
//! library. [`main`] is the whole `clutterbench` program, so a binary of your own can
//! register planners first and then be the same tool (`examples/custom_planner.rs`).
//! - [`args`]: the flag groups several commands share (objects, camera, reflex, one scene);
//! - [`run`]: `run`, `observe`;
//! - [`suite`]: `suite`, `merge`;
//! - [`results`]: `table`, `report`, `compare`, `replay`;
//! - [`world`]: `planners`, `scenarios`, `scene`, `inspect`, `sample-quality`, `gen-objects`;
//! - [`data`]: `collect`, `dataset-stats`;
//! - [`train`]: `train`, `evaluate`, `evaluate-6gn`, `nn-parity-dump`.
// Doc comments here are clap's help texts; flattened groups and the command enum have none.
#![allow(missing_docs)]
pub mod args;
pub mod data;
pub mod results;
pub mod run;
pub mod suite;
pub mod train;
pub mod world;

use anyhow::Result;
use clap::{Parser, Subcommand};

/// Benchmark harness for target-driven 6-DoF grasping in dense clutter (MuJoCo).
#[derive(Parser, Debug)]
#[command(name = "clutterbench", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// List the planners, one line each.
    Planners,
    /// Paired comparison of two run folders (same scenario, split and --seed): success counts
    /// on the shared trials and the exact McNemar p-value; given two planners' folders of run
    /// folders (e.g. OUT/runs/g2n2 and OUT/runs/gsp), one comparison per scenario in both, with
    /// p also adjusted by Holm's correction across them.
    Compare(results::CompareArgs),
    /// Write a random G2N2, graph batches and our outputs for benchmarks/torch_parity.py, and
    /// random 6gn networks, a cloud and our outputs and times for benchmarks/torch_graspnet.py.
    NnParityDump(train::ParityDumpArgs),
    /// Execute every sampler's candidates in simulation on a few scenes: the fraction that
    /// succeeds per sampler (candidates.csv, summary.csv).
    SampleQuality(world::SampleQualityArgs),
    /// One scene's candidates from every sampler with collision flags: candidates.csv,
    /// candidates.png (over the RGB image), grid_slices.png, plus the scene files.
    Inspect(world::InspectArgs),
    /// Generate the object library (URDF + OBJ files) from the built-in catalogue.
    GenObjects(world::GenObjectsArgs),
    /// Collect every summary.csv under --runs into CSV, Markdown and LaTeX tables.
    Table(results::TableArgs),
    /// Run (or resume) every (planner, scenario) pair of a suite file into
    /// OUT/runs/LABEL/SCENARIO (as `run` would), then write OUT/table.md, table.tex and
    /// summary.csv. Every planner is built before the first trial.
    Suite(suite::SuiteArgs),
    /// Join the shard folders of one suite into the folder one unsharded run writes, tables
    /// included; refuses shards of different suites, code, weights or settings, and missing
    /// or overlapping trials.
    Merge(suite::MergeArgs),
    /// A page to browse for every run under --runs: OUT/index.html with the success table,
    /// the success chart (plots/success.svg, .png), one scene per scenario (scenes/strip.png)
    /// and per cell its first trials, failures first, re-rendered from their seeds with the
    /// executed grasp drawn (cells/PLANNER/SCENARIO/trial_NNNN.png).
    Report(results::ReportArgs),
    /// Run (or resume) N trials of one planner on one scenario into DIR.
    Run(run::RunArgs),
    /// List the six scenarios with their object counts.
    Scenarios(args::ObjectArgs),
    /// Build, settle and render one scene; write scene.xml, rgb.png, depth.png, mask.png, scene.json.
    Scene(args::SceneArgs),
    /// Write one trial's observation exactly as an external planner receives it
    /// (OUT/observation.msg, docs/planner-protocol.md), for developing a planner offline.
    Observe(run::ObserveArgs),
    /// Collect labelled grasp attempts on random clutter of the training blocks (resumable
    /// per arrangement): OUT/manifest.json, arrangements.jsonl, candidates.csv.
    Collect(data::CollectArgs),
    /// Train one network on a collected dataset (resumable per epoch): weights/next/<NET>.safetensors
    /// with its sidecar, and the learning curve in --report-dir.
    Train(train::TrainArgs),
    /// The trained scorers on the same held-out candidates (the validation arrangements of
    /// training's split): ROC-AUC, accuracy and precision, overall and in dense clutter.
    Evaluate(train::EvaluateArgs),
    /// The trained 6gn networks on the held-out arrangements: the evaluator's AUC on every
    /// attempt, the sampler's coverage of the successful ones (1 cm, 15 degrees) and the
    /// evaluator's mean score before and after refinement.
    #[command(name = "evaluate-6gn")]
    EvaluateSixDof(train::EvaluateSixDofArgs),
    /// Simulate one recorded trial again (its scene from the recorded seed, then the recorded
    /// executed grasp, not a new plan) and film it: OUT/frames/{camera,side}_NNNN.png,
    /// OUT/{camera,side}.mp4 when ffmpeg is on PATH, and OUT/replay.json with the replayed
    /// outcome and disturbance beside the recorded ones. Fails when they differ.
    Replay(results::ReplayArgs),
    /// Why held objects slip: every selected trial's executed grasp executed again from its
    /// rebuilt scene while the grip on the instance aimed at is measured (its centre of mass in
    /// the hand's frame, each pad's force and contacts, the friction the squeeze would need,
    /// slide and turn in the hand, when it lost a pad): OUT/grip.csv and OUT/summary.md.
    SlipStudy(results::SlipStudyArgs),
    /// Arrangements, attempts and positives per sampler and per density of a dataset folder
    /// (printed and written to DIR/stats.csv).
    DatasetStats(data::DatasetStatsArgs),
}

/// The `clutterbench` program: parses the process's arguments, runs the command, prints the
/// error chain and exits with status 1 on an error. Call [`crate::planner::register`] first
/// to add planners of your own.
pub fn main() {
    crate::alloc::keep_freed_memory();
    let cli = Cli::parse();
    if let Err(err) = dispatch(cli) {
        eprintln!("error: {err}");
        for cause in err.chain().skip(1) {
            eprintln!("  caused by: {cause}");
        }
        std::process::exit(1);
    }
}

/// Runs one parsed command.
pub fn dispatch(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Planners => world::planners(),
        Command::Compare(a) => results::compare(a),
        Command::NnParityDump(a) => train::parity_dump(a),
        Command::SampleQuality(a) => world::sample_quality(a),
        Command::Inspect(a) => world::inspect(a),
        Command::GenObjects(a) => world::gen_objects(a),
        Command::Table(a) => results::table(a),
        Command::Suite(a) => suite::suite(a),
        Command::Merge(a) => suite::merge(a),
        Command::Report(a) => results::report(a),
        Command::Run(a) => run::run(a),
        Command::Scenarios(a) => world::scenarios(a),
        Command::Scene(a) => world::scene(a),
        Command::Observe(a) => run::observe(a),
        Command::Collect(a) => data::collect(a),
        Command::Train(a) => train::train(a),
        Command::Evaluate(a) => train::evaluate(a),
        Command::EvaluateSixDof(a) => train::evaluate_sixdof(a),
        Command::Replay(a) => results::replay(a),
        Command::SlipStudy(a) => results::slip_study(a),
        Command::DatasetStats(a) => data::dataset_stats(a),
    }
}
