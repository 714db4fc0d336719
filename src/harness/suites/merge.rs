//! Joins the shard folders of one suite (`suite --shard K/N`) into exactly the folder one
//! unsharded run of it writes: per pair, trials.csv with every trial sorted by index and
//! errors.log likewise, summary.csv recomputed by the runner's own summary, run.json equal to
//! the whole run's but for `merged_shards`; then suite.toml, suite.json and the tables.
//!
//! Refused, naming what differs: shards of different suite files (hash), shard counts, code
//! commits, weights or settings (run.json), a shard given twice or missing, a trial in the
//! wrong shard or in none (an unfinished shard).
use super::suite::Suite;
use super::suite_run::{run_dir, write_suite_outputs, SuiteRecord};
use crate::harness::running::manifest::{self, Manifest, MergedShard};
use crate::harness::running::records::{read_errors, read_trials, summarize, write_errors, write_summary, write_trials, TrialRecord};
use crate::harness::running::trial_set::TrialSet;
use crate::report::table::SummaryRow;
use crate::shard::Shard;
use anyhow::{bail, Context, Result};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

// MERGING is written into `--out` before anything else and removed when the merge is
// whole: a folder holding it is an unfinished merge (killed part-way), which the same merge
// may finish; `results` refuses to read it.
use crate::harness::results::MERGING;

/// What a folder holds, for a message (a few names, sorted; a run's lock file left out);
/// None when it is empty or missing.
fn holdings(dir: &Path) -> Option<String> {
    let names = crate::folder_lock::contents_besides_lock(dir);
    match names.len() {
        0 => None,
        n if n <= 4 => Some(names.join(", ")),
        n => Some(format!("{}, ... ({n} entries)", names[..4].join(", "))),
    }
}

/// One pair's joined run, ready to be written.
struct MergedPair {
    dir: PathBuf,
    rows: Vec<TrialRecord>,
    errors: Vec<(u64, String)>,
    summary: SummaryRow,
    manifest: Manifest,
}

/// One shard folder, checked against the others.
struct ShardDir {
    dir: PathBuf,
    shard: Shard,
}

/// The suite's shards in order 1..N, after checking they are one suite's, each once, all there.
fn check_shards(dirs: &[PathBuf]) -> Result<(Vec<ShardDir>, SuiteRecord)> {
    let Some(first) = dirs.first() else { bail!("merge: name the shard folders to join") };
    let first_record = SuiteRecord::read(first)?;
    let mut shards: Vec<ShardDir> = Vec::new();
    for dir in dirs {
        let record = SuiteRecord::read(dir)?;
        if record.suite_sha256 != first_record.suite_sha256 {
            bail!(
                "{} and {} are shards of different suites: suite.toml sha256 {} (from {}) vs {} (from {})",
                first.display(),
                dir.display(),
                first_record.suite_sha256,
                first_record.source,
                record.suite_sha256,
                record.source
            );
        }
        let Some(text) = &record.shard else { bail!("{} is not a shard: its suite.json records no --shard", dir.display()) };
        let shard = Shard::parse_one_based(text).with_context(|| format!("{}/suite.json", dir.display()))?;
        if let Some(other) = shards.first().filter(|o| o.shard.count != shard.count) {
            bail!("{} is shard {} but {} is shard {}: they split the suite differently", dir.display(), shard.one_based(), other.dir.display(), other.shard.one_based());
        }
        if let Some(twice) = shards.iter().find(|o| o.shard == shard) {
            bail!("shard {} is given twice: {} and {}", shard.one_based(), twice.dir.display(), dir.display());
        }
        shards.push(ShardDir { dir: dir.clone(), shard });
    }
    let n = shards[0].shard.count;
    let missing: Vec<String> = (0..n).filter(|k| !shards.iter().any(|s| s.shard.index == *k)).map(|k| format!("{}/{n}", k + 1)).collect();
    if !missing.is_empty() {
        bail!("shard{} {} of the suite {} missing; name every shard folder", if missing.len() > 1 { "s" } else { "" }, missing.join(", "), if missing.len() > 1 { "are" } else { "is" });
    }
    shards.sort_by_key(|s| s.shard.index);
    Ok((shards, first_record))
}

/// A manifest as configuration only: without the shard and the history, for comparing shards.
fn configuration(m: &Manifest) -> Result<serde_json::Value> {
    let whole = Manifest { shard: None, forced_resumes: Vec::new(), adopted_by: Vec::new(), merged_shards: Vec::new(), ..m.clone() };
    Ok(serde_json::from_str(&serde_json::to_string(&whole)?)?)
}

