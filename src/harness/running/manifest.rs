//! run.json: what made a run (the code's git commit, every configuration, the arguments, the
//! planner's weights) and the resumes forced past a difference. A rerun into a folder resumes
//! only when its manifest equals the folder's, or when `--force-resume` says so; a forced
//! resume is recorded with what differed, and one by other code (an adoption) also as such.
use crate::provenance::{differences, git_dirty, utc_now, GIT_COMMIT};
use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// What defines a run's results. Two commands with equal manifests produce identical outcome
/// columns; `--trials` and `--jobs` are not part of it (trial seeds do not depend on the
/// count, and jobs never change an outcome), so a run can be extended.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Planner name.
    pub planner: String,
    /// The planner's own settings (`Planner::config`; null when it has none).
    pub planner_config: Value,
    /// The name the rows and tables give the planner when it is not `planner` (a suite's
    /// label, `run --label`); absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
    /// sha256 of each weights file the planner loads, by file name.
    pub weights: BTreeMap<String, String>,
    /// Scenario name.
    pub scenario: String,
    /// Base seed S0.
    pub seed: u64,
    /// The seed split the trials come from (absent in run.json files made before splits
    /// existed: their trials are the dev split's).
    #[serde(default)]
    pub split: super::split::Split,
    /// The slice of the trials the folder holds, `K/N` with K from 1 (`suite --shard`);
    /// absent for a whole run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<String>,
    /// Candidates per target instance.
    pub candidates: usize,
    /// Object set folder.
    pub objects: String,
    /// The only kind drawn as the target (`--target-kind`); absent: drawn from every kind.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target_kind: Option<String>,
    /// sha256 of every file the set's kinds are made from (URDFs and meshes), by path within
    /// the library (`blocks/arch.urdf`), so an edited object refuses a resume.
    #[serde(default)]
    pub object_files: BTreeMap<String, String>,
    /// Camera settings (resolution, noise model, range).
    pub camera: Value,
    /// Settling rules.
    pub settle: Value,
    /// Grasp execution settings.
    pub exec: Value,
    /// Crate version that wrote the run.
    pub version: String,
    /// Git commit of the code.
    pub commit: String,
    /// Uncommitted changes in the code at build time (null: unknown).
    pub dirty: Option<bool>,
    /// Resumes forced past a difference, oldest first. Not compared.
    #[serde(default)]
    pub forced_resumes: Vec<ForcedResume>,
    /// The forced resumes by another commit than the folder's (`scripts/adopt-runs.sh`, or a
    /// `--force-resume` after a rebuild), oldest first: which code took over the folder
    /// from which. Absent when there were none. Not compared.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub adopted_by: Vec<Adoption>,
    /// The shard folders `merge` joined into this one, in shard order. Not compared.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub merged_shards: Vec<MergedShard>,
}

/// Fields that say which trials a folder holds, of what: `--force-resume` may accept other
/// code or settings, never another of these (the rows would mix two runs).
const IDENTITY: [&str; 8] = ["planner", "label", "scenario", "split", "seed", "shard", "objects", "target_kind"];

/// One shard folder that `merge` took a run's rows from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MergedShard {
    /// `K/N`, K from 1.
    pub shard: String,
    /// The shard's suite folder, as given to `merge`.
    pub folder: String,
    /// Rows taken from it.
    pub trials: usize,
}

/// One `--force-resume` past a differing manifest.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ForcedResume {
    /// Commit of the code that resumed.
    pub commit: String,
    /// Its dirty flag.
    pub dirty: Option<bool>,
    /// When, UTC (RFC 3339).
    pub at_utc: String,
    /// Rows already in trials.csv: they were made under the folder's earlier manifest.
    pub kept_trials: usize,
    /// What differed, one "field: folder has A, command asks B" per field.
    pub differences: Vec<String>,
}

/// A forced resume by another commit than the one in the folder's run.json: from then on
/// run.json's `commit` is the adopter's, and this says whose the kept rows were.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Adoption {
    /// Commit of the code that adopted the folder.
    pub commit: String,
    /// Its dirty flag.
    pub dirty: Option<bool>,
    /// The folder's commit before ("unknown" for a run.json without one): the code that
    /// made or last adopted it. trials.csv's `commit` names each row's own.
    pub from_commit: String,
    /// When, UTC (RFC 3339).
    pub at_utc: String,
    /// Rows already in trials.csv, kept.
    pub kept_trials: usize,
}

