//! Which trials a run covers: 0..n, or one shard's slice of them. Trial i belongs to shard
//! (i mod N) + 1, so every shard gets an equal share of every (planner, scenario) pair and
//! the slices of one suite are disjoint and cover it.
use crate::shard::Shard;

/// Trials per (planner, scenario) cell in the paper's tables, and `run`'s default.
pub const PAPER_TRIALS: u64 = 101;

/// Trials `0..count` that belong to `shard`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TrialSet {
    /// Trials 0..count before slicing.
    pub count: u64,
    /// The slice (the whole run: [`Shard::ALL`]).
    pub shard: Shard,
}

impl TrialSet {
    /// Every trial of `0..count`.
    pub fn all(count: u64) -> TrialSet {
        TrialSet { count, shard: Shard::ALL }
    }

    /// Whether trial `i` is in the set.
    pub fn contains(&self, i: u64) -> bool {
        i < self.count && i % self.shard.count as u64 == self.shard.index as u64
    }

    /// The trials, ascending.
    pub fn iter(&self) -> impl Iterator<Item = u64> + '_ {
        (0..self.count).filter(|&i| self.contains(i))
    }

    /// How many trials the set holds.
    pub fn len(&self) -> u64 {
        self.iter().count() as u64
    }

    /// Whether the set holds no trial.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Whether this is a slice of a sharded run rather than the whole run.
    pub fn is_shard(&self) -> bool {
        self.shard.count > 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_trials_and_balance() {
        let sets: Vec<TrialSet> = (1..=3).map(|k| TrialSet { count: 10, shard: Shard::parse_one_based(&format!("{k}/3")).unwrap() }).collect();
        let mut all: Vec<u64> = sets.iter().flat_map(|s| s.iter().collect::<Vec<_>>()).collect();
        all.sort();
        assert_eq!(all, (0..10).collect::<Vec<_>>());
        assert_eq!(sets.iter().map(TrialSet::len).collect::<Vec<_>>(), [4, 3, 3]);
        assert_eq!(sets[1].iter().collect::<Vec<_>>(), [1, 4, 7]);
        assert!(!sets[0].contains(10) && TrialSet::all(10).contains(9) && !TrialSet::all(10).is_shard());
    }
}
