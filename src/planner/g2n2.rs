//! `g2n2` (the paper's system) and its ablations. Per trial: shape completion of every
//! visible target instance, normal-constrained candidates on the completed grid (100 per
//! instance), one grasp graph per candidate (target and neighbours in the grasp frame), node
//! features from the frozen encoder, the graph network's success probability, and the
//! candidates of all target instances ranked by it. No collision filter: the graph sees the
//! neighbours. All candidates of a trial go through the networks in one batch.
//! - `g2n2-nosc`: the uniform sampler instead of shape completion (same weights as `g2n2`);
//! - `g2n2-nomsg`, `g2n2-fcn`, `g2n2-gcn`: other scorers (message passing off, fully
//!   connected layers, GCN layers), each with its own weights.
//!
//! The completed grid is the network's output thresholded at 0.5, united with the observed
//! voxels (what the camera saw is occupied whatever the completion says).
use super::memo::{self, KeyBuilder, StageMemo};
use super::sampling::{completed_grid, sample_instance, sample_normal, SamplerKind, Sources};
use super::spec::{load_weights, PlannerSpec};
use super::{Candidate, Lap, PlanInput, PlanTimes, Planner};
use crate::grasp::Grasp;
use crate::nn::checkpoint::Network;
use crate::nn::GraphBatch;
use crate::nn::{bridge, Fcn, Gcn, GraphScorer, NetKind, NoMsg, ShapeCompletion, SparseEncoder, VoxelAutoencoder, G2N2};
use crate::observation::Observation;
use crate::perception::{GraspGraphs, SceneClouds};
use anyhow::{bail, Result};
use candle_core::Tensor;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::path::PathBuf;

/// The sampler name of candidates drawn on the completed shape.
const COMPLETED: &str = SamplerKind::NormalCompleted.name();

/// A graph scorer of any of the four kinds.
enum Scorer {
    G2N2(G2N2),
    NoMsg(NoMsg),
    Fcn(Fcn),
    Gcn(Gcn),
}

impl Scorer {
    fn as_dyn(&self) -> &dyn GraphScorer {
        match self {
            Scorer::G2N2(n) => n,
            Scorer::NoMsg(n) => n,
            Scorer::Fcn(n) => n,
            Scorer::Gcn(n) => n,
        }
    }
}

/// G2N2 or one of its ablations.
pub struct G2N2Planner {
    name: String,
    scorer: Scorer,
    encoder: SparseEncoder,
    completion: Option<ShapeCompletion>,
    weights: Vec<PathBuf>,
    /// The node features, named with the encoder's sha256: what g2n2 and its ablations
    /// compute alike from the same node grids ([`super::memo`]).
    stage: String,
}

fn load<N: Network>(spec: &PlannerSpec, key: &str, files: &mut Vec<PathBuf>) -> Result<N> {
    let path = spec.weights(key, N::KIND);
    let n = load_weights::<N>(&spec.name, &path, key)?;
    files.push(path);
    Ok(n)
}

impl G2N2Planner {
    /// From a spec (named as its registry entry): the `scorer` network, with or without shape
    /// completion. Options `weights` (the scorer), `encoder` (the autoencoder whose encoder
    /// makes node features) and, with shape completion, `completion`.
    pub fn from_spec(spec: &PlannerSpec, scorer: NetKind, shape_completion: bool) -> Result<G2N2Planner> {
        spec.only(if shape_completion { &["weights", "encoder", "completion"] } else { &["weights", "encoder"] })?;
        let mut files = Vec::new();
        let scorer = match scorer {
            NetKind::G2n2 => Scorer::G2N2(load(spec, "weights", &mut files)?),
            NetKind::G2n2NoMsg => Scorer::NoMsg(load(spec, "weights", &mut files)?),
            NetKind::G2n2Fcn => Scorer::Fcn(load(spec, "weights", &mut files)?),
            NetKind::G2n2Gcn => Scorer::Gcn(load(spec, "weights", &mut files)?),
            other => bail!("planner {}: {other} is not a graph scorer", spec.name),
        };
        let ae: VoxelAutoencoder = load(spec, "encoder", &mut files)?;
        let encoder = SparseEncoder::new(&ae.encoder)?;
        let candidates = if shape_completion { COMPLETED } else { SamplerKind::Uniform.name() };
        let stage = format!("node features: encoder {}, candidates {candidates}", memo::weights_digest(files.last().expect("the encoder was just loaded"))?);
        let completion = if shape_completion { Some(load(spec, "completion", &mut files)?) } else { None };
        Ok(G2N2Planner { name: spec.name.clone(), scorer, encoder, completion, weights: files, stage })
    }

