//! Named seed splits. Trial seeds come from a split: `dev` for debugging, tests, diagnosis and
//! any tuning (the default of `run`), and `test` for published suites only. Nothing is ever
//! tuned on `test`.
//!
//! `dev` keeps the derivation every run used before splits existed, so a run folder made then
//! reads as a dev run, and `dev` with seed 1 is the trial set of the tables published before
//! (scenes that debugging had looked at). `test` derives its seeds through a label of its own,
//! so its scenes are new: no earlier run, test or diagnosis has seen them.
use crate::rng;
use crate::sim::scenario::Scenario;
use serde::{Deserialize, Serialize};
use std::fmt;

/// Which seed split a run draws its trials from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Split {
    /// Debugging, tests, tuning.
    #[default]
    Dev,
    /// Published suites only.
    Test,
}

impl Split {
    /// Both splits.
    pub const ALL: [Split; 2] = [Split::Dev, Split::Test];

    /// The name in run.json, suite files and `--split`.
    pub fn name(self) -> &'static str {
        match self {
            Split::Dev => "dev",
            Split::Test => "test",
        }
    }

    /// Parses a name.
    pub fn parse(s: &str) -> Option<Split> {
        Split::ALL.into_iter().find(|x| x.name() == s)
    }
}

impl fmt::Display for Split {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Split {
    type Err = String;
    fn from_str(s: &str) -> Result<Split, String> {
        Split::parse(s).ok_or_else(|| format!("unknown split '{s}' (dev or test)"))
    }
}

/// Where a run's trial seeds come from: a split and a base seed S0 within it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TrialSeeds {
    /// The split.
    pub split: Split,
    /// Base seed S0.
    pub seed: u64,
}

impl Default for TrialSeeds {
    /// The dev split from S0 = 1.
    fn default() -> Self {
        TrialSeeds { split: Split::Dev, seed: 1 }
    }
}

impl TrialSeeds {
    /// Trial `index`'s seed: a function of (split, S0, scenario, index) alone, so every planner
    /// meets the same scenes and targets, whatever the number of jobs or the order of
    /// completion.
    pub fn trial(&self, scenario: Scenario, index: u64) -> u64 {
        let base = match self.split {
            Split::Dev => self.seed,
            Split::Test => rng::derive(self.seed, "split:test"),
        };
        rng::derive_index(rng::derive(base, scenario.name()), index)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn dev_keeps_the_seeds_of_runs_made_before_splits() {
        // Trial 0 of block-normal with seed 1, as recorded in every published trials.csv
        // made before splits existed (results/paper-sim/runs/gsp/block-normal).
        assert_eq!(TrialSeeds { split: Split::Dev, seed: 1 }.trial(Scenario::BlockNormal, 0), 6269623863534422771);
    }

    #[test]
    fn test_seeds_share_nothing_with_dev_seeds() {
        for scenario in Scenario::ALL {
            let dev: HashSet<u64> = (0..5).flat_map(|s| (0..2000).map(move |i| TrialSeeds { split: Split::Dev, seed: s }.trial(scenario, i))).collect();
            let test: HashSet<u64> = (0..5).flat_map(|s| (0..2000).map(move |i| TrialSeeds { split: Split::Test, seed: s }.trial(scenario, i))).collect();
            assert_eq!(dev.len(), 10_000);
            assert_eq!(test.len(), 10_000);
            assert!(dev.is_disjoint(&test), "{scenario:?}");
        }
    }

    #[test]
    fn names_parse_back() {
        for s in Split::ALL {
            assert_eq!(s.name().parse::<Split>(), Ok(s));
        }
        assert!("train".parse::<Split>().unwrap_err().contains("dev or test"));
    }
}
