//! The phases of an execution (move, approach, close, lift, hold, ...): what execution
//! records per step and the step profile sums by.
use serde::{Deserialize, Serialize};

/// The phases of an execution, in order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// Ready -> pre-grasp in joint space, opening to the planned width.
    #[default]
    Move,
    /// Holding at the pre-grasp until the TCP arrives.
    PregraspWait,
    /// The straight-line approach.
    Approach,
    /// Holding at the grasp until the TCP arrives.
    GraspWait,
    /// Closing the fingers.
    Close,
    /// Lifting.
    Lift,
    /// Holding at the top before the outcome is judged.
    Hold,
}

impl Phase {
    /// Every phase, in execution order.
    pub const ALL: [Phase; 7] = [Phase::Move, Phase::PregraspWait, Phase::Approach, Phase::GraspWait, Phase::Close, Phase::Lift, Phase::Hold];

    /// The CSV name.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Move => "move",
            Phase::PregraspWait => "pregrasp_wait",
            Phase::Approach => "approach",
            Phase::GraspWait => "grasp_wait",
            Phase::Close => "close",
            Phase::Lift => "lift",
            Phase::Hold => "hold",
        }
    }

    /// Position in [`Phase::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }
}
