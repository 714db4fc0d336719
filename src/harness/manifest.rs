//! run.json: what made a run (the code's git commit, every configuration, the arguments, the
//! planner's weights) and the resumes forced past a difference. A rerun into a folder resumes
//! only when its manifest equals the folder's, or when `--force-resume` says so; a forced
//! resume is recorded with what differed, and one by other code (an adoption) also as such.
use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The git commit the binary was built from ("unknown" without git).
pub const GIT_COMMIT: &str = env!("CLUTTERBENCH_GIT_COMMIT");

/// Whether the code (src, tests, mjcf, objects, Cargo files...) had uncommitted changes at
/// build time; None without git.
pub fn git_dirty() -> Option<bool> {
    match env!("CLUTTERBENCH_GIT_DIRTY") {
        "true" => Some(true),
        "false" => Some(false),
        _ => None,
    }
}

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

/// Fields of the manifest that are history, not configuration: never compared.
const HISTORY: [&str; 3] = ["forced_resumes", "adopted_by", "merged_shards"];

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

/// The field-by-field differences between the folder's manifest and the command's, nested
/// objects compared key by key ("exec.t_close: folder has 0.5, command asks 0.8").
/// `forced_resumes`, `adopted_by` and `merged_shards` are history, not configuration, and are
/// skipped.
pub fn differences(folder: &Value, command: &Value) -> Vec<String> {
    differences_between(folder, command, ("folder has", "command asks"))
}

/// [`differences`] worded with other names for the two sides, e.g. ("shard 1/2 has",
/// "shard 2/2 has"): "seed: shard 1/2 has 1, shard 2/2 has 2".
pub fn differences_between(a: &Value, b: &Value, words: (&str, &str)) -> Vec<String> {
    let mut out = Vec::new();
    diff_into("", a, b, words, &mut out);
    out
}

fn diff_into(at: &str, a: &Value, b: &Value, words: (&str, &str), out: &mut Vec<String>) {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            let keys: std::collections::BTreeSet<&String> = x.keys().chain(y.keys()).collect();
            // Keys in the command's order first (the struct's field order), then the folder's extras.
            let mut ordered: Vec<&String> = y.keys().collect();
            ordered.extend(keys.into_iter().filter(|k| !y.contains_key(*k)));
            for k in ordered {
                if at.is_empty() && HISTORY.contains(&k.as_str()) {
                    continue;
                }
                let path = if at.is_empty() { k.clone() } else { format!("{at}.{k}") };
                match (x.get(k), y.get(k)) {
                    (Some(va), Some(vb)) => diff_into(&path, va, vb, words, out),
                    (va, vb) => out.push(format!("{path}: {} {}, {} {}", words.0, shown(va), words.1, shown(vb))),
                }
            }
        }
        _ if a != b => out.push(format!("{at}: {} {a}, {} {b}", words.0, words.1)),
        _ => {}
    }
}

fn shown(v: Option<&Value>) -> String {
    v.map_or_else(|| "nothing".to_string(), |v| v.to_string())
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

/// sha256 (lowercase hex) of each file, by file name. Two files with the same name are an
/// error: the name is the key, so a run folder resumes from any clone.
pub fn weights_sha256(paths: &[PathBuf]) -> Result<BTreeMap<String, String>> {
    let mut out = BTreeMap::new();
    for p in paths {
        let name = p.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_else(|| p.display().to_string());
        let bytes = std::fs::read(p).with_context(|| format!("reading weights file {}", p.display()))?;
        if out.insert(name.clone(), sha256_hex(&bytes)).is_some() {
            anyhow::bail!("two weights files are named '{name}'; rename one so run.json can tell them apart");
        }
    }
    Ok(out)
}

/// sha256 of every file the kinds are made from ([`crate::objects::source_files`]), keyed by
/// the path below the set folder's parent (`blocks/arch.urdf`, `novel/meshes/mug.obj`), so a
/// folder resumes from any clone.
pub fn object_files_sha256(kinds: &[crate::objects::ObjectKind]) -> Result<BTreeMap<String, String>> {
    let mut out = BTreeMap::new();
    // Kinds built in code (tests) have no files: their code is the commit's.
    for k in kinds.iter().filter(|k| !k.urdf_path.as_os_str().is_empty()) {
        let library = k.urdf_path.parent().and_then(Path::parent).unwrap_or(Path::new(""));
        for f in crate::objects::source_files(&k.urdf_path)? {
            let bytes = std::fs::read(&f).with_context(|| format!("reading object file {}", f.display()))?;
            let key = f.strip_prefix(library).unwrap_or(&f).to_string_lossy().replace('\\', "/");
            out.insert(key, sha256_hex(&bytes));
        }
    }
    Ok(out)
}

/// sha256 of `bytes`, lowercase hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes).iter().map(|b| format!("{b:02x}")).collect()
}

/// Now, UTC, as RFC 3339 with seconds ("2025-01-31T12:00:00Z").
pub fn utc_now() -> String {
    let secs = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_secs()).unwrap_or(0);
    utc_from_unix(secs)
}

/// Seconds since 1970 as RFC 3339 UTC (Hinnant's days-to-civil; no calendar crate needed).
fn utc_from_unix(secs: u64) -> String {
    let (days, rem) = ((secs / 86_400) as i64, secs % 86_400);
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + (m <= 2) as i64;
    format!("{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z", rem / 3600, rem / 60 % 60, rem % 60)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn differences_name_nested_fields() {
        let a = json!({"seed": 1, "exec": {"t_close": 0.5, "t_lift": 1.0}, "forced_resumes": [1], "width": 640});
        let b = json!({"seed": 1, "exec": {"t_close": 0.8, "t_lift": 1.0, "t_new": 2.0}, "forced_resumes": []});
        assert_eq!(
            differences(&a, &b),
            vec![
                "exec.t_close: folder has 0.5, command asks 0.8".to_string(),
                "exec.t_new: folder has nothing, command asks 2.0".to_string(),
                "width: folder has 640, command asks nothing".to_string(),
            ]
        );
        assert!(differences(&a, &a).is_empty());
    }

    #[test]
    fn sha256_and_utc_match_known_values() {
        let dir = std::env::temp_dir().join(format!("cb_manifest_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("w.safetensors");
        std::fs::write(&f, b"abc").unwrap();
        let w = weights_sha256(&[f.clone()]).unwrap();
        assert_eq!(w["w.safetensors"], "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
        assert!(weights_sha256(&[f.clone(), f]).unwrap_err().to_string().contains("w.safetensors"));
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(utc_from_unix(0), "1970-01-01T00:00:00Z");
        assert_eq!(utc_from_unix(951_782_400 + 3661), "2000-02-29T01:01:01Z");
        assert_eq!(utc_from_unix(1_735_689_599), "2024-12-31T23:59:59Z");
    }
}
