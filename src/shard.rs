//! The K-th of N disjoint slices of a numbered set (trials, arrangements): how Slurm array
//! jobs split a run or a collection, each into its own folder, merged afterwards.
use anyhow::{bail, Result};
use serde::{Deserialize, Serialize};

/// The K-th of N disjoint slices of the arrangements (index % N == K).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// Slice index, 0-based.
    pub index: usize,
    /// Number of slices.
    pub count: usize,
}

impl Shard {
    /// The whole collection.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// Parses `K/N` with K counted from 1, as a cluster job array numbers its tasks (`suite
    /// --shard` and `collect --shard` both): shard K holds the items i with i mod N = K - 1.
    pub fn parse_one_based(s: &str) -> Result<Shard> {
        let parsed = s.split_once('/').and_then(|(k, n)| Some((k.trim().parse::<usize>().ok()?, n.trim().parse::<usize>().ok()?)));
        match parsed {
            Some((k, n)) if n > 0 && (1..=n).contains(&k) => Ok(Shard { index: k - 1, count: n }),
            _ => bail!("--shard '{s}': expected K/N with 1 <= K <= N, e.g. 1/16"),
        }
    }

    /// `K/N` with K counted from 1 (what `parse_one_based` reads).
    pub fn one_based(&self) -> String {
        format!("{}/{}", self.index + 1, self.count)
    }

    /// True when arrangement `a` belongs to this shard.
    pub fn contains(&self, a: usize) -> bool {
        a % self.count == self.index
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_and_parse_one_based() {
        let shards: Vec<Shard> = (1..=3).map(|k| Shard::parse_one_based(&format!("{k}/3")).unwrap()).collect();
        for a in 0..30 {
            assert_eq!(shards.iter().filter(|s| s.contains(a)).count(), 1);
        }
        assert!(Shard::parse_one_based("x").is_err() && Shard::parse_one_based("1/x").is_err());
        assert_eq!(Shard::parse_one_based("3/3").unwrap(), Shard { index: 2, count: 3 });
        assert_eq!(Shard::parse_one_based("1/16").unwrap().one_based(), "1/16");
        assert!(Shard::parse_one_based("0/3").is_err() && Shard::parse_one_based("4/3").is_err() && Shard::parse_one_based("1/0").is_err());
    }
}
