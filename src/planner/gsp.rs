//! `gsp` and `gsp-as`, the object-centric baselines (Lou et al. ICRA 2020, as the G2N2 paper
//! runs them): uniform candidates on the target instance's cloud (100 per instance), scored
//! by GSP on the target's grasp-frame grid; the hand is checked against the scene mesh
//! reconstructed from the observation (at the grasp, along the approach, below the table) and
//! the best collision-free candidate goes first, the colliding ones after it (best first).
//! `gsp-as` first picks the least cluttered target instance (analytic search) and samples on
//! it alone.
use super::sampling::{sample_instance, SamplerKind, Sources};
use super::spec::{load_weights, PlannerSpec};
use super::{Candidate, Lap, PlanInput, Planner};
use crate::grasp::{Grasp, HandGeometry};
use crate::nn::{bridge, Gsp, SparseEncoder};
use crate::observation::Observation;
use crate::perception::{clutteredness, least_cluttered, ClutterConfig, CollisionConfig, GraspGraphs, SceneClouds, SceneCollider, SceneMesh, Tsdf, TsdfConfig};
use crate::workspace::FOOTPRINT_CENTRE;
use anyhow::Result;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::path::PathBuf;

/// GSP, optionally with the analytic search.
pub struct GspPlanner {
    analytic_search: bool,
    net: Gsp,
    encoder: SparseEncoder,
    weights: PathBuf,
}

impl GspPlanner {
    /// From a spec (`gsp` or `gsp-as`, option `weights=PATH`).
    pub fn from_spec(spec: &PlannerSpec, analytic_search: bool) -> Result<GspPlanner> {
        spec.only(&["weights"])?;
        let weights = spec.weights("weights", crate::nn::NetKind::Gsp);
        let net: Gsp = load_weights(&spec.name, &weights, "weights")?;
        let encoder = SparseEncoder::new(net.trunk())?;
        Ok(GspPlanner { analytic_search, net, encoder, weights })
    }
}

/// The reconstructed-scene collision checker of an observation.
pub fn scene_collider(obs: &Observation) -> Result<SceneCollider> {
    let tsdf = Tsdf::from_observation(obs, TsdfConfig::over_table(FOOTPRINT_CENTRE[0], FOOTPRINT_CENTRE[1], obs.table_height));
    Ok(SceneCollider::from_scene_mesh(&SceneMesh::from_tsdf(&tsdf), obs.table_height, CollisionConfig::default())?)
}

/// Orders candidates: collision-free before colliding, then by score (best first); ties keep
/// the sampling order.
pub fn collision_free_first(c: &mut [Candidate]) {
    c.sort_by(|a, b| a.collides.unwrap_or(false).cmp(&b.collides.unwrap_or(false)).then(b.score.total_cmp(&a.score)));
}

impl Planner for GspPlanner {
    fn name(&self) -> &str {
        if self.analytic_search {
            "gsp-as"
        } else {
            "gsp"
        }
    }

    fn plan(&self, input: PlanInput<'_>, rng: &mut ChaCha8Rng) -> Result<Vec<Candidate>> {
        let (obs, times) = (input.obs, input.times);
        let mut lap = Lap::start();
        let clouds = SceneClouds::from_observation(obs);
        lap.lap(&mut times.graphs);
        let targets: Vec<usize> = if self.analytic_search {
            let scores = clutteredness(&clouds, &obs.target_instances, obs.table_height, &ClutterConfig::default());
            least_cluttered(&scores).into_iter().collect()
        } else {
            obs.target_instances.clone()
        };
        let mut pairs: Vec<(Grasp, usize)> = Vec::new();
        for &inst in &targets {
            let seed: u64 = rng.gen();
            pairs.extend(sample_instance(SamplerKind::Uniform, obs, Sources::NONE, inst, input.config.candidates_per_instance, seed)?.into_iter().map(|g| (g, inst)));
        }
        lap.lap(&mut times.sampling);
        if pairs.is_empty() {
            return Ok(Vec::new());
        }
        let graphs = GraspGraphs::build(&clouds, &pairs);
        lap.lap(&mut times.graphs);
        let logits = self.net.head_logits(&self.encoder.encode(&bridge::target_grids(&graphs))?)?;
        let scores: Vec<f32> = candle_nn::ops::sigmoid(&logits)?.to_vec1()?;
        lap.lap(&mut times.network);
        let collider = scene_collider(obs)?;
        let hand = HandGeometry::default();
        let mut out: Vec<Candidate> = pairs
            .iter()
            .zip(scores)
            .map(|((g, inst), s)| Candidate { pose: g.pose, width: g.width, score: s as f64, instance: *inst, sampler: SamplerKind::Uniform.name(), collides: Some(collider.collides(&hand, g)) })
            .collect();
        lap.lap(&mut times.collision);
        collision_free_first(&mut out);
        Ok(out)
    }

    fn config(&self) -> serde_json::Value {
        serde_json::json!({ "analytic_search": self.analytic_search, "sampler": "uniform", "collision_check": "reconstructed mesh (grasp, approach, table)" })
    }

    fn weights(&self) -> Vec<PathBuf> {
        vec![self.weights.clone()]
    }
}
