//! Runs a suite into a folder:
//! - DIR/runs/LABEL/SCENARIO/: every (planner, scenario) pair, by the runner, exactly as
//!   `clutterbench run` with the suite's settings (and `--label LABEL` where the label is not
//!   the planner's name) would write it; trial seeds depend only on (seed, scenario, trial),
//!   so every planner meets the same scenes and targets;
//! - DIR/suite.toml, a copy of the suite file, and DIR/suite.json, its hash and the shard;
//! - for a whole (unsharded) suite, the tables and the report in DIR ([`write_suite_outputs`]).
//!
//! Every planner is built (its weights loaded) and every object set read before the first
//! trial, so a mistake fails in seconds, not hours. Rerunning resumes, pair by pair.
use super::suite::Suite;
use crate::harness::results::tables::{write_tables, TableNames, TableOptions};
use crate::harness::running::object_source::ObjectSource;
use crate::harness::running::runner::{self, RunRequest};
use crate::harness::running::scene_cache::SceneCache;
use crate::harness::running::trial_set::TrialSet;
use crate::planner::memo::{self, StageMemo};
use crate::planner::PlanConfig;
use crate::report::table::SummaryRow;
use crate::shard::Shard;
use crate::sim::execute::ExecConfig;
use crate::sim::scenario::Scenario;
use crate::sim::scene::SettleConfig;
use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// What made a suite folder (DIR/suite.json).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SuiteRecord {
    /// sha256 of the suite file; DIR/suite.toml is a copy of it.
    pub suite_sha256: String,
    /// The suite file as named on the command line.
    pub source: String,
    /// The slice of every pair's trials the folder holds, `K/N` with K from 1; absent for a
    /// whole suite.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<String>,
    /// The shard folders `merge` joined into this one, in shard order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub merged_from: Vec<String>,
}

impl SuiteRecord {
    /// Reads DIR/suite.json; an error says the folder is not a suite folder.
    pub fn read(dir: &Path) -> Result<SuiteRecord> {
        let path = dir.join("suite.json");
        let text = std::fs::read_to_string(&path).with_context(|| format!("{} is not a suite folder (no suite.json)", dir.display()))?;
        serde_json::from_str(&text).with_context(|| format!("{} is not a suite record", path.display()))
    }

    /// Writes DIR/suite.json and DIR/suite.toml (the suite's text).
    pub fn write(&self, dir: &Path, suite_text: &str) -> Result<()> {
        crate::report::write_atomic(&dir.join("suite.toml"), suite_text.as_bytes())?;
        crate::report::write_atomic(&dir.join("suite.json"), (serde_json::to_string_pretty(self)? + "\n").as_bytes())?;
        Ok(())
    }
}

/// The run folder of one pair in a suite folder.
pub fn run_dir(dir: &Path, label: &str, scenario: Scenario) -> PathBuf {
    dir.join("runs").join(label).join(scenario.name())
}

/// A suite folder's tables: table.md, table.tex and summary.csv (every cell), with
/// table-cells.csv and table-details.md beside them, planners in the suite's order.
pub fn write_suite_tables(dir: &Path, suite: &Suite) -> Result<Vec<PathBuf>> {
    let names = TableNames { stem: "table".into(), csv: "summary.csv".into() };
    write_tables(&dir.join("runs"), dir, &names, &TableOptions { order: suite.labels(), allow_mixed_weights: false })
}

/// A whole suite's outputs: its tables ([`write_suite_tables`]) and the page to browse,
/// DIR/index.html with its charts and galleries ([`crate::harness::results::report_page::write_report`]).
pub fn write_suite_outputs(dir: &Path, suite: &Suite, jobs: usize) -> Result<()> {
    write_suite_tables(dir, suite)?;
    let name = suite.path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let options = crate::harness::results::report_page::ReportOptions { order: suite.labels(), jobs: jobs.max(1), title: format!("clutterbench suite {name}"), ..Default::default() };
    let summary = crate::harness::results::report_page::write_report(&dir.join("runs"), dir, &options)?;
    for n in &summary.notes {
        eprintln!("report: not shown: {n}");
    }
    Ok(())
}

/// A suite request.
pub struct SuiteRequest<'a> {
    /// The checked suite.
    pub suite: &'a Suite,
    /// The suite folder.
    pub out: PathBuf,
    /// Worker threads (trials of one pair in parallel).
    pub jobs: usize,
    /// The slice of every pair's trials to run.
    pub shard: Shard,
    /// Resume past a changed suite file or run.json (recorded in each run.json).
    pub force_resume: bool,
    /// Where the object sets come from.
    pub objects: ObjectSource,
}

