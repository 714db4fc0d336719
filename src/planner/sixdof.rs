//! `6gn`, the 6-DoF GraspNet-style baseline (Mousavian et al. 2019, as the G2N2 paper runs it).
//! Per visible target instance: its cloud (1,024 points, centred), 100 grasps decoded by the
//! VAE sampler from latents drawn from the prior, each refined by gradient ascent of the
//! evaluator's success probability (10 steps, at most 1 cm a step; the best grasp of each
//! trajectory kept), the opening fitted to the observed cloud, and the GSP planners' collision
//! check (the scene mesh reconstructed from the depth image).
//!
//! Ranking: the collision-free candidates scoring at least 0.8 first, best first; then the
//! other collision-free ones, best first; then the colliding ones. So the harness executes the
//! best collision-free grasp above the threshold, else the best collision-free one (an
//! evaluator that never reaches 0.8 still has its collision filter), else the best of all.
//!
//! Option `refine=K` refines only the trial's K best samples (by the evaluator's first score,
//! over every target instance; `refine=0`: none, the ablation that shows what refinement adds;
//! `refine=all`: every sample, as the paper does). The default is [`DEFAULT_REFINE_BEST`], what
//! the published suites run: refinement is 10 forward and backward passes of a 0.77 GFLOP
//! network per grasp, so refining all 100 samples of each of block-dense's ~5 target
//! instances costs ~12 TFLOP a trial on this CPU (see the README).
use super::memo::{self, KeyBuilder};
use super::spec::{load_weights, PlannerSpec};
use super::{scene_collider, Candidate, Lap, PlanInput, Planner};
use crate::grasp::{opening_for, Grasp, HandGeometry, WidthFit, MAX_WIDTH};
use crate::nn::graspnet::CLOUD_POINTS;
use crate::nn::graspnet::{standard_normal, GraspArrays, GraspEvaluator, GraspVae, RefineConfig};
use crate::nn::NetKind;
use crate::perception::cloud::subsample_centred;
use anyhow::{bail, Result};
use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::path::PathBuf;

/// A decoded grasp (rotation rows, translation from the cloud's mean) as a world pose around
/// the cloud's `mean`, its rotation re-orthonormalised first (f32 round-off).
pub fn grasp_pose(g: &GraspArrays, mean: [f64; 3]) -> Isometry3<f64> {
    let m = Matrix3::from_fn(|i, j| g.0[i][j] as f64);
    let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix(&m));
    Isometry3::from_parts(Translation3::new(g.1[0] as f64 + mean[0], g.1[1] as f64 + mean[1], g.1[2] as f64 + mean[2]), rot)
}

/// Evaluator score a grasp needs to go first (the public threshold).
pub const THRESHOLD: f64 = 0.8;

/// Grasps per network pass (see [`GraspVae::decode_on_cloud`]): all 100 samples of an
/// instance at once held 10 GB for two workers.
const CHUNK: usize = 25;

/// Grasps per refinement pass when only the trial's best K are refined (see `plan`).
const REFINE_BATCH: usize = 2;

/// Samples refined per trial unless the spec says otherwise: the trial's best 10 by the
/// first score, what the published suites run (refining every sample took over 8 minutes a
/// block-normal trial on this machine).
pub const DEFAULT_REFINE_BEST: usize = 10;

/// The planner.
pub struct SixDofPlanner {
    sampler: GraspVae,
    evaluator: GraspEvaluator,
    refine: RefineConfig,
    refine_best: Option<usize>,
    weights: Vec<PathBuf>,
    /// The sampling and first scoring, named with both networks' sha256: what every 6gn row
    /// computes alike before refinement ([`super::memo`]).
    stage: String,
}

/// One instance's decoded samples and their first scores.
struct Sampled {
    grasps: Vec<GraspArrays>,
    scores: Vec<f32>,
    /// Seconds decoding, then scoring, when it was computed.
    sampling_s: f64,
    network_s: f64,
}

