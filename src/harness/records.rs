//! trials.csv rows and the run manifest. One row per trial, appended and flushed as each
//! trial finishes; summary.csv is derived from the rows and rewritten after every trial.
use crate::report::table::SummaryRow;
use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::io::Write;
use std::path::Path;

/// One trial's result (a row of trials.csv). Empty optional fields mean "no candidate
/// executed" (outcome `no_grasp`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrialRecord {
    /// Scenario name.
    pub scenario: String,
    /// Planner name.
    pub planner: String,
    /// Trial index i.
    pub trial: u64,
    /// Trial seed, derived from (S0, scenario, i).
    pub seed: u64,
    /// Target kind.
    pub target_kind: String,
    /// Objects in the scene.
    pub n_objects: usize,
    /// Instances of the target kind.
    pub n_target_instances: usize,
    /// Target instance the executed candidate aimed at.
    pub chosen_instance: Option<usize>,
    /// 1 when the outcome is success.
    pub success: u8,
    /// success, wrong_object, empty, ik_failed, slipped, sim_error or no_grasp.
    pub outcome: String,
    /// Planner score of the executed candidate.
    pub score: Option<f64>,
    /// Executed TCP position x (world, m).
    pub x: Option<f64>,
    /// Executed TCP position y.
    pub y: Option<f64>,
    /// Executed TCP position z.
    pub z: Option<f64>,
    /// Executed TCP orientation, quaternion w.
    pub qw: Option<f64>,
    /// Quaternion x.
    pub qx: Option<f64>,
    /// Quaternion y.
    pub qy: Option<f64>,
    /// Quaternion z.
    pub qz: Option<f64>,
    /// Planned opening, m.
    pub width: Option<f64>,
    /// Planner wall time, ms.
    pub plan_ms: f64,
    /// IK + grasp execution wall time, ms.
    pub sim_ms: f64,
    /// Scene build + settle + render wall time, ms.
    pub settle_ms: f64,
    /// mj_step calls while settling.
    pub settle_steps: usize,
    /// mj_step calls while executing.
    pub exec_steps: usize,
    /// Candidates the planner returned.
    pub candidates: usize,
    /// Candidates offered to IK until one was reachable.
    pub ik_tried: usize,
    /// Target instances with at least one visible pixel.
    pub visible_targets: usize,
    /// Object held at the end, if any (target or not).
    pub held_instance: Option<usize>,
}

impl TrialRecord {
    /// A record with identity fields set and everything else empty.
    pub fn new(scenario: &str, planner: &str, trial: u64, seed: u64) -> TrialRecord {
        TrialRecord {
            scenario: scenario.into(),
            planner: planner.into(),
            trial,
            seed,
            target_kind: String::new(),
            n_objects: 0,
            n_target_instances: 0,
            chosen_instance: None,
            success: 0,
            outcome: String::new(),
            score: None,
            x: None,
            y: None,
            z: None,
            qw: None,
            qx: None,
            qy: None,
            qz: None,
            width: None,
            plan_ms: 0.0,
            sim_ms: 0.0,
            settle_ms: 0.0,
            settle_steps: 0,
            exec_steps: 0,
            candidates: 0,
            ik_tried: 0,
            visible_targets: 0,
            held_instance: None,
        }
    }
}

/// Reads the finished rows of an existing trials.csv. A last line cut short by a crash (no
/// final newline) is dropped from the file; any other malformed row is an error naming the
/// line. Duplicate trial indices are an error.
pub fn read_trials(path: &Path) -> Result<Vec<TrialRecord>> {
    if !path.exists() {
        return Ok(Vec::new());
    }
    let mut text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    if !text.is_empty() && !text.ends_with('\n') {
        let keep = text.rfind('\n').map(|i| i + 1).unwrap_or(0);
        text.truncate(keep);
        std::fs::write(path, &text).with_context(|| format!("dropping the unfinished last line of {}", path.display()))?;
    }
    let mut rdr = csv::ReaderBuilder::new().from_reader(text.as_bytes());
    let mut rows = Vec::new();
    let mut seen = BTreeSet::new();
    for (k, row) in rdr.deserialize::<TrialRecord>().enumerate() {
        let row = row.with_context(|| format!("{}: line {} is not a valid trial row", path.display(), k + 2))?;
        if !seen.insert(row.trial) {
            bail!("{}: trial {} appears twice (line {}); the file is corrupt", path.display(), row.trial, k + 2);
        }
        rows.push(row);
    }
    Ok(rows)
}

/// Appends rows to trials.csv, one flushed line per trial.
pub struct TrialWriter {
    inner: csv::Writer<std::fs::File>,
}

impl TrialWriter {
    /// Opens for appending, writing the header when the file is new or empty.
    pub fn open(path: &Path) -> Result<TrialWriter> {
        let fresh = std::fs::metadata(path).map(|m| m.len() == 0).unwrap_or(true);
        let file = std::fs::OpenOptions::new().create(true).append(true).open(path).with_context(|| format!("opening {}", path.display()))?;
        let inner = csv::WriterBuilder::new().has_headers(fresh).from_writer(file);
        Ok(TrialWriter { inner })
    }

    /// Appends one row and flushes it to the file.
    pub fn append(&mut self, rec: &TrialRecord) -> Result<()> {
        self.inner.serialize(rec)?;
        self.inner.flush()?;
        Ok(())
    }
}

/// The summary of some rows (one scenario, one planner): Wilson 95% interval in percent.
pub fn summarize(scenario: &str, planner: &str, rows: &[TrialRecord]) -> SummaryRow {
    let successes = rows.iter().filter(|r| r.success == 1).count() as u64;
    let mean_plan = if rows.is_empty() { 0.0 } else { rows.iter().map(|r| r.plan_ms).sum::<f64>() / rows.len() as f64 };
    SummaryRow::from_counts(scenario, planner, successes, rows.len() as u64, mean_plan)
}

/// Writes summary.csv atomically.
pub fn write_summary(path: &Path, row: &SummaryRow) -> Result<()> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.serialize(row)?;
    let bytes = w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?;
    crate::report::write_atomic(path, &bytes)?;
    Ok(())
}

/// Writes bytes and flushes (used for the manifest).
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut f = std::fs::File::create(path).with_context(|| format!("creating {}", path.display()))?;
    f.write_all(bytes)?;
    f.sync_all()?;
    Ok(())
}
