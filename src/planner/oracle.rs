//! `oracle`: the ceiling for a given sampler. **Privileged**: it executes candidates in a copy
//! of the simulation (same settled state, same execution as the harness) and returns the
//! first that succeeds. Its success rate bounds what any scorer could reach with the same
//! candidates and execution, so it measures the sampler and the physics, not a planner.
use super::sampling::uniform_candidates;
use super::{Candidate, PlanInput, Planner};
use crate::sim::execute::{self, Outcome};
use crate::sim::ik::ArmIk;
use anyhow::{anyhow, Result};
use rand_chacha::ChaCha8Rng;

/// The ceiling planner.
pub struct OraclePlanner {
    /// Most candidates simulated per trial (each is a full grasp execution).
    pub budget: usize,
}

impl Default for OraclePlanner {
    fn default() -> Self {
        OraclePlanner { budget: 60 }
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
        serde_json::json!({ "budget": self.budget })
    }

    fn plan(&self, input: PlanInput<'_>, rng: &mut ChaCha8Rng) -> Result<Vec<Candidate>> {
        let sim = input.privileged.ok_or_else(|| anyhow!("oracle needs privileged simulator access"))?;
        let scene = sim.scene;
        let candidates = uniform_candidates(input.obs, input.config.candidates_per_instance, rng);
        let mut ik = ArmIk::new()?;
        let rest: Vec<f64> = scene.rest_poses.iter().map(|p| p.translation.vector.z).collect();
        let mut tried = 0;
        let rehearsal = execute::ExecConfig { stop_when_hopeless: true, ..*sim.exec };
        for mut c in candidates {
            if tried >= self.budget {
                break;
            }
            // Candidates IK cannot reach cost nothing: the harness would skip them too.
            let Some(plan) = execute::plan(&mut ik, &c.pose, sim.exec) else { continue };
            tried += 1;
            let mut data = scene.settled_data();
            let e = execute::execute(&mut data, &scene.layout, &plan, c.width, &rest, &scene.target_instances, &rehearsal);
            if e.outcome == Outcome::Success {
                c.score = 1.0;
                return Ok(vec![c]);
            }
        }
        Ok(Vec::new())
    }
}
