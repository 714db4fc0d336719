//! `oracle`: the ceiling of the hand and the physics. **Privileged**: it samples candidates
//! with every sampler the project has (uniform, normal-constrained on the observed grid, and
//! normal-constrained on the ground-truth complete shape), rehearses them in the settled
//! simulation (the same [`Rehearsal`] the harness executes with) and returns the first that
//! succeeds. Its success rate bounds what any scorer could reach with those samplers and
//! this execution, so it measures the hand and the physics, not a planner.
use super::sampling::{round_robin, sample_all, SamplerKind, Sources};
use super::spec::PlannerSpec;
use super::{Candidate, Lap, PlanInput, Planner};
use crate::outcome::Outcome;
use crate::sim::execute::ExecConfig;
use crate::sim::rehearsal::Rehearsal;
use anyhow::{anyhow, bail, Result};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// The ceiling planner.
pub struct OraclePlanner {
    /// Most candidates simulated per trial (each is a full grasp execution).
    pub budget: usize,
    /// Rehearse with MuJoCo's sleeping on (objects at rest are not simulated until touched),
    /// `oracle:sleep=1`: the rehearsals only search for a candidate and the trial the harness
    /// then executes is the normal one, so sleeping can change which candidate is picked but
    /// never how a trial is judged. Off by default: 4.7x faster, but on 120 trials (seed 2,
    /// results/speed/oracle-sleep) 4 candidates that succeeded in a sleeping rehearsal failed
    /// when executed (3 collisions, 1 slip), all against the oracle; without sleeping a
    /// rehearsal is the trial's own physics, so the ceiling is exact.
    pub sleep: bool,
}

impl Default for OraclePlanner {
    fn default() -> Self {
        OraclePlanner { budget: 60, sleep: false }
    }
}

impl OraclePlanner {
    /// The oracle of a spec: `oracle[:sleep=0|1]`.
    pub fn from_spec(spec: &PlannerSpec) -> Result<OraclePlanner> {
        spec.only(&["sleep"])?;
        let sleep = match spec.options.get("sleep").map(String::as_str) {
            Some("1") => true,
            None | Some("0") => false,
            Some(v) => bail!("--planner {}: sleep={v} must be 1 (rehearse with sleeping) or 0", spec.name),
        };
        Ok(OraclePlanner { sleep, ..OraclePlanner::default() })
    }
}

impl Planner for OraclePlanner {
    fn name(&self) -> &str {
        "oracle"
    }

    fn privileged(&self) -> bool {
        true
    }

    fn config(&self) -> serde_json::Value {
        serde_json::json!({ "budget": self.budget, "sleep": self.sleep })
    }

    fn plan(&self, input: PlanInput<'_>, rng: &mut ChaCha8Rng) -> Result<Vec<Candidate>> {
        let sim = input.privileged.ok_or_else(|| anyhow!("oracle needs privileged simulator access"))?;
        let seed: u64 = rng.gen();
        let mut lap = Lap::start();
        let all = sample_all(&SamplerKind::GEOMETRIC, input.obs, Sources::scene(sim.scene), input.config.candidates_per_instance, seed)?;
        // The rehearsals that follow are the oracle's own phase (recorded as `other`).
        lap.lap(&mut input.times.sampling);
        // A rehearsal stops once no target is between the pads (it cannot succeed then).
        let exec = ExecConfig { stop_when_hopeless: true, ..*sim.exec };
        let mut rehearsal = if self.sleep { Rehearsal::sleeping(sim.scene, exec)? } else { Rehearsal::new(sim.scene, exec)? };
        let mut tried = 0;
        for (sampler, instance, g) in round_robin(all) {
            if tried >= self.budget {
                break;
            }
            // Candidates IK cannot reach cost nothing: the harness would skip them too.
            let Some(plan) = rehearsal.plan(&g.pose) else { continue };
            tried += 1;
            if rehearsal.execute(&plan, g.width).outcome == Outcome::Success {
                return Ok(vec![Candidate { pose: g.pose, width: g.width, score: 1.0, instance, sampler: sampler.name(), collides: None }]);
            }
        }
        Ok(Vec::new())
    }
}
