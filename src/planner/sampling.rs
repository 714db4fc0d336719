//! Candidate generation shared by the floor and ceiling planners.
use super::Candidate;
use crate::observation::Observation;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Largest hand opening, metres.
pub const MAX_WIDTH: f64 = 0.08;

/// Uniformly random 6-DoF candidates on each visible target instance's cloud: TCP at a random
/// cloud point, approach direction uniform over the downward hemisphere (a hand coming from
/// below the table cannot be executed at all), roll uniform, the hand fully open. Scores are
/// uniform random. Target instances that are not visible get no candidates.
pub fn random_candidates(obs: &Observation, per_instance: usize, rng: &mut ChaCha8Rng) -> Vec<Candidate> {
    let mut out = Vec::new();
    for &inst in &obs.target_instances {
        let Some(cloud) = obs.cloud(inst) else { continue };
        if cloud.points.is_empty() {
            continue;
        }
        for _ in 0..per_instance {
            let p = cloud.points[rng.gen_range(0..cloud.points.len())];
            // Uniform direction on the lower hemisphere: z = -u, u uniform in [0, 1].
            let cz: f64 = -rng.gen::<f64>();
            let phi: f64 = rng.gen_range(0.0..std::f64::consts::TAU);
            let s = (1.0 - cz * cz).sqrt();
            let approach = Vector3::new(s * phi.cos(), s * phi.sin(), cz);
            let roll: f64 = rng.gen_range(0.0..std::f64::consts::TAU);
            let base = crate::math::rotation_from_z_x(approach, Vector3::x());
            let rot = base * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), roll);
            out.push(Candidate {
                pose: Isometry3::from_parts(Translation3::from(p.coords), rot),
                width: MAX_WIDTH,
                score: rng.gen(),
                instance: inst,
            });
        }
    }
    out
}

/// Sorts candidates best first; ties keep their order (stable), so results are reproducible.
pub fn sort_best_first(c: &mut [Candidate]) {
    c.sort_by(|a, b| b.score.partial_cmp(&a.score).unwrap_or(std::cmp::Ordering::Equal));
}
