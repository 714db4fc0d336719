//! The dataset folder. Small enough to commit; what is cheap to recompute is not stored.
//! - `manifest.json`: the collection settings and the world settings that decide the labels
//!   (camera, settling, execution), the code's version; a resume with other settings is refused.
//! - `arrangements.jsonl`: one line per finished arrangement: index, seed, object count,
//!   target kind and instances, settling statistics, a 64-bit hash of the rendered depth and
//!   mask (rebuilt observations must match it bit for bit), and the settled qpos (f64 bits as
//!   hex), so grids can be rebuilt without settling again.
//! - `candidates.csv`: one row per attempt: arrangement, attempt index, sampler, instance, TCP
//!   pose (full precision), width, outcome, label, held instance, steps (and the full-execution
//!   label when the shortcut is verified).
//!
//! Resume: candidates of an arrangement are appended and flushed before its arrangement line,
//! which marks it finished; on reopening, candidate rows of unfinished arrangements are
//! dropped, so a killed run loses at most the arrangements in flight.
use super::arrangement::{CollectConfig, World};
pub use super::records::{decode_f64s, encode_f64s, ArrangementRecord, CandidateRecord};
use crate::outcome::Outcome;
use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::io::Write;
use std::path::{Path, PathBuf};

/// What the manifest records.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct DatasetManifest {
    /// Collection settings.
    pub collect: CollectConfig,
    /// World settings (camera, settling, execution), as JSON.
    pub world: serde_json::Value,
    /// Crate version.
    pub version: String,
    /// Git commits of the code that collected into the folder, with "+dirty" where it had
    /// uncommitted changes: provenance, not compared on resume (a later commit that leaves
    /// the execution alone may extend a collection; the world settings above are compared).
    /// Each arrangement records its own.
    pub commits: Vec<String>,
    /// sha256 of every file the training blocks are made from (URDFs, meshes), by path within
    /// the library: an edited block refuses a resume.
    #[serde(default)]
    pub object_files: std::collections::BTreeMap<String, String>,
}

/// A dataset folder opened for appending.
pub struct Dataset {
    dir: PathBuf,
    /// Finished arrangements.
    pub arrangements: Vec<ArrangementRecord>,
    /// Their candidates.
    pub candidates: Vec<CandidateRecord>,
    cand_writer: csv::Writer<std::fs::File>,
    arr_file: std::fs::File,
    /// This code's commit, recorded on every arrangement appended.
    code: String,
    /// The manifest as written; this code's commit joins its `commits` with the first
    /// arrangement it appends (a resume that collects nothing adds no commit).
    manifest: DatasetManifest,
}

/// Reads a file of lines, dropping a last line cut short by a crash (no final newline).
fn complete_lines(path: &Path) -> Result<String> {
    if !path.exists() {
        return Ok(String::new());
    }
    let mut text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    if !text.is_empty() && !text.ends_with('\n') {
        text.truncate(text.rfind('\n').map(|i| i + 1).unwrap_or(0));
        std::fs::write(path, &text).with_context(|| format!("dropping the unfinished last line of {}", path.display()))?;
    }
    Ok(text)
}

/// Reads a dataset folder (read only).
pub fn read(dir: &Path) -> Result<(DatasetManifest, Vec<ArrangementRecord>, Vec<CandidateRecord>)> {
    let mpath = dir.join("manifest.json");
    let text = std::fs::read_to_string(&mpath).with_context(|| format!("{} is not a dataset folder (no manifest.json)", dir.display()))?;
    let manifest: DatasetManifest = serde_json::from_str(&text).with_context(|| format!("{} is not a clutterbench dataset manifest", mpath.display()))?;
    let apath = dir.join("arrangements.jsonl");
    let mut arrangements = Vec::new();
    let mut seen = BTreeSet::new();
    if apath.exists() {
        for (k, line) in std::fs::read_to_string(&apath)?.lines().enumerate() {
            let a: ArrangementRecord = serde_json::from_str(line).with_context(|| format!("{}: line {} is not an arrangement record", apath.display(), k + 1))?;
            if !seen.insert(a.index) {
                bail!("{}: arrangement {} appears twice (line {}); the file is corrupt", apath.display(), a.index, k + 1);
            }
            arrangements.push(a);
        }
    }
    let cpath = dir.join("candidates.csv");
    let mut candidates = Vec::new();
    if cpath.exists() {
        let mut rdr = csv::Reader::from_path(&cpath)?;
        for (k, row) in rdr.deserialize::<CandidateRecord>().enumerate() {
            let c = row.with_context(|| format!("{}: line {} is not a candidate row", cpath.display(), k + 2))?;
            if c.label != (c.outcome == Outcome::Success) as u8 {
                bail!("{}: line {}: label {} disagrees with outcome {}", cpath.display(), k + 2, c.label, c.outcome);
            }
            if seen.contains(&c.arrangement) {
                candidates.push(c);
            }
        }
    }
    Ok((manifest, arrangements, candidates))
}