    fn sample(&self, obs: &Observation, instance: usize, k: usize, seed: u64, lap: &mut Lap, times: &mut PlanTimes) -> Result<(Vec<Grasp>, &'static str)> {
        match &self.completion {
            None => {
                let grasps = sample_instance(SamplerKind::Uniform, obs, Sources::NONE, instance, k, seed)?;
                lap.lap(&mut times.sampling);
                Ok((grasps, SamplerKind::Uniform.name()))
            }
            Some(net) => {
                let grid = completed_grid(net, obs, instance)?;
                lap.lap(&mut times.completion);
                let Some(grid) = grid else { return Ok((Vec::new(), COMPLETED)) };
                let grasps = sample_normal(&grid, obs, instance, k, seed);
                lap.lap(&mut times.sampling);
                Ok((grasps, COMPLETED))
            }
        }
    }
}

impl G2N2Planner {
    /// The network batch of `graphs`, its node features from the suite's memo where another
    /// row encoded the same grids (the encoder's time booked as it was measured there).
    fn encoded(&self, graphs: &GraspGraphs, shared: Option<&StageMemo>, lap: &mut Lap, times: &mut PlanTimes) -> Result<GraphBatch> {
        let Some(m) = shared else { return Ok(bridge::encode_graphs(&self.encoder, graphs)?) };
        let grids = bridge::node_grids(graphs);
        let key = grids.iter().fold(KeyBuilder::new(&self.stage), |k, g| k.u32s(&g.occupied)).finish();
        let x = match m.get::<Tensor>(&key) {
            Some((x, seconds)) => {
                times.network += seconds;
                times.reused += seconds;
                (*x).clone()
            }
            None => {
                lap.lap(&mut times.graphs);
                let before = times.network;
                let x = self.encoder.encode(&grids)?;
                lap.lap(&mut times.network);
                let seconds = times.network - before;
                m.put(key, x.clone(), x.elem_count() * 4, seconds);
                x
            }
        };
        Ok(bridge::batch_with_features(x, graphs)?)
    }
}

/// Candidates scored per forward pass at most. One pass over all of a trial's candidates
/// (500 in dense clutter) makes tensors of GBs; chunks stay in the heap and in cache. Every
/// graph is scored on its own, so the chunking does not change a score.
const SCORE_CHUNK: usize = 32;

/// Edges per forward pass at most (a chunk stops at the graph that reaches it). The graph
/// network's activations are `[edges, 512]` (about 10 KB an edge alive at once), and 32 grasp
/// graphs of block-dense hold 4k-17k edges (up to ~30 nodes a graph), more in denser user
/// scenes: the budget bounds a pass at about 200 MB whatever the scene, so a run's memory does
/// not grow with its densest trial (results/bench/memory.md).
const EDGE_BUDGET: usize = 16_384;

impl Planner for G2N2Planner {
    fn name(&self) -> &str {
        &self.name
    }

