//! The six evaluation scenarios of the paper (which object set, and how many copies of it,
//! dropped on one fixed workspace footprint), and the three custom ones over a user's own
//! object set (`--objects DIR`), which never change the draw of the paper's six.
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
    /// Two of each kind of a user's set (`--objects DIR`).
    CustomNormal,
    /// Three of each kind of a user's set.
    CustomMedium,
    /// Five of each kind of a user's set.
    CustomDense,
}

impl Scenario {
    /// All six, in the paper's table order.
    pub const ALL: [Scenario; 6] = [Scenario::BlockNormal, Scenario::BlockMedium, Scenario::BlockDense, Scenario::NovelSingle, Scenario::NovelMedium, Scenario::NovelDense];

    /// The paper's six, then the three custom ones: every scenario a run may name.
    pub const EVERY: [Scenario; 9] = [
        Scenario::BlockNormal,
        Scenario::BlockMedium,
        Scenario::BlockDense,
        Scenario::NovelSingle,
        Scenario::NovelMedium,
        Scenario::NovelDense,
        Scenario::CustomNormal,
        Scenario::CustomMedium,
        Scenario::CustomDense,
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
            Scenario::CustomNormal => "custom-normal",
            Scenario::CustomMedium => "custom-medium",
            Scenario::CustomDense => "custom-dense",
        }
    }

    /// The object-set folder under objects/ ("custom": the user's `--objects` folder itself).
    pub fn object_set(self) -> &'static str {
        match self {
            Scenario::BlockNormal | Scenario::BlockMedium | Scenario::BlockDense => "blocks",
            Scenario::NovelSingle | Scenario::NovelMedium | Scenario::NovelDense => "novel",
            Scenario::CustomNormal | Scenario::CustomMedium | Scenario::CustomDense => "custom",
        }
    }

    /// Whether the scenario drops a user's object set.
    pub fn is_custom(self) -> bool {
        self.object_set() == "custom"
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
            Scenario::CustomNormal => 2,
            Scenario::CustomMedium => 3,
            Scenario::CustomDense => 5,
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
#[error(
    "unknown scenario '{0}'; expected one of: block-normal, block-medium, block-dense, novel-single, novel-medium, novel-dense, or custom-normal, custom-medium, custom-dense (with --objects DIR)"
)]
pub struct UnknownScenario(pub String);

impl FromStr for Scenario {
    type Err = UnknownScenario;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Scenario::EVERY.iter().copied().find(|sc| sc.name() == s).ok_or_else(|| UnknownScenario(s.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_is_an_error() {
        for s in Scenario::EVERY {
            assert_eq!(s.name().parse::<Scenario>().unwrap(), s);
            assert_eq!(s.is_custom(), !Scenario::ALL.contains(&s));
        }
        let e = "block-huge".parse::<Scenario>().unwrap_err().to_string();
        assert!(e.contains("block-dense"));
    }
}