impl Dataset {
    /// Opens (or creates) a dataset folder for the collection `collect` in `world`. A folder
    /// made with other settings is refused, naming the differing field.
    pub fn open(dir: &Path, collect: &CollectConfig, world: &World, blocks: &[crate::objects::ObjectKind]) -> Result<Dataset> {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        use crate::provenance::git_dirty;
        use crate::provenance::GIT_COMMIT;
        let this_code = format!("{GIT_COMMIT}{}", if git_dirty() == Some(false) { "" } else { "+dirty" });
        let mut want = DatasetManifest {
            collect: collect.clone(),
            world: serde_json::to_value(world)?,
            version: env!("CARGO_PKG_VERSION").to_string(),
            commits: Vec::new(),
            object_files: crate::provenance::object_files_sha256(blocks)?,
        };
        let mpath = dir.join("manifest.json");
        if mpath.exists() {
            let have: DatasetManifest = serde_json::from_str(&std::fs::read_to_string(&mpath)?).with_context(|| format!("{} is not a clutterbench dataset manifest", mpath.display()))?;
            // The arrangement count may grow: it only says how many to collect.
            let mut same = have.clone();
            same.collect.arrangements = want.collect.arrangements;
            same.commits = want.commits.clone();
            if same != want {
                let diffs = crate::provenance::differences(&serde_json::to_value(&have)?, &serde_json::to_value(&want)?);
                bail!("{} holds a dataset collected with other settings ({}); use the same flags to resume, or another --out", dir.display(), diffs.join("; "));
            }
            want.commits = have.commits;
        }
        crate::report::write_atomic(&mpath, (serde_json::to_string_pretty(&want)? + "\n").as_bytes())?;
        // Drop unfinished tails, then candidates of arrangements that never finished.
        let apath = dir.join("arrangements.jsonl");
        complete_lines(&apath)?;
        let cpath = dir.join("candidates.csv");
        let ctext = complete_lines(&cpath)?;
        let (_, arrangements, candidates) = read(dir)?;
        let kept_rows = candidates.len();
        let all_rows = ctext.lines().count().saturating_sub(1);
        if kept_rows != all_rows {
            let mut w = csv::Writer::from_writer(Vec::new());
            for c in &candidates {
                w.serialize(c)?;
            }
            let bytes = w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?;
            crate::report::write_atomic(&cpath, &bytes)?;
        }
        let fresh = std::fs::metadata(&cpath).map(|m| m.len() == 0).unwrap_or(true);
        let file = std::fs::OpenOptions::new().create(true).append(true).open(&cpath).with_context(|| format!("opening {}", cpath.display()))?;
        let cand_writer = csv::WriterBuilder::new().has_headers(fresh).from_writer(file);
        let arr_file = std::fs::OpenOptions::new().create(true).append(true).open(&apath).with_context(|| format!("opening {}", apath.display()))?;
        Ok(Dataset { dir: dir.to_path_buf(), arrangements, candidates, cand_writer, arr_file, code: this_code, manifest: want })
    }

    /// The folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Indices of finished arrangements.
    pub fn finished(&self) -> BTreeSet<usize> {
        self.arrangements.iter().map(|a| a.index).collect()
    }

    /// Appends one finished arrangement: its candidates first, then its line.
    pub fn append(&mut self, mut arrangement: ArrangementRecord, candidates: Vec<CandidateRecord>) -> Result<()> {
        arrangement.commit.get_or_insert_with(|| self.code.clone());
        if !self.manifest.commits.contains(&self.code) {
            self.manifest.commits.push(self.code.clone());
            crate::report::write_atomic(&self.dir.join("manifest.json"), (serde_json::to_string_pretty(&self.manifest)? + "\n").as_bytes())?;
        }
        for c in &candidates {
            self.cand_writer.serialize(c)?;
        }
        self.cand_writer.flush()?;
        self.cand_writer.get_ref().sync_data()?;
        writeln!(self.arr_file, "{}", serde_json::to_string(&arrangement)?)?;
        self.arr_file.sync_data()?;
        self.arrangements.push(arrangement);
        self.candidates.extend(candidates);
        Ok(())
    }

    /// Rewrites both files sorted by arrangement (and attempt), so a finished dataset does
    /// not depend on the order in which workers finished.
    pub fn finalize(&mut self) -> Result<()> {
        self.arrangements.sort_by_key(|a| a.index);
        self.candidates.sort_by_key(|c| (c.arrangement, c.attempt));
        let mut lines = String::new();
        for a in &self.arrangements {
            lines.push_str(&serde_json::to_string(a)?);
            lines.push('\n');
        }
        crate::report::write_atomic(&self.dir.join("arrangements.jsonl"), lines.as_bytes())?;
        let mut w = csv::Writer::from_writer(Vec::new());
        for c in &self.candidates {
            w.serialize(c)?;
        }
        crate::report::write_atomic(&self.dir.join("candidates.csv"), &w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn f64_bits_round_trip() {
        let v = [0.0, -0.0, 1.5, f64::MIN_POSITIVE, 0.1 + 0.2, -123.456e-7];
        let back = super::decode_f64s(&super::encode_f64s(&v)).unwrap();
        assert_eq!(v.map(f64::to_bits).to_vec(), back.iter().map(|x| x.to_bits()).collect::<Vec<_>>());
        assert!(super::decode_f64s("abc").is_err());
    }
}