/// Why a folder refuses a resume.
#[derive(Debug, thiserror::Error)]
pub enum ResumeError {
    /// run.json predates the fields that record code and configuration.
    #[error("{} was made by an older clutterbench (its run.json lacks today's fields); rerun into a new --out or use --force-resume", dir.display())]
    OldFormat {
        /// The run folder.
        dir: PathBuf,
    },
    /// The manifests differ in what the folder's trials are.
    #[error("{} holds another run ({}); --force-resume never changes a folder's planner, label, scenario, split, seed, shard or object set, so choose another --out", dir.display(), differences.join("; "))]
    Identity {
        /// The run folder.
        dir: PathBuf,
        /// One entry per differing identity field.
        differences: Vec<String>,
    },
    /// The manifests differ.
    #[error("{} holds a run made with different code, configuration or arguments ({}); rerun with the same build and arguments to resume, choose another --out, or pass --force-resume to resume anyway (recorded in run.json)", dir.display(), differences.join("; "))]
    Differs {
        /// The run folder.
        dir: PathBuf,
        /// One entry per differing field.
        differences: Vec<String>,
    },
}

/// What the folder's run.json allows.
#[derive(Clone, Debug, PartialEq)]
pub enum Admission {
    /// No run.json: a new run.
    New,
    /// Same manifest: resume.
    Same,
    /// Different, resumed anyway.
    Forced {
        /// What differed.
        differences: Vec<String>,
        /// The folder's earlier forced resumes (empty for an old-format run.json).
        earlier: Vec<ForcedResume>,
        /// The shards the folder was merged from (kept: its rows still come from them).
        merged: Vec<MergedShard>,
        /// The folder's earlier adoptions.
        adopted: Vec<Adoption>,
        /// The folder's commit ("unknown" when its run.json has none).
        folder_commit: String,
    },
}

/// Compares the folder's run.json (if any) with `want`; refuses a differing or old-format
/// one unless `force`. Writes nothing.
pub fn admit(path: &Path, want: &Manifest, force: bool) -> Result<Admission> {
    if !path.exists() {
        return Ok(Admission::New);
    }
    let dir = path.parent().unwrap_or(path).to_path_buf();
    let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    let mut folder: Value = serde_json::from_str(&text).with_context(|| format!("{} is not a clutterbench run manifest", path.display()))?;
    if folder.get("planner").is_none() {
        anyhow::bail!("{} is not a clutterbench run manifest (no planner)", path.display());
    }
    // Made before splits existed: its trials are the dev split's (the same derivation).
    if let Some(m) = folder.as_object_mut() {
        m.entry("split").or_insert_with(|| Value::from(super::split::Split::Dev.name()));
    }
    // Both sides through the same text form, so a float parsed back compares equal.
    let command: Value = serde_json::from_str(&serde_json::to_string(want)?)?;
    let diffs = differences(&folder, &command);
    let identity: Vec<String> = diffs.iter().filter(|d| IDENTITY.iter().any(|k| d.starts_with(&format!("{k}:")) || d.starts_with(&format!("{k}.")))).cloned().collect();
    if !identity.is_empty() {
        return Err(ResumeError::Identity { dir, differences: identity }.into());
    }
    let folder_commit = folder.get("commit").and_then(Value::as_str).unwrap_or("unknown").to_string();
    let (earlier, merged, adopted) = match serde_json::from_value::<Manifest>(folder) {
        Ok(m) => (m.forced_resumes, m.merged_shards, m.adopted_by),
        Err(_) if force => (Vec::new(), Vec::new(), Vec::new()),
        Err(_) => return Err(ResumeError::OldFormat { dir }.into()),
    };
    match (diffs.is_empty(), force) {
        (true, _) => Ok(Admission::Same),
        (false, true) => Ok(Admission::Forced { differences: diffs, earlier, merged, adopted, folder_commit }),
        (false, false) => Err(ResumeError::Differs { dir, differences: diffs }.into()),
    }
}

/// Writes run.json for a new or forced run (a forced one appends its record to the folder's
/// history, and to `adopted_by` when its commit is not the folder's; `want` becomes the
/// folder's manifest, so the same command resumes again without force); leaves it as it is
/// for `Same`.
pub fn record(path: &Path, want: &Manifest, admission: Admission, kept_trials: usize) -> Result<()> {
    let manifest = match admission {
        Admission::Same => return Ok(()),
        Admission::New => want.clone(),
        Admission::Forced { differences, mut earlier, merged, mut adopted, folder_commit } => {
            let at_utc = utc_now();
            if folder_commit != want.commit {
                adopted.push(Adoption { commit: want.commit.clone(), dirty: want.dirty, from_commit: folder_commit, at_utc: at_utc.clone(), kept_trials });
            }
            earlier.push(ForcedResume { commit: GIT_COMMIT.into(), dirty: git_dirty(), at_utc, kept_trials, differences });
            Manifest { forced_resumes: earlier, adopted_by: adopted, merged_shards: merged, ..want.clone() }
        }
    };
    write(path, &manifest)
}

/// Writes `manifest` to `path` (run.json) atomically.
pub fn write(path: &Path, manifest: &Manifest) -> Result<()> {
    crate::report::write_atomic(path, (serde_json::to_string_pretty(manifest)? + "\n").as_bytes())?;
    Ok(())
}

/// Reads a run folder's run.json.
pub fn read(path: &Path) -> Result<Manifest> {
    let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    serde_json::from_str(&text).with_context(|| format!("{} is not a run manifest of this clutterbench", path.display()))
}
