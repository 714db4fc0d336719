//! `random`: the floor. Uniform random 6-DoF candidates on the target instances' clouds;
//! their random scores make the executed one a uniformly random pick among the reachable.
use super::sampling::{random_candidates, sort_best_first};
use super::{Candidate, PlanInput, Planner};
use anyhow::Result;
use rand_chacha::ChaCha8Rng;

/// The floor planner.
pub struct RandomPlanner;

impl Planner for RandomPlanner {
    fn name(&self) -> &str {
        "random"
    }

    fn plan(&self, input: PlanInput<'_>, rng: &mut ChaCha8Rng) -> Result<Vec<Candidate>> {
        let mut c = random_candidates(input.obs, input.config.candidates_per_instance, rng);
        sort_best_first(&mut c);
        Ok(c)
    }
}