impl SixDofPlanner {
    /// From a spec: options `sampler`, `evaluator` (weights) and `refine` (the trial's K best
    /// refined, default [`DEFAULT_REFINE_BEST`]; 0: none; `all`: every sample).
    pub fn from_spec(spec: &PlannerSpec) -> Result<SixDofPlanner> {
        spec.only(&["sampler", "evaluator", "refine"])?;
        let (sp, ep) = (spec.weights("sampler", NetKind::SixDofSampler), spec.weights("evaluator", NetKind::SixDofEvaluator));
        let sampler: GraspVae = load_weights(&spec.name, &sp, "sampler")?;
        let evaluator: GraspEvaluator = load_weights(&spec.name, &ep, "evaluator")?;
        // The default is what the published tables ran: the trial's 10 best samples.
        let refine_best = match spec.options.get("refine").map(String::as_str) {
            None => Some(DEFAULT_REFINE_BEST),
            Some("all") => None,
            Some(v) => match v.parse::<usize>() {
                Ok(k) => Some(k),
                Err(_) => bail!("--planner {}: refine={v} must be a whole number of candidates (0: no refinement) or `all`", spec.name),
            },
        };
        let stage = format!("6gn samples and first scores: sampler {}, evaluator {}, chunk {CHUNK}", memo::weights_digest(&sp)?, memo::weights_digest(&ep)?);
        Ok(SixDofPlanner { sampler, evaluator, refine: RefineConfig::default(), refine_best, weights: vec![sp, ep], stage })
    }
}

impl Planner for SixDofPlanner {
    fn name(&self) -> &str {
        "6gn"
    }

