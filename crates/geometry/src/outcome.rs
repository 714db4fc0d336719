//! How a trial ended: the words the simulator judges with and the reports count in.
use serde::{Deserialize, Serialize};
use std::fmt;

/// How a trial ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// An instance of the target kind was lifted and held by both fingers.
    Success,
    /// A non-target object was lifted and held instead.
    WrongObject,
    /// Nothing was held at the end.
    Empty,
    /// No IK solution for the pre-grasp, approach, grasp or lift poses.
    IkFailed,
    /// A target was between both fingers after closing but was not held at the end.
    Slipped,
    /// The simulation became invalid (non-finite state or MuJoCo instability warning).
    SimError,
    /// The planner returned no candidate that IK could reach (set by the harness).
    NoGrasp,
    /// The collision reflex stopped the arm: an external joint torque or end-effector
    /// wrench crossed its threshold, and the grasp was over.
    Collision,
    /// The planner failed on this trial (its error, or an external planner that exited,
    /// hung or replied with something malformed; set by the harness, message in errors.log).
    PlannerError,
}

impl Outcome {
    /// Every outcome, in report order.
    pub const ALL: [Outcome; 9] =
        [Outcome::Success, Outcome::WrongObject, Outcome::Empty, Outcome::IkFailed, Outcome::Slipped, Outcome::SimError, Outcome::NoGrasp, Outcome::Collision, Outcome::PlannerError];

    /// The CSV name.
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Success => "success",
            Outcome::WrongObject => "wrong_object",
            Outcome::Empty => "empty",
            Outcome::IkFailed => "ik_failed",
            Outcome::Slipped => "slipped",
            Outcome::SimError => "sim_error",
            Outcome::NoGrasp => "no_grasp",
            Outcome::Collision => "collision",
            Outcome::PlannerError => "planner_error",
        }
    }

    /// Parses a CSV name.
    pub fn parse(s: &str) -> Option<Outcome> {
        Outcome::ALL.into_iter().find(|o| o.name() == s)
    }
}

impl fmt::Display for Outcome {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
