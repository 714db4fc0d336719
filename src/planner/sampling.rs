//! Candidate generation shared by planners and studies: every sampler the project has, by
//! name, so the floor, the ceiling, the sample-quality study and data collection draw from
//! the same code.
//! - `uniform`: the GSP sampler (uniform on the instance's cloud, approach from above the
//!   table, opening fitted to the cloud);
//! - `normal_partial`: normal-constrained sampling on the observed (partial) object grid;
//! - `normal_truth`: normal-constrained sampling on the complete ground-truth grid
//!   (**privileged**: only the oracle and studies may use it; it bounds what shape
//!   completion can give the sampler);
//! - `normal_completed`: normal-constrained sampling on the shape-completion network's
//!   output (G2N2's sampler; data collection uses it for the bootstrap round).
use super::Candidate;
use crate::grasp::{Grasp, HandGeometry, NormalSampler, NormalSamplerConfig, UniformSampler, UniformSamplerConfig};
use crate::nn::{bridge, ShapeCompletion, SparseGrid};
use crate::observation::Observation;
use crate::rng;
use crate::sim::ground_truth::complete_grid;
use crate::sim::scene::Scene;
use crate::voxel::OccupancyGrid;
use anyhow::Result;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// A grasp sampler.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum SamplerKind {
    /// Uniform on the observed cloud (GSP).
    Uniform,
    /// Normal-constrained on the observed partial grid.
    NormalPartial,
    /// Normal-constrained on the complete ground-truth grid (privileged).
    NormalTruth,
    /// Normal-constrained on the shape-completion network's output.
    NormalCompleted,
}

impl SamplerKind {
    /// Every sampler, in report order.
    pub const ALL: [SamplerKind; 4] = [SamplerKind::Uniform, SamplerKind::NormalPartial, SamplerKind::NormalTruth, SamplerKind::NormalCompleted];

    /// The samplers that need no network (what the oracle and the sampler studies draw from).
    pub const GEOMETRIC: [SamplerKind; 3] = [SamplerKind::Uniform, SamplerKind::NormalPartial, SamplerKind::NormalTruth];

    /// The name used in result files.
    pub const fn name(self) -> &'static str {
        match self {
            SamplerKind::Uniform => "uniform",
            SamplerKind::NormalPartial => "normal_partial",
            SamplerKind::NormalTruth => "normal_truth",
            SamplerKind::NormalCompleted => "normal_completed",
        }
    }

    /// True when the sampler reads simulator ground truth.
    pub fn privileged(self) -> bool {
        self == SamplerKind::NormalTruth
    }
}

/// What samplers may read besides the observation: the simulator (privileged samplers) and
/// the shape-completion network (`normal_completed`). A sampler whose source is missing
/// gives no candidates.
#[derive(Clone, Copy, Default)]
pub struct Sources<'a> {
    /// The settled scene (ground truth).
    pub scene: Option<&'a Scene>,
    /// The shape-completion network.
    pub completion: Option<&'a ShapeCompletion>,
}

impl<'a> Sources<'a> {
    /// Nothing but the observation.
    pub const NONE: Sources<'static> = Sources { scene: None, completion: None };

