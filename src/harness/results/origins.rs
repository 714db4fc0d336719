//! Where a table's numbers come from, read back from each run folder: the commit that made
//! the run and those it was adopted from (run.json's `commit`, `dirty` and `adopted_by`), the
//! commits that computed its trials (trials.csv's `commit`), and the sha256 of the weights
//! its planner loaded (run.json's `weights`). A table refuses to put two different weights
//! under one label (two networks would read as one method) unless told to, and then says so.
use crate::harness::running::records::read_trials;
use anyhow::{bail, Context, Result};
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The flag that lets a table mix weights under one label.
pub const ALLOW_MIXED_WEIGHTS: &str = "--allow-mixed-weights";

/// What a trial row without a `commit` (made before the column) reads as.
const UNKNOWN: &str = "unknown";

/// One run folder's provenance.
#[derive(Clone, Debug, PartialEq)]
pub struct RunOrigin {
    /// The run folder.
    pub dir: PathBuf,
    /// The planner's name in its rows and tables (a label, or the planner's own name).
    pub label: String,
    /// The scenario.
    pub scenario: String,
    /// run.json's `commit`: the code that made the run, or that last adopted it.
    pub commit: String,
    /// run.json's `dirty` (None: unknown).
    pub dirty: Option<bool>,
    /// The commits the run was adopted from, oldest first (run.json's `adopted_by`).
    pub adopted_from: Vec<String>,
    /// sha256 of each weights file, by file name; None when run.json records none (older
    /// runs), so nothing can be said about them.
    pub weights: Option<BTreeMap<String, String>>,
    /// The distinct commits that computed the folder's trials ("unknown" for rows made
    /// before trials.csv had the column).
    pub trial_commits: BTreeSet<String>,
}

/// The first 12 characters of a commit or a hash: enough to tell them apart in a table.
fn short(s: &str) -> &str {
    s.get(..12).unwrap_or(s)
}

impl RunOrigin {
    /// Reads the provenance of the run in `dir`, whose rows are `label` on `scenario`.
    pub fn read(dir: &Path, label: &str, scenario: &str) -> Result<RunOrigin> {
        let path = dir.join("run.json");
        let text = std::fs::read_to_string(&path).with_context(|| format!("reading {} (a table states each run's provenance)", path.display()))?;
        // Read as JSON, not as today's manifest: run.json files of every version must read.
        let m: Value = serde_json::from_str(&text).with_context(|| format!("{} is not a run manifest", path.display()))?;
        let weights = m.get("weights").and_then(Value::as_object).map(|w| w.iter().map(|(k, v)| (k.clone(), v.as_str().unwrap_or_default().to_string())).collect());
        let adopted_from = m.get("adopted_by").and_then(Value::as_array).map(|a| a.iter().map(|e| e["from_commit"].as_str().unwrap_or(UNKNOWN).to_string()).collect()).unwrap_or_default();
        let trial_commits = read_trials(&dir.join("trials.csv"))?.into_iter().map(|r| r.commit.unwrap_or_else(|| UNKNOWN.to_string())).collect();
        Ok(RunOrigin {
            dir: dir.to_path_buf(),
            label: label.to_string(),
            scenario: scenario.to_string(),
            commit: m.get("commit").and_then(Value::as_str).unwrap_or(UNKNOWN).to_string(),
            dirty: m.get("dirty").and_then(Value::as_bool),
            adopted_from,
            weights,
            trial_commits,
        })
    }

    /// The run's commit, "(dirty)" when the build had uncommitted changes.
    pub fn commit_text(&self) -> String {
        format!("{}{}", short(&self.commit), if self.dirty == Some(true) { " (dirty)" } else { "" })
    }

    /// The distinct commits of the trials, short.
    pub fn trial_commits_text(&self) -> String {
        self.trial_commits.iter().map(|c| short(c)).collect::<Vec<_>>().join(", ")
    }

    /// The weights, `name sha256-prefix` each; "none" for a planner without weights.
    pub fn weights_text(&self) -> String {
        match &self.weights {
            None => "not recorded".to_string(),
            Some(w) if w.is_empty() => "none".to_string(),
            Some(w) => w.iter().map(|(k, v)| format!("{k} {}", short(v))).collect::<Vec<_>>().join(", "),
        }
    }

    /// One line for the report.
    pub fn summary(&self) -> String {
        let mut s = format!("run.json commit {}; trial commits: {}", self.commit_text(), self.trial_commits_text());
        if !self.adopted_from.is_empty() {
            let from: Vec<&str> = self.adopted_from.iter().map(|c| short(c)).collect();
            let _ = write!(s, "; adopted from {}", from.join(", "));
        }
        let _ = write!(s, "; weights: {}", self.weights_text());
        s
    }
}

/// How two weights maps differ: `file: A vs B` for every file whose hash differs or that
/// only one has.
fn weights_differences(a: &BTreeMap<String, String>, b: &BTreeMap<String, String>) -> String {
    let files: BTreeSet<&String> = a.keys().chain(b.keys()).collect();
    let shown = |m: &BTreeMap<String, String>, f: &String| m.get(f).map_or("none", |h| short(h)).to_string();
    files.into_iter().filter(|f| a.get(*f) != b.get(*f)).map(|f| format!("{f}: {} vs {}", shown(a, f), shown(b, f))).collect::<Vec<_>>().join(", ")
}

