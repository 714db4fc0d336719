//! `clutterbench dataset-stats DIR`: what a dataset holds: arrangements, attempts and positives
//! per sampler and per density (object count), and, where the shortcut was verified, the
//! confusion matrix of shortcut labels against full-execution labels. Printed and written as
//! `DIR/stats.csv`.
use super::store::{read, ArrangementRecord, CandidateRecord};
use crate::report::stats::wilson_interval;
use anyhow::Result;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// Density bins by object count (inclusive ranges); a bin no arrangement falls in gets no row.
pub const DENSITY_BINS: [(usize, usize); 6] = [(1, 9), (10, 14), (15, 19), (20, 24), (25, 29), (30, 35)];

/// One row of stats.csv.
#[derive(Clone, Debug, PartialEq)]
pub struct StatsRow {
    /// `sampler`, `objects` or `all`.
    pub group: String,
    /// The sampler name or the object-count bin.
    pub value: String,
    /// Arrangements in the group.
    pub arrangements: usize,
    /// Attempts.
    pub candidates: usize,
    /// Successful attempts.
    pub positives: usize,
}

fn row(group: &str, value: &str, cands: &[&CandidateRecord]) -> StatsRow {
    let mut arrs: Vec<usize> = cands.iter().map(|c| c.arrangement).collect();
    arrs.sort_unstable();
    arrs.dedup();
    StatsRow { group: group.into(), value: value.into(), arrangements: arrs.len(), candidates: cands.len(), positives: cands.iter().filter(|c| c.label == 1).count() }
}

/// The statistics of some records.
pub fn compute(arrangements: &[ArrangementRecord], candidates: &[CandidateRecord]) -> Vec<StatsRow> {
    let n_objects: BTreeMap<usize, usize> = arrangements.iter().map(|a| (a.index, a.n_objects)).collect();
    let all: Vec<&CandidateRecord> = candidates.iter().collect();
    let mut rows = vec![StatsRow { arrangements: arrangements.len(), ..row("all", "all", &all) }];
    let mut samplers: Vec<&str> = candidates.iter().map(|c| c.sampler.as_str()).collect();
    samplers.sort_unstable();
    samplers.dedup();
    for s in samplers {
        rows.push(row("sampler", s, &candidates.iter().filter(|c| c.sampler == s).collect::<Vec<_>>()));
    }
    for (lo, hi) in DENSITY_BINS {
        let in_bin = |c: &&CandidateRecord| n_objects.get(&c.arrangement).is_some_and(|n| (lo..=hi).contains(n));
        let cands: Vec<&CandidateRecord> = candidates.iter().filter(in_bin).collect();
        let arrs = arrangements.iter().filter(|a| (lo..=hi).contains(&a.n_objects)).count();
        if arrs == 0 {
            continue;
        }
        rows.push(StatsRow { arrangements: arrs, ..row("objects", &format!("{lo}-{hi}"), &cands) });
    }
    let skipped = arrangements.iter().filter(|a| a.skipped.is_some()).count();
    rows.push(StatsRow { arrangements: skipped, ..row("skipped", "never at rest", &[]) });
    rows
}

/// Shortcut vs full-execution labels: [[both 0, shortcut 0 full 1], [shortcut 1 full 0, both 1]].
pub fn shortcut_confusion(candidates: &[CandidateRecord]) -> Option<[[usize; 2]; 2]> {
    let mut m = [[0usize; 2]; 2];
    let mut any = false;
    for c in candidates {
        if let Some(f) = c.label_full {
            m[c.label as usize][f as usize] += 1;
            any = true;
        }
    }
    any.then_some(m)
}

/// Prints the statistics of a dataset folder and writes `DIR/stats.csv`.
pub fn run(dir: &Path) -> Result<Vec<StatsRow>> {
    let (_, arrangements, candidates) = read(dir)?;
    let rows = compute(&arrangements, &candidates);
    let mut csv = String::from("group,value,arrangements,candidates,positives,positive_pct,ci95_low,ci95_high\n");
    println!("{:<8} {:<15} {:>12} {:>10} {:>9} {:>9}  95% Wilson", "group", "value", "arrangements", "candidates", "positives", "positive%");
    for r in &rows {
        let (lo, hi) = wilson_interval(r.positives as u64, r.candidates as u64, 0.95);
        let pct = 100.0 * r.positives as f64 / r.candidates.max(1) as f64;
        println!("{:<8} {:<15} {:>12} {:>10} {:>9} {:>9.1}  [{:.1}, {:.1}]", r.group, r.value, r.arrangements, r.candidates, r.positives, pct, 100.0 * lo, 100.0 * hi);
        let _ = writeln!(csv, "{},{},{},{},{},{:.2},{:.2},{:.2}", r.group, r.value, r.arrangements, r.candidates, r.positives, pct, 100.0 * lo, 100.0 * hi);
    }
    if let Some(m) = shortcut_confusion(&candidates) {
        let n = m[0][0] + m[0][1] + m[1][0] + m[1][1];
        let agree = 100.0 * (m[0][0] + m[1][1]) as f64 / n.max(1) as f64;
        println!("shortcut vs full execution on {n} attempts: agree {agree:.1}%  (shortcut 0/full 0: {}, 0/1: {}, 1/0: {}, 1/1: {})", m[0][0], m[0][1], m[1][0], m[1][1]);
        let _ = writeln!(csv, "shortcut,agreement_pct,,{n},,{agree:.2},,");
        let _ = writeln!(csv, "shortcut,s0_f0,,{},,,,", m[0][0]);
        let _ = writeln!(csv, "shortcut,s0_f1,,{},,,,", m[0][1]);
        let _ = writeln!(csv, "shortcut,s1_f0,,{},,,,", m[1][0]);
        let _ = writeln!(csv, "shortcut,s1_f1,,{},,,,", m[1][1]);
    }
    crate::report::write_atomic(&dir.join("stats.csv"), csv.as_bytes())?;
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::outcome::Outcome;

    fn arrangement(index: usize, n_objects: usize) -> ArrangementRecord {
        ArrangementRecord { n_objects, skipped: None, ..ArrangementRecord::skipped(index, 0, String::new()) }
    }

    fn attempt(arrangement: usize, label: u8) -> CandidateRecord {
        let outcome = if label == 1 { Outcome::Success } else { Outcome::Empty };
        CandidateRecord {
            arrangement,
            attempt: 0,
            sampler: "uniform".into(),
            instance: 0,
            x: 0.0,
            y: 0.0,
            z: 0.0,
            qw: 1.0,
            qx: 0.0,
            qy: 0.0,
            qz: 0.0,
            width: 0.08,
            outcome,
            label,
            held_instance: None,
            steps: 0,
            label_full: None,
        }
    }

    #[test]
    fn every_arrangement_falls_in_one_density_bin_and_empty_bins_get_no_row() {
        // 8 objects (the household collection's fewest) and 12: bins 1-9 and 10-14 only.
        let arrs = [arrangement(0, 8), arrangement(1, 12)];
        let cands = [attempt(0, 1), attempt(0, 0), attempt(1, 0)];
        let rows = compute(&arrs, &cands);
        let bins: Vec<(&str, usize, usize, usize)> = rows.iter().filter(|r| r.group == "objects").map(|r| (r.value.as_str(), r.arrangements, r.candidates, r.positives)).collect();
        assert_eq!(bins, vec![("1-9", 1, 2, 1), ("10-14", 1, 1, 0)]);
        let binned: usize = rows.iter().filter(|r| r.group == "objects").map(|r| r.candidates).sum();
        assert_eq!(binned, cands.len());
    }
}
