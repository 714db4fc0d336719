//! The planner interface: every method, learned or not, is a [`Planner`].
//!
//! **Who drives it.** The harness builds and settles a scene, renders one [`Observation`],
//! and calls [`Planner::plan`] once per trial with a seeded RNG. The planner returns grasp
//! candidates, best first. The harness then executes the best-ranked candidate that IK can
//! reach (the same rule for every planner); if none is reachable the trial's outcome is
//! `no_grasp`.
//!
//! **What a planner may look at.** Only the observation: depth, intrinsics, camera pose,
//! instance masks, per-instance world-frame clouds, the target instance ids and the known
//! table height. Simulator state (object poses, meshes, contacts, the model) is off limits to
//! every planner except `oracle`, which is privileged: it receives [`Privileged`] access and
//! says so in its name and docs. The harness hands [`Privileged`] only to planners whose
//! [`Planner::privileged`] returns true.
use crate::math::Pose;
use crate::observation::Observation;
use anyhow::{bail, Result};
use rand_chacha::ChaCha8Rng;
use std::path::PathBuf;
use std::time::Instant;

pub mod external;
mod g2n2;
mod gsp;
pub mod memo;
mod oracle;
pub mod protocol;
mod random;
pub mod registry;
pub mod sampling;
mod sixdof;
pub mod spec;

pub use external::ExternalPlanner;
pub use g2n2::G2N2Planner;
pub use gsp::{collision_free_first, scene_collider, GspPlanner};
pub use oracle::OraclePlanner;
pub use protocol::TrialInfo;
pub use random::RandomPlanner;
pub use registry::{register, PlannerEntry};
pub use sixdof::{grasp_pose, SixDofPlanner};
pub use spec::PlannerSpec;

/// One grasp candidate: a TCP pose in the world (+z = approach, +y = finger closing axis),
/// the hand opening in metres, a score (higher is better), and the target instance it was
/// sampled on.
#[derive(Clone, Debug)]
pub struct Candidate {
    /// `world_from_tcp`.
    pub pose: Pose,
    /// Opening, metres (the hand opens at most 0.08).
    pub width: f64,
    /// Planner score; comparable within one planner only.
    pub score: f64,
    /// The target instance the candidate aims at.
    pub instance: usize,
    /// The sampler that proposed it (see [`sampling::SamplerKind`]; learned samplers add names).
    pub sampler: &'static str,
    /// The planner's collision verdict on the reconstructed scene, where it checks one.
    pub collides: Option<bool>,
}

/// Settings the harness passes to every planner.
#[derive(Clone, Copy, Debug)]
pub struct PlanConfig {
    /// Candidates sampled per target instance (the paper uses 100).
    pub candidates_per_instance: usize,
}

impl Default for PlanConfig {
    fn default() -> Self {
        PlanConfig { candidates_per_instance: 100 }
    }
}

/// Simulator access for privileged planners only.
pub struct Privileged<'a> {
    /// The settled scene (model and state).
    pub scene: &'a crate::sim::scene::Scene,
    /// How the harness will execute grasps.
    pub exec: &'a crate::sim::execute::ExecConfig,
}

/// Where one trial's planning time went, seconds per phase. A planner adds to the phases it
/// has; the harness records the rest of the planning time as `other`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlanTimes {
    /// Drawing candidates (samplers; clutteredness for `gsp-as`).
    pub sampling: f64,
    /// Shape completion of the target instances.
    pub completion: f64,
    /// Grasp graphs and grasp-frame grids of the candidates.
    pub graphs: f64,
    /// Network forward passes, the encoder included.
    pub network: f64,
    /// Collision checking, the scene reconstruction included.
    pub collision: f64,
    /// Of the phases above, the seconds a shared stage took when another row of the suite
    /// computed it ([`memo`]): booked, not spent, in this trial.
    pub reused: f64,
}

impl PlanTimes {
    /// Sum of the phases, seconds.
    pub fn total(&self) -> f64 {
        self.sampling + self.completion + self.graphs + self.network + self.collision
    }
}

/// A stopwatch that books the time since its last lap to a phase.
pub struct Lap(Instant);

impl Lap {
    /// Starts timing.
    pub fn start() -> Lap {
        Lap(Instant::now())
    }

    /// Adds the seconds since the last lap (or the start) to `slot`.
    pub fn lap(&mut self, slot: &mut f64) {
        let now = Instant::now();
        *slot += (now - self.0).as_secs_f64();
        self.0 = now;
    }
}

/// What a planner receives for one trial.
pub struct PlanInput<'a> {
    /// The observation.
    pub obs: &'a Observation,
    /// Settings.
    pub config: PlanConfig,
    /// Simulator access; `Some` only for privileged planners.
    pub privileged: Option<Privileged<'a>>,
    /// Where the planner books its time.
    pub times: &'a mut PlanTimes,
    /// Which trial this is (scenario, index, seed).
    pub trial: TrialInfo,
    /// Results of stages this planner shares with other rows of the suite (None outside a
    /// suite, or where no other row shares them).
    pub memo: Option<&'a memo::StageMemo>,
}

/// A planner's failure on one trial (its own error, or an external planner's fault): the
/// trial becomes a `planner_error` row with this message, and the run goes on.
#[derive(Debug, Clone)]
pub struct PlannerFailure(pub String);

impl std::fmt::Display for PlannerFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for PlannerFailure {}

/// A grasp planner.
pub trait Planner: Send + Sync {
    /// The name used on the command line and in result files.
    fn name(&self) -> &str;
    /// True only for planners that read simulator state (the oracle).
    fn privileged(&self) -> bool {
        false
    }
    /// Candidates, best first (may be empty).
    fn plan(&self, input: PlanInput<'_>, rng: &mut ChaCha8Rng) -> Result<Vec<Candidate>>;
    /// The planner's own settings, recorded in run.json so a resume with other settings is
    /// refused. Null for a planner without any.
    fn config(&self) -> serde_json::Value {
        serde_json::Value::Null
    }
    /// The weights files the planner loads; the runner records their sha256 in run.json.
    fn weights(&self) -> Vec<PathBuf> {
        Vec::new()
    }

    /// The run's output folder, given before its trials (an external planner keeps its
    /// processes' stderr there).
    fn set_output_dir(&self, _dir: &std::path::Path) {}

    /// The name of an expensive stage whose result other planners may compute alike (with
    /// its weights' sha256 in the name), if the planner has one: a suite with two planners of
    /// the same stage gives them a [`memo::StageMemo`] for it.
    fn shared_stage(&self) -> Option<&str> {
        None
    }
}

/// Builds a planner from a spec, `NAME[:KEY=VALUE,...]` (see [`spec`]), through the
/// [`registry`]: learned planners load `weights/next/<net>.safetensors` unless an option names
/// other weights.
pub fn by_name(spec: &str) -> Result<Box<dyn Planner>> {
    let spec = PlannerSpec::parse(spec)?;
    match registry::find(&spec.name) {
        Some(entry) => (entry.build)(&spec),
        None => bail!("unknown planner '{}' (--planner); known: {}", spec.name, registry::known_names()),
    }
}