    fn plan(&self, input: PlanInput<'_>, rng: &mut ChaCha8Rng) -> Result<Vec<Candidate>> {
        let (obs, times) = (input.obs, input.times);
        let mut lap = Lap::start();
        let hand = HandGeometry::default();
        let k = input.config.candidates_per_instance;
        // Per visible target instance: its cloud (mean, centred points) and its k decoded
        // grasps with the evaluator's first score.
        struct Instance {
            inst: usize,
            mean: [f64; 3],
            points: Vec<[f32; 3]>,
            grasps: Vec<GraspArrays>,
            scores: Vec<f32>,
        }
        let mut instances = Vec::new();
        let shared = memo::for_stage(input.memo, &self.stage);
        for &inst in &obs.target_instances {
            let seed: u64 = rng.gen();
            let Some(cloud) = obs.cloud(inst) else { continue };
            if k == 0 {
                continue;
            }
            let (mean, points) = subsample_centred(&cloud.points, CLOUD_POINTS, crate::rng::derive(seed, "cloud"));
            // Latents from the prior, drawn from the trial's stream.
            let latent_seed = crate::rng::derive(seed, "latent");
            // Keyed only where a suite shares the stage (no hashing for a planner alone).
            let keyed = shared.map(|m| (m, KeyBuilder::new(&self.stage).f32s(points.iter().flatten().copied()).u64(latent_seed).u64(k as u64).finish()));
            let (grasps, scores) = match keyed.as_ref().and_then(|(m, key)| m.get::<Sampled>(key)) {
                Some((done, _)) => {
                    // The other row's result, booked as it was measured there.
                    lap.lap(&mut times.sampling);
                    times.sampling += done.sampling_s;
                    times.network += done.network_s;
                    times.reused += done.sampling_s + done.network_s;
                    (done.grasps.clone(), done.scores.clone())
                }
                None => {
                    let z = standard_normal(latent_seed, k, self.sampler.latent())?;
                    let (t0, n0) = (times.sampling, times.network);
                    let grasps = self.sampler.decode_on_cloud(&points, &z, CHUNK)?;
                    lap.lap(&mut times.sampling);
                    let scores = self.evaluator.scores_on_cloud(&points, &grasps, CHUNK)?;
                    lap.lap(&mut times.network);
                    if let Some((m, key)) = keyed {
                        let (sampling_s, network_s) = (times.sampling - t0, times.network - n0);
                        let bytes = grasps.len() * std::mem::size_of::<GraspArrays>() + scores.len() * 4;
                        m.put(key, Sampled { grasps: grasps.clone(), scores: scores.clone(), sampling_s, network_s }, bytes, sampling_s + network_s);
                    }
                    (grasps, scores)
                }
            };
            instances.push(Instance { inst, mean, points, grasps, scores });
        }
        // Which samples to refine: all, or the trial's K best by the first score (the others
        // keep it); refinement runs per instance on its cloud.
        let mut ranked: Vec<(usize, usize)> = instances.iter().enumerate().flat_map(|(a, i)| (0..i.grasps.len()).map(move |j| (a, j))).collect();
        if let Some(best) = self.refine_best {
            ranked.sort_by(|&(a, i), &(b, j)| instances[b].scores[j].total_cmp(&instances[a].scores[i]).then((a, i).cmp(&(b, j))));
            ranked.truncate(best);
        }
        for (a, inst) in instances.iter_mut().enumerate() {
            let order: Vec<usize> = ranked.iter().filter(|p| p.0 == a).map(|p| p.1).collect();
            if order.is_empty() {
                continue;
            }
            let chosen: Vec<_> = order.iter().map(|&i| inst.grasps[i]).collect();
            // The trial's best K are refined two at a time: how they fall across the instances
            // then no longer sets the size of the backward pass's batch (whose activations are
            // the planner's peak memory). Every grasp's gradient is its own, so the batch does
            // not change a result. Refining every sample keeps the large chunks.
            let batch = if self.refine_best.is_some() { REFINE_BATCH } else { CHUNK };
            let refined = self.evaluator.refine_on_cloud(&inst.points, &chosen, &self.refine, batch)?;
            for (j, &i) in order.iter().enumerate() {
                inst.grasps[i] = (refined.rotation[j], refined.translation[j]);
                inst.scores[i] = refined.score[j];
            }
        }
        lap.lap(&mut times.network);
        let mut out = Vec::new();
        for inst in &instances {
            let cloud = obs.cloud(inst.inst).expect("kept only instances with a cloud");
            for (g, &s) in inst.grasps.iter().zip(&inst.scores) {
                let pose = grasp_pose(g, inst.mean);
                let local: Vec<Point3<f64>> = cloud.points.iter().map(|p| pose.inverse_transform_point(p)).collect();
                let width = opening_for(&local, &hand, &WidthFit::default()).unwrap_or(MAX_WIDTH);
                out.push(Candidate { pose, width, score: s as f64, instance: inst.inst, sampler: "6gn_vae", collides: None });
            }
        }
        lap.lap(&mut times.graphs);
        if !out.is_empty() {
            let collider = scene_collider(obs)?;
            for c in &mut out {
                c.collides = Some(collider.collides(&hand, &Grasp { pose: c.pose, width: c.width }));
            }
            lap.lap(&mut times.collision);
        }
        // Tier 0: collision-free at or above the threshold; 1: other collision-free; 2: the rest.
        let tier = |c: &Candidate| match (c.collides == Some(false), c.score >= THRESHOLD) {
            (true, true) => 0,
            (true, false) => 1,
            (false, _) => 2,
        };
        out.sort_by(|a, b| tier(a).cmp(&tier(b)).then(b.score.total_cmp(&a.score)));
        Ok(out)
    }

    fn config(&self) -> serde_json::Value {
        serde_json::json!({ "sampler": "vae", "refine_steps": self.refine.steps, "max_translation_step": self.refine.max_translation_step, "refine_best": self.refine_best, "threshold": THRESHOLD, "collision_check": "reconstructed mesh (grasp, approach, table)" })
    }

    fn weights(&self) -> Vec<PathBuf> {
        self.weights.clone()
    }

    fn shared_stage(&self) -> Option<&str> {
        Some(&self.stage)
    }
}
