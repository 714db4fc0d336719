//! Simulation failures the harness records as a `sim_error` trial and moves past, where every
//! other error ends the run (a planner bug or a file the user must fix).
use mujoco_rs::prelude::*;
use mujoco_rs::wrappers::mj_model::traits::ModelType;

/// A simulation that cannot go on: the physics, not the code or the user, failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SimError {
    /// MuJoCo flagged a bad position, velocity or acceleration, or the state is not finite.
    /// MuJoCo resets the state itself on such a warning, so the warning counters are the
    /// evidence, not the state.
    #[error("the simulation became unstable while {during}: {cause}")]
    Unstable {
        /// What was being simulated (phase and time).
        during: String,
        /// Which warning or which non-finite value.
        cause: String,
    },
    /// The pile never came to rest, however often it was dropped.
    #[error("the pile did not come to rest in {drops} drops of {seconds} s each (still moving: {moving})")]
    NeverSettled {
        /// Drops of the whole pile.
        drops: usize,
        /// Simulated seconds allowed per drop.
        seconds: f64,
        /// Kinds of the objects still moving at the end of the last drop.
        moving: String,
    },
    /// Every object of a kind that may be the target left the table and stayed off.
    #[error("every object that may be the target (of every kind, or of --target-kind's) left the table while settling, so no target can be drawn")]
    NothingOnTable,
}

/// Ok while MuJoCo has raised no instability warning and the state is finite.
pub fn check_stable<M: ModelType>(data: &MjData<M>, during: impl FnOnce() -> String) -> Result<(), SimError> {
    let w = data.warning();
    let flagged: Vec<String> = [(MjtWarning::mjWARN_BADQPOS, "bad qpos"), (MjtWarning::mjWARN_BADQVEL, "bad qvel"), (MjtWarning::mjWARN_BADQACC, "bad qacc")]
        .into_iter()
        .filter(|(k, _)| w[*k as usize].number > 0)
        .map(|(k, name)| format!("MuJoCo warned of a {name} {} time(s), last in dof {}", w[k as usize].number, w[k as usize].lastinfo))
        .collect();
    let cause = if !flagged.is_empty() {
        flagged.join("; ")
    } else if data.qpos().iter().chain(data.qvel()).any(|v| !v.is_finite()) {
        "non-finite qpos or qvel".to_string()
    } else {
        return Ok(());
    };
    Err(SimError::Unstable { during: during(), cause })
}