    fn plan(&self, input: PlanInput<'_>, rng: &mut ChaCha8Rng) -> Result<Vec<Candidate>> {
        let (obs, times) = (input.obs, input.times);
        let mut lap = Lap::start();
        let mut pairs: Vec<(Grasp, usize)> = Vec::new();
        let mut sampler = SamplerKind::Uniform.name();
        for &inst in &obs.target_instances {
            let seed: u64 = rng.gen();
            let (grasps, s) = self.sample(obs, inst, input.config.candidates_per_instance, seed, &mut lap, times)?;
            sampler = s;
            pairs.extend(grasps.into_iter().map(|g| (g, inst)));
        }
        let clouds = SceneClouds::from_observation(obs);
        lap.lap(&mut times.graphs);
        let mut scores = Vec::with_capacity(pairs.len());
        let mut start = 0;
        while start < pairs.len() {
            let graphs = GraspGraphs::build_until(&clouds, &pairs[start..(start + SCORE_CHUNK).min(pairs.len())], EDGE_BUDGET);
            start += graphs.len();
            lap.lap(&mut times.graphs);
            let batch = self.encoded(&graphs, memo::for_stage(input.memo, &self.stage), &mut lap, times)?;
            scores.extend(self.scorer.as_dyn().score_graphs(&batch)?);
            lap.lap(&mut times.network);
        }
        let mut out: Vec<Candidate> = pairs.iter().zip(scores).map(|((g, inst), s)| Candidate { pose: g.pose, width: g.width, score: s as f64, instance: *inst, sampler, collides: None }).collect();
        // Stable: equal scores keep the sampling order.
        out.sort_by(|a, b| b.score.total_cmp(&a.score));
        Ok(out)
    }

    fn config(&self) -> serde_json::Value {
        serde_json::json!({ "sampler": if self.completion.is_some() { COMPLETED } else { "uniform" }, "completion_threshold": 0.5, "collision_check": "none" })
    }

    fn weights(&self) -> Vec<PathBuf> {
        self.weights.clone()
    }

    fn shared_stage(&self) -> Option<&str> {
        Some(&self.stage)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planner::{PlanConfig, PlanInput, PlanTimes};
    use crate::sim::camera::CameraConfig;
    use crate::sim::scenario::Scenario;
    use crate::sim::scene::{test_kinds, Scene, SettleConfig};

    /// The planner's ranking is the network's scores on its candidates: scored here again in
    /// one batch (the planner scores chunks of at most 32 graphs and [`EDGE_BUDGET`] edges),
    /// every score is the same to the bit and the order follows.
    #[test]
    fn the_ranking_is_the_networks_scores_on_the_same_candidates() {
        let planner = G2N2Planner::from_spec(&PlannerSpec::parse("g2n2").unwrap(), NetKind::G2n2, true).unwrap();
        let scene = Scene::build(Scenario::BlockNormal, 11, test_kinds::three(), &SettleConfig::default()).unwrap();
        let (_, obs) = scene.observe(&mut scene.settled_data(), &CameraConfig { width: 160, height: 120, ..Default::default() }).unwrap();
        let mut times = PlanTimes::default();
        let input = PlanInput { obs: &obs, config: PlanConfig { candidates_per_instance: 40 }, privileged: None, times: &mut times, trial: Default::default(), memo: None };
        let ranked = planner.plan(input, &mut crate::rng::stream(5)).unwrap();
        assert!(ranked.len() > SCORE_CHUNK, "{} candidates: too few to span two chunks", ranked.len());
        assert!(times.completion > 0.0 && times.network > 0.0 && times.sampling > 0.0, "{times:?}");
        let pairs: Vec<(Grasp, usize)> = ranked.iter().map(|c| (Grasp { pose: c.pose, width: c.width }, c.instance)).collect();
        let graphs = GraspGraphs::build(&SceneClouds::from_observation(&obs), &pairs);
        let again = planner.scorer.as_dyn().score_graphs(&bridge::encode_graphs(&planner.encoder, &graphs).unwrap()).unwrap();
        for (c, s) in ranked.iter().zip(&again) {
            assert_eq!(c.score, *s as f64, "planner vs network");
        }
        assert!(ranked.windows(2).all(|w| w[0].score >= w[1].score));
    }
}
