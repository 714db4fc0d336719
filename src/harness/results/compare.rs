//! Paired comparison of two runs: trials are matched by seed (every planner meets the same
//! scenes), and the exact McNemar test says whether their success rates differ.
use crate::harness::running::records::{read_trials, TrialRecord};
use crate::report::stats::{holm, mcnemar_exact, paired_counts};
use anyhow::{bail, Context, Result};
use std::collections::BTreeMap;
use std::path::Path;

/// The outcome of a paired comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Planner of run A.
    pub planner_a: String,
    /// Planner of run B.
    pub planner_b: String,
    /// Trials present in both runs (same seed).
    pub paired: u64,
    /// Both succeeded.
    pub both: u64,
    /// Only A succeeded.
    pub only_a: u64,
    /// Only B succeeded.
    pub only_b: u64,
    /// Neither succeeded.
    pub neither: u64,
    /// Two-sided exact McNemar p-value.
    pub p_value: f64,
    /// The scenario.
    pub scenario: String,
}

/// Pairs two sets of trial rows by seed; errors when they share no scenario or no seed.
pub fn compare_rows(a: &[TrialRecord], b: &[TrialRecord]) -> Result<Comparison> {
    let (Some(fa), Some(fb)) = (a.first(), b.first()) else { bail!("a run to compare has no finished trials") };
    if fa.scenario != fb.scenario {
        bail!("the runs are on different scenarios ({} vs {}): trials cannot be paired", fa.scenario, fb.scenario);
    }
    let by_seed: BTreeMap<u64, bool> = b.iter().map(|r| (r.seed, r.success == 1)).collect();
    let (mut xa, mut xb) = (Vec::new(), Vec::new());
    for r in a {
        if let Some(&s) = by_seed.get(&r.seed) {
            xa.push(r.success == 1);
            xb.push(s);
        }
    }
    if xa.is_empty() {
        bail!("the runs share no trial seed (were they run with the same --seed?)");
    }
    let (both, only_a, only_b, neither) = paired_counts(&xa, &xb)?;
    Ok(Comparison {
        planner_a: fa.planner.clone(),
        planner_b: fb.planner.clone(),
        paired: xa.len() as u64,
        both,
        only_a,
        only_b,
        neither,
        p_value: mcnemar_exact(only_a, only_b),
        scenario: fa.scenario.clone(),
    })
}

/// Compares the trials.csv of two run folders.
pub fn compare_dirs(a: &Path, b: &Path) -> Result<Comparison> {
    for d in [a, b] {
        if !d.join("trials.csv").is_file() {
            bail!("{} has no trials.csv (is it a `clutterbench run --out` folder?)", d.display());
        }
    }
    compare_rows(&read_trials(&a.join("trials.csv"))?, &read_trials(&b.join("trials.csv"))?)
}

/// The paired comparisons of two planners' folders: two run folders give one; two folders of
/// run folders (a planner's `runs/LABEL/`, one subfolder per scenario) give one per scenario
/// present in both, in the paper's scenario order, each with its p adjusted by Holm's
/// correction across them.
pub fn compare_planner_dirs(a: &Path, b: &Path) -> Result<Vec<(Comparison, f64)>> {
    let is_run = |d: &Path| d.join("trials.csv").is_file();
    let comparisons = if is_run(a) || is_run(b) {
        vec![compare_dirs(a, b)?]
    } else {
        let mut out = Vec::new();
        for s in crate::sim::scenario::Scenario::EVERY {
            let (da, db) = (a.join(s.name()), b.join(s.name()));
            if is_run(&da) && is_run(&db) {
                out.push(compare_dirs(&da, &db).with_context(|| format!("comparing {} with {}", da.display(), db.display()))?);
            }
        }
        if out.is_empty() {
            bail!("{} and {} are not run folders (no trials.csv) and hold no scenario folders in common (block-normal/, ...)", a.display(), b.display());
        }
        out
    };
    let adjusted = holm(&comparisons.iter().map(|c| c.p_value).collect::<Vec<_>>());
    Ok(comparisons.into_iter().zip(adjusted).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(planner: &str, outcomes: &[u8]) -> Vec<TrialRecord> {
        outcomes
            .iter()
            .enumerate()
            .map(|(i, &s)| {
                let mut r = TrialRecord::new("block-dense", planner, i as u64, 100 + i as u64);
                r.success = s;
                r
            })
            .collect()
    }

    #[test]
    fn pairs_by_seed_and_tests_the_discordant_trials() {
        // A wins 8 discordant trials, B wins 2: exact McNemar p = 0.109375 (2 * P(Bin(10, .5) <= 2)).
        let a = rows("a", &[1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 1, 0]);
        let mut b = rows("b", &[0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 0]);
        b.reverse(); // order does not matter, seeds do
        let c = compare_rows(&a, &b).unwrap();
        assert_eq!((c.paired, c.both, c.only_a, c.only_b, c.neither), (12, 1, 8, 2, 1));
        assert!((c.p_value - 0.109375).abs() < 1e-12);
    }

    #[test]
    fn unpairable_runs_are_errors() {
        let a = rows("a", &[1, 0]);
        let mut other = rows("b", &[1, 0]);
        for r in &mut other {
            r.scenario = "novel-dense".into();
        }
        assert!(compare_rows(&a, &other).unwrap_err().to_string().contains("different scenarios"));
        let mut shifted = rows("b", &[1, 0]);
        for r in &mut shifted {
            r.seed += 1000;
        }
        assert!(compare_rows(&a, &shifted).unwrap_err().to_string().contains("share no trial seed"));
    }
}
