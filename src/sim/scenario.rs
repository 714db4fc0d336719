//! The six evaluation scenarios of the paper: which object set, and how many copies of it,
//! dropped on one fixed workspace footprint.
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// One evaluation scenario.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Scenario {
    /// 2 block sets (14 objects) - like training.
    BlockNormal,
    /// 3 block sets (21 objects).
    BlockMedium,
    /// 5 block sets (35 objects).
    BlockDense,
    /// One of each household object (8).
    NovelSingle,
    /// Two of each household object (16).
    NovelMedium,
    /// Three of each household object (24).
    NovelDense,
}

impl Scenario {
    /// All six, in the paper's table order.
    pub const ALL: [Scenario; 6] = [
        Scenario::BlockNormal,
        Scenario::BlockMedium,
        Scenario::BlockDense,
        Scenario::NovelSingle,
        Scenario::NovelMedium,
        Scenario::NovelDense,
    ];

    /// The command-line name, e.g. `block-dense`.
    pub fn name(self) -> &'static str {
        match self {
            Scenario::BlockNormal => "block-normal",
            Scenario::BlockMedium => "block-medium",
            Scenario::BlockDense => "block-dense",
            Scenario::NovelSingle => "novel-single",
            Scenario::NovelMedium => "novel-medium",
            Scenario::NovelDense => "novel-dense",
        }
    }

    /// The object-set folder under objects/.
    pub fn object_set(self) -> &'static str {
        match self {
            Scenario::BlockNormal | Scenario::BlockMedium | Scenario::BlockDense => "blocks",
            _ => "novel",
        }
    }

    /// Copies of every kind in the set.
    pub fn copies(self) -> usize {
        match self {
            Scenario::BlockNormal => 2,
            Scenario::BlockMedium => 3,
            Scenario::BlockDense => 5,
            Scenario::NovelSingle => 1,
            Scenario::NovelMedium => 2,
            Scenario::NovelDense => 3,
        }
    }
}

impl fmt::Display for Scenario {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Error for an unknown scenario name.
#[derive(Debug, thiserror::Error)]
#[error("unknown scenario '{0}'; expected one of: block-normal, block-medium, block-dense, novel-single, novel-medium, novel-dense")]
pub struct UnknownScenario(pub String);

impl FromStr for Scenario {
    type Err = UnknownScenario;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Scenario::ALL.iter().copied().find(|sc| sc.name() == s).ok_or_else(|| UnknownScenario(s.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_is_an_error() {
        for s in Scenario::ALL {
            assert_eq!(s.name().parse::<Scenario>().unwrap(), s);
        }
        let e = "block-huge".parse::<Scenario>().unwrap_err().to_string();
        assert!(e.contains("block-dense"));
    }
}
