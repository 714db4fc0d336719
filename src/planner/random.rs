//! `random`: the floor. Uniform random 6-DoF candidates on the target instances' clouds
//! (the GSP sampler: random point, approach from the upper hemisphere, random roll, fitted
//! opening); their random scores make the executed one a uniformly random pick among the
//! reachable ones.
use super::sampling::{sort_best_first, uniform_candidates};
use super::{Candidate, Lap, PlanInput, Planner};
use anyhow::Result;
use rand_chacha::ChaCha8Rng;

/// The floor planner.
pub struct RandomPlanner;

impl Planner for RandomPlanner {
    fn name(&self) -> &str {
        "random"
    }

    fn plan(&self, input: PlanInput<'_>, rng: &mut ChaCha8Rng) -> Result<Vec<Candidate>> {
        let mut lap = Lap::start();
        let mut c = uniform_candidates(input.obs, input.config.candidates_per_instance, rng);
        sort_best_first(&mut c);
        lap.lap(&mut input.times.sampling);
        Ok(c)
    }
}
