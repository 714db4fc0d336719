//! Candidate generation shared by the floor and ceiling planners: the GSP sampler (uniform
//! on each visible target instance's cloud, approach from above the table, opening fitted to
//! the cloud), so `random` and `oracle` bracket what a scorer can do with those candidates.
use super::Candidate;
use crate::grasp::{HandGeometry, UniformSampler, UniformSamplerConfig};
use crate::observation::Observation;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// `per_instance` uniform candidates on every visible target instance (invisible targets get
/// none), each with a uniformly random score. One seed per instance is drawn from `rng`.
pub fn uniform_candidates(obs: &Observation, per_instance: usize, rng: &mut ChaCha8Rng) -> Vec<Candidate> {
    let sampler = UniformSampler::new(UniformSamplerConfig { k: per_instance, ..Default::default() }, HandGeometry::default());
    let mut out = Vec::new();
    for &inst in &obs.target_instances {
        let seed: u64 = rng.gen();
        for g in sampler.sample(obs, inst, seed).grasps {
            out.push(Candidate { pose: g.pose, width: g.width, score: rng.gen(), instance: inst });
        }
    }
    out
}

/// Sorts candidates best first; ties keep their order (stable), so results are reproducible.
pub fn sort_best_first(c: &mut [Candidate]) {
    c.sort_by(|a, b| b.score.partial_cmp(&a.score).unwrap_or(std::cmp::Ordering::Equal));
}