/// Checks that every label's runs loaded the same weights (runs that record none are not
/// compared: nothing is known of them). Refuses a mix, naming the label, two folders and
/// [`ALLOW_MIXED_WEIGHTS`]; with `allow_mixed`, returns one note per mixed run instead, for
/// the table's captions.
pub fn check_weights(runs: &[RunOrigin], allow_mixed: bool) -> Result<Vec<String>> {
    let mut first: BTreeMap<&str, &RunOrigin> = BTreeMap::new();
    let mut notes = Vec::new();
    for run in runs {
        let Some(weights) = &run.weights else { continue };
        let Some(seen) = first.get(run.label.as_str()) else {
            first.insert(&run.label, run);
            continue;
        };
        let theirs = seen.weights.as_ref().expect("only runs with weights are kept");
        if theirs == weights {
            continue;
        }
        let what = format!("label '{}': {} and {} record different weights in run.json ({})", run.label, seen.dir.display(), run.dir.display(), weights_differences(theirs, weights));
        if !allow_mixed {
            bail!("{what}; one table would show two networks as one method. Give one run another label (`run --label`), rerun it with the other's weights, or make the table with `clutterbench table {ALLOW_MIXED_WEIGHTS}` (or `report {ALLOW_MIXED_WEIGHTS}`), which notes the mix under the table");
        }
        notes.push(format!("mixed weights accepted ({ALLOW_MIXED_WEIGHTS}): {what}."));
    }
    Ok(notes)
}

/// The runs' provenance as a Markdown section (table-details.md).
pub fn markdown(runs: &[RunOrigin]) -> String {
    let mut s = String::from("\n## Provenance\n\nPer run: run.json's commit (the code that made the run, or that last adopted it), the commits that computed its trials (trials.csv's `commit`; `unknown`: rows made before the column), the commits it was adopted from (run.json's `adopted_by`) and the sha256 of the weights its planner loaded (run.json's `weights`), each cut to 12 characters.\n\n| scenario | planner | folder | run.json commit | trial commits | adopted from | weights |\n|---|---|---|---|---|---|---|\n");
    for r in runs {
        let from: Vec<&str> = r.adopted_from.iter().map(|c| short(c)).collect();
        let from = if from.is_empty() { "-".to_string() } else { from.join(", ") };
        let _ = writeln!(s, "| {} | {} | {} | {} | {} | {from} | {} |", r.scenario, r.label, r.dir.display(), r.commit_text(), r.trial_commits_text(), r.weights_text());
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::harness::running::records::{write_trials, TrialRecord};
    use serde_json::json;

    fn run_dir(tag: &str, manifest: Value, commits: &[Option<&str>]) -> (tempfile::TempDir, PathBuf) {
        let root = tempfile::tempdir().unwrap();
        let d = root.path().join(tag);
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join("run.json"), manifest.to_string()).unwrap();
        let rows: Vec<TrialRecord> = commits.iter().enumerate().map(|(i, c)| TrialRecord { commit: c.map(str::to_string), ..TrialRecord::new("block-dense", "g2n2", i as u64, i as u64) }).collect();
        write_trials(&d.join("trials.csv"), &rows).unwrap();
        (root, d)
    }

    #[test]
    fn a_label_with_two_weights_is_refused_unless_allowed_and_then_noted() {
        let (a_sha, b_sha) = ("a".repeat(64), "b".repeat(64));
        let (_a_scratch, a) = run_dir("a", json!({"commit": "1".repeat(40), "dirty": false, "weights": {"g2n2.safetensors": a_sha}}), &[Some(&"1".repeat(40)), None]);
        let (_b_scratch, b) = run_dir(
            "b",
            json!({"commit": "2".repeat(40), "weights": {"g2n2.safetensors": b_sha}, "adopted_by": [{"commit": "2".repeat(40), "from_commit": "1".repeat(40)}]}),
            &[Some(&"1".repeat(40))],
        );
        let (_c_scratch, c) = run_dir("c", json!({"commit": "3".repeat(40)}), &[]);
        let runs = [RunOrigin::read(&a, "g2n2", "block-dense").unwrap(), RunOrigin::read(&b, "g2n2", "block-normal").unwrap(), RunOrigin::read(&c, "g2n2", "novel-dense").unwrap()];
        assert_eq!(runs[0].trial_commits, BTreeSet::from(["1".repeat(40), "unknown".to_string()]), "rows without the column are unknown");
        assert_eq!((runs[1].adopted_from.clone(), runs[2].weights.clone()), (vec!["1".repeat(40)], None));
        let err = check_weights(&runs, false).unwrap_err().to_string();
        assert!(err.contains("label 'g2n2'") && err.contains(&a.display().to_string()) && err.contains(&b.display().to_string()), "{err}");
        assert!(err.contains("g2n2.safetensors: aaaaaaaaaaaa vs bbbbbbbbbbbb") && err.contains("--allow-mixed-weights"), "{err}");
        let notes = check_weights(&runs, true).unwrap();
        assert_eq!(notes.len(), 1, "the run without weights is not compared: {notes:?}");
        assert!(notes[0].starts_with("mixed weights accepted (--allow-mixed-weights): label 'g2n2'"), "{notes:?}");
        // The same weights under another label, or equal weights: nothing to say.
        let other = RunOrigin { label: "g2n2-new".into(), ..runs[1].clone() };
        assert!(check_weights(&[runs[0].clone(), other], false).unwrap().is_empty());
        assert!(check_weights(&[runs[0].clone(), runs[0].clone()], false).unwrap().is_empty());
        let md = markdown(&runs);
        assert!(md.contains("| block-normal | g2n2 | ") && md.contains("| 222222222222 | 111111111111 | 111111111111 | g2n2.safetensors bbbbbbbbbbbb |"), "{md}");
        assert!(runs[1].summary().contains("adopted from 111111111111") && runs[2].weights_text() == "not recorded");
        for d in [a, b, c] {
            let _ = std::fs::remove_dir_all(d);
        }
    }
}