    /// Ground truth only.
    pub fn scene(scene: &'a Scene) -> Sources<'a> {
        Sources { scene: Some(scene), completion: None }
    }
}

/// The completed grid of one instance (the network's output at 0.5, united with the observed
/// voxels: what the camera saw is occupied whatever the completion says), in the
/// object-centred frame of its cloud; None when the instance is not visible.
pub fn completed_grid(net: &ShapeCompletion, obs: &Observation, instance: usize) -> Result<Option<OccupancyGrid>> {
    let Some(partial) = obs.cloud(instance).and_then(|c| OccupancyGrid::object_centred(&c.points)) else { return Ok(None) };
    let x = SparseGrid::batch_tensor(&[bridge::sparse_grid(&partial.cells)], &candle_core::Device::Cpu)?;
    let p: Vec<f32> = candle_nn::ops::sigmoid(&net.forward(&x)?)?.flatten_all()?.to_vec1()?;
    let mut grid = OccupancyGrid::from_probabilities(partial.world_from_grid, &p, 0.5);
    for (c, o) in grid.cells.iter_mut().zip(&partial.cells) {
        *c |= *o;
    }
    Ok(Some(grid))
}

/// `k` normal-constrained grasps on `grid` (an object grid of `instance`), from `seed`.
pub fn sample_normal(grid: &OccupancyGrid, obs: &Observation, instance: usize, k: usize, seed: u64) -> Vec<Grasp> {
    NormalSampler::new(NormalSamplerConfig { k, table_height: Some(obs.table_height), ..Default::default() }, HandGeometry::default()).sample(grid, instance, seed).grasps
}

/// `k` grasps of `sampler` on `instance` from `seed`. Empty when the instance is not visible
/// or the sampler's source is missing from `sources`. Fails only when the ground-truth grid
/// cannot be built (a broken object mesh, named) or the network fails.
pub fn sample_instance(sampler: SamplerKind, obs: &Observation, sources: Sources<'_>, instance: usize, k: usize, seed: u64) -> Result<Vec<Grasp>> {
    let Some(cloud) = obs.cloud(instance) else { return Ok(Vec::new()) };
    Ok(match sampler {
        SamplerKind::Uniform => UniformSampler::new(UniformSamplerConfig { k, ..Default::default() }, HandGeometry::default()).sample(obs, instance, seed).grasps,
        SamplerKind::NormalPartial => match OccupancyGrid::object_centred(&cloud.points) {
            Some(partial) => sample_normal(&partial, obs, instance, k, seed),
            None => Vec::new(),
        },
        SamplerKind::NormalTruth => match (sources.scene, OccupancyGrid::object_centred(&cloud.points)) {
            (Some(scene), Some(partial)) => sample_normal(&complete_grid(scene, instance, partial.world_from_grid)?, obs, instance, k, seed),
            _ => Vec::new(),
        },
        SamplerKind::NormalCompleted => match sources.completion {
            Some(net) => match completed_grid(net, obs, instance)? {
                Some(grid) => sample_normal(&grid, obs, instance, k, seed),
                None => Vec::new(),
            },
            None => Vec::new(),
        },
    })
}

/// Candidates of every sampler in `samplers` on every visible target instance, `k` each:
/// (sampler, instance, grasp), grouped by instance, then sampler. The seeds depend on
/// (seed, instance) and the sampler family (the normal samplers share one stream, so they
/// differ only in the grid they sample on).
pub fn sample_all(samplers: &[SamplerKind], obs: &Observation, sources: Sources<'_>, k: usize, seed: u64) -> Result<Vec<(SamplerKind, usize, Grasp)>> {
    let mut out = Vec::new();
    for &inst in &obs.target_instances {
        let s = rng::derive_index(seed, inst as u64);
        for &sampler in samplers {
            let stream = if sampler == SamplerKind::Uniform { "uniform" } else { "normal" };
            out.extend(sample_instance(sampler, obs, sources, inst, k, rng::derive(s, stream))?.into_iter().map(|g| (sampler, inst, g)));
        }
    }
    Ok(out)
}

/// `per_instance` uniform candidates on every visible target instance (invisible targets get
/// none), each with a uniformly random score. One seed per instance is drawn from `rng`.
pub fn uniform_candidates(obs: &Observation, per_instance: usize, rng: &mut ChaCha8Rng) -> Vec<Candidate> {
    let mut out = Vec::new();
    for &inst in &obs.target_instances {
        let seed: u64 = rng.gen();
        // The uniform sampler reads no ground truth, so it cannot fail.
        for g in sample_instance(SamplerKind::Uniform, obs, Sources::NONE, inst, per_instance, seed).unwrap_or_default() {
            out.push(Candidate { pose: g.pose, width: g.width, score: rng.gen(), instance: inst, sampler: SamplerKind::Uniform.name(), collides: None });
        }
    }
    out
}

/// Interleaves lists round-robin (first of each, then second of each, ...), so a budget
/// that stops early still covers every list.
pub fn interleave<T>(lists: Vec<Vec<T>>) -> Vec<T> {
    let n = lists.iter().map(Vec::len).max().unwrap_or(0);
    let mut iters: Vec<_> = lists.into_iter().map(Vec::into_iter).collect();
    let mut out = Vec::new();
    for _ in 0..n {
        for it in iters.iter_mut() {
            out.extend(it.next());
        }
    }
    out
}

/// Candidates as [`sample_all`] returns them (runs of one sampler on one instance), taken
/// round-robin over those runs, so a budget that stops early still covers every sampler on
/// every instance.
pub fn round_robin(all: Vec<(SamplerKind, usize, Grasp)>) -> Vec<(SamplerKind, usize, Grasp)> {
    let mut runs: Vec<Vec<(SamplerKind, usize, Grasp)>> = Vec::new();
    for c in all {
        match runs.last_mut() {
            Some(run) if (run[0].0, run[0].1) == (c.0, c.1) => run.push(c),
            _ => runs.push(vec![c]),
        }
    }
    interleave(runs)
}

/// Sorts candidates best first; ties keep their order (stable), so results are reproducible.
pub fn sort_best_first(c: &mut [Candidate]) {
    c.sort_by(|a, b| b.score.partial_cmp(&a.score).unwrap_or(std::cmp::Ordering::Equal));
}

#[cfg(test)]
mod tests {
    #[test]
    fn interleave_covers_every_list_in_turn() {
        assert_eq!(super::interleave(vec![vec![1, 2, 3], vec![10], vec![20, 21]]), vec![1, 10, 20, 2, 21, 3]);
    }
}