/// Runs (or resumes) the suite; returns every pair's summary in suite order (planner-major).
pub fn run(req: &SuiteRequest<'_>) -> Result<Vec<SummaryRow>> {
    let suite = req.suite;
    let planners = suite.build_planners()?;
    let mut kinds = Vec::new();
    for &s in &suite.scenarios {
        kinds.push(req.objects.load(s)?);
    }
    std::fs::create_dir_all(&req.out).with_context(|| format!("creating {}", req.out.display()))?;
    let want = SuiteRecord { suite_sha256: suite.sha256.clone(), source: suite.path.display().to_string(), shard: (req.shard.count > 1).then(|| req.shard.one_based()), merged_from: Vec::new() };
    admit(&req.out, &want, suite, req.force_resume)?;

    let trials = TrialSet { count: suite.trials, shard: req.shard };
    // Every planner meets the same scenes: settle each once (the first planner), restore it
    // for the others.
    let scenes = SceneCache::default();
    // Planners that compute a stage alike (6gn's rows their samples, g2n2's rows their node
    // features) compute it once a trial: the first row to meet an input keeps its result.
    let stages = StageMemo::shared(planners.iter().filter_map(|p| p.shared_stage()));
    for stage in &stages {
        let labels: Vec<&str> = suite.planners.iter().zip(&planners).filter(|(_, p)| p.shared_stage() == Some(stage.as_str())).map(|(s, _)| s.label.as_str()).collect();
        eprintln!("suite: {} share their {} (computed once a trial)", labels.join(", "), stage.split(':').next().unwrap_or(stage));
    }
    let memo = StageMemo::new(stages, memo::DEFAULT_BUDGET);
    let mut summaries = Vec::new();
    let cells = suite.planners.len() * suite.scenarios.len();
    let mut suite_progress = SuiteProgress::new(cells);
    for (p, planner) in suite.planners.iter().zip(&planners) {
        for (&scenario, kinds) in suite.scenarios.iter().zip(&kinds) {
            suite_progress.start(&p.label, scenario, &run_dir(&req.out, &p.label, scenario), trials.len());
            let run = RunRequest {
                planner: planner.as_ref(),
                label: Some(p.label.clone()),
                scenario,
                trials,
                seeds: suite.seeds,
                out: run_dir(&req.out, &p.label, scenario),
                jobs: req.jobs,
                plan: PlanConfig { candidates_per_instance: suite.candidates },
                camera: suite.camera,
                settle: SettleConfig { sleep: suite.sleep, ..SettleConfig::default() },
                exec: ExecConfig { sleep: suite.sleep || suite.sleep_execution, ..ExecConfig::default() },
                kinds,
                objects_dir: req.objects.manifest_dir(scenario),
                force_resume: req.force_resume,
                save_candidates: false,
                scenes: Some(&scenes),
                memo: Some(&memo),
            };
            summaries.push(runner::run(&run).with_context(|| format!("{} on {} (suite {})", p.label, scenario, suite.path.display()))?);
            suite_progress.finish();
        }
    }
    let (settled, restored) = scenes.counts();
    eprintln!("suite: {settled} scenes settled once and restored {restored} times for the other planners");
    let (hits, misses) = memo.counts();
    if hits + misses > 0 {
        eprintln!("suite: shared stages: {hits} taken from another row, {misses} computed");
    }
    if !trials.is_shard() {
        write_suite_outputs(&req.out, suite, req.jobs)?;
    }
    Ok(summaries)
}

/// Suite-level progress on stderr: which cell of how many, and a rough time left (this
/// session's seconds per trial computed times the trials left; cells differ in cost, so it
/// firms up as the suite goes).
struct SuiteProgress {
    cells: usize,
    cell: usize,
    started: std::time::Instant,
    /// Trials this session has computed, and at most how many are left after the current
    /// cell's.
    computed: u64,
    pending: u64,
    /// The current cell's trials to compute.
    current: u64,
}

impl SuiteProgress {
    fn new(cells: usize) -> SuiteProgress {
        SuiteProgress { cells, cell: 0, started: std::time::Instant::now(), computed: 0, pending: 0, current: 0 }
    }

    /// A cell starts: `todo` of its trials are not in its folder yet (a rough count: the
    /// folder's rows beyond the set are not subtracted).
    fn start(&mut self, label: &str, scenario: Scenario, dir: &Path, trials: u64) {
        self.cell += 1;
        let done = crate::harness::running::records::read_trials(&dir.join("trials.csv")).map(|r| r.len() as u64).unwrap_or(0);
        self.current = trials.saturating_sub(done);
        // Later cells are counted whole: a resumed suite's estimate runs high.
        self.pending = trials * (self.cells - self.cell) as u64;
        let eta = match self.computed {
            0 => String::from("time left: known after the first computed cell"),
            n => {
                let per = self.started.elapsed().as_secs_f64() / n as f64;
                let left = per * (self.current + self.pending) as f64;
                let left = if left < 120.0 { format!("{left:.0} s") } else { format!("{:.0} min", left / 60.0) };
                format!("roughly {left} left at this session's {per:.1} s a trial")
            }
        };
        eprintln!("suite: cell {} of {}: {label} on {scenario}, {} of {trials} trials to run; {eta}", self.cell, self.cells, self.current);
    }

    fn finish(&mut self) {
        self.computed += self.current;
    }
}

/// Refuses a folder made by another suite file or another shard unless `force`; writes
/// suite.toml and suite.json for a new or forced folder.
fn admit(dir: &Path, want: &SuiteRecord, suite: &Suite, force: bool) -> Result<()> {
    if dir.join("suite.json").exists() {
        let have = SuiteRecord::read(dir)?;
        let mut differs = Vec::new();
        if have.suite_sha256 != want.suite_sha256 {
            differs.push(format!(
                "suite file: folder has sha256 {} (from {}; see {}), command has {} ({})",
                have.suite_sha256,
                have.source,
                dir.join("suite.toml").display(),
                want.suite_sha256,
                want.source
            ));
        }
        if have.shard != want.shard {
            let shown = |s: &Option<String>| s.clone().unwrap_or_else(|| "the whole suite".into());
            differs.push(format!("shard: folder has {}, command asks {}", shown(&have.shard), shown(&want.shard)));
        }
        if differs.is_empty() {
            return Ok(());
        }
        if !force {
            bail!("{} holds a run of another suite or shard ({}); rerun with the same suite file and --shard, choose another --out, or pass --force-resume", dir.display(), differs.join("; "));
        }
    }
    want.write(dir, &suite.text)
}