/// Joins `shards` into `out`; returns every pair's summary in suite order.
pub fn merge(shards: &[PathBuf], out: &Path) -> Result<Vec<SummaryRow>> {
    let (shards, record) = check_shards(shards)?;
    for s in &shards {
        if std::path::absolute(&s.dir)? == std::path::absolute(out)? {
            bail!("--out {} is one of the shards; merge into a new folder", out.display());
        }
    }
    let suite_file = shards[0].dir.join("suite.toml");
    let suite = Suite::load(&suite_file)?;
    if suite.sha256 != record.suite_sha256 {
        bail!("{} does not match the hash in its suite.json (edited after the run?)", suite_file.display());
    }
    // A merge killed part-way left its marker (suite.json is written last): the same merge
    // may finish it, as it may rewrite an earlier finished merge of the same suite.
    let marker = out.join(MERGING);
    let unfinished = std::fs::read_to_string(&marker).ok();
    if out.join("suite.json").exists() && unfinished.is_none() {
        let have = SuiteRecord::read(out)?;
        if have.suite_sha256 != record.suite_sha256 {
            bail!("{} already holds another suite (sha256 {}); merge into a new --out", out.display(), have.suite_sha256);
        }
    } else if let Some(sha) = unfinished {
        if sha.trim() != record.suite_sha256 {
            bail!("{} holds an unfinished merge of another suite (sha256 {}); merge into a new --out", out.display(), sha.trim());
        }
    } else if let Some(found) = holdings(out) {
        // Only an earlier merge of the same suite may be merged into again (it is rewritten
        // from the same shards); anything else would be overwritten.
        bail!("--out {} is not empty (it holds {found} and is not a merge of this suite); merge into a new or empty folder", out.display());
    }
    let n = shards[0].shard.count;
    let all = TrialSet::all(suite.trials);
    let mut summaries = Vec::new();
    let mut pairs = Vec::new();
    for p in &suite.planners {
        for &scenario in &suite.scenarios {
            let pair = format!("{} on {}", p.label, scenario);
            let mut whole: Option<Manifest> = None;
            let mut merged = Vec::new();
            let mut forced = Vec::new();
            let mut adopted = Vec::new();
            let mut rows: BTreeMap<u64, TrialRecord> = BTreeMap::new();
            let mut errors = Vec::new();
            for s in &shards {
                let dir = run_dir(&s.dir, &p.label, scenario);
                let at = format!("shard {} ({})", s.shard.one_based(), s.dir.display());
                let path = dir.join("run.json");
                if !path.exists() {
                    bail!("{pair}: {at} has no run of it ({} missing); finish the shard with its suite command", path.display());
                }
                let m = manifest::read(&path)?;
                if m.shard.as_deref() != Some(s.shard.one_based().as_str()) {
                    bail!("{pair}: {} records shard {:?}, but its suite folder is shard {}", path.display(), m.shard, s.shard.one_based());
                }
                if let Some(w) = &whole {
                    let first = format!("shard 1/{n} ({}) has", shards[0].dir.display());
                    let diffs = crate::provenance::differences_between(&configuration(w)?, &configuration(&m)?, (&first, &format!("{at} has")));
                    if !diffs.is_empty() {
                        bail!("{pair}: the shards were run with different code, weights or settings: {}", diffs.join("; "));
                    }
                }
                let shard_rows = read_trials(&dir.join("trials.csv"))?;
                for r in &shard_rows {
                    if r.trial >= suite.trials {
                        bail!("{pair}: {at} holds trial {}, beyond the suite's trials 0..{}", r.trial, suite.trials);
                    }
                    if !(TrialSet { count: suite.trials, shard: s.shard }).contains(r.trial) {
                        bail!("{pair}: trial {} is in {at} but belongs to shard {}/{n} (of trials 0..{}): the shards overlap", r.trial, r.trial % n as u64 + 1, suite.trials);
                    }
                }
                merged.push(MergedShard { shard: s.shard.one_based(), folder: s.dir.display().to_string(), trials: shard_rows.len() });
                rows.extend(shard_rows.into_iter().map(|r| (r.trial, r)));
                errors.extend(read_errors(&dir.join("errors.log"))?);
                forced.extend(m.forced_resumes.iter().cloned());
                adopted.extend(m.adopted_by.iter().cloned());
                whole.get_or_insert(m);
            }
            let missing: Vec<u64> = all.iter().filter(|i| !rows.contains_key(i)).collect();
            if !missing.is_empty() {
                let shown: Vec<String> = missing.iter().take(10).map(|i| format!("{i} (shard {}/{n})", i % n as u64 + 1)).collect();
                bail!("{pair}: {} of {} trials are in no shard: {}{}; finish those shards first", missing.len(), suite.trials, shown.join(", "), if missing.len() > 10 { ", ..." } else { "" });
            }
            let rows: Vec<TrialRecord> = rows.into_values().collect();
            errors.sort_by_key(|e| e.0);
            let summary = summarize(scenario.name(), &p.label, &rows, &all);
            let whole = whole.expect("at least one shard");
            let manifest = Manifest { shard: None, forced_resumes: forced, adopted_by: adopted, merged_shards: merged, ..whole };
            pairs.push(MergedPair { dir: run_dir(out, &p.label, scenario), rows, errors, summary, manifest });
        }
    }
    // Every pair was read and checked before the first byte is written: a refused merge
    // leaves --out as it was.
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    crate::report::write_atomic(&marker, format!("{}\n", record.suite_sha256).as_bytes())?;
    for pair in pairs {
        std::fs::create_dir_all(&pair.dir).with_context(|| format!("creating {}", pair.dir.display()))?;
        write_trials(&pair.dir.join("trials.csv"), &pair.rows)?;
        if !pair.errors.is_empty() {
            write_errors(&pair.dir.join("errors.log"), &pair.errors)?;
        }
        write_summary(&pair.dir.join("summary.csv"), &pair.summary)?;
        manifest::write(&pair.dir.join("run.json"), &pair.manifest)?;
        summaries.push(pair.summary);
    }
    let merged_from = shards.iter().map(|s| s.dir.display().to_string()).collect();
    SuiteRecord { shard: None, merged_from, ..record }.write(out, &suite.text)?;
    write_suite_outputs(out, &suite, 1)?;
    std::fs::remove_file(&marker).with_context(|| format!("removing {}", marker.display()))?;
    Ok(summaries)
}
