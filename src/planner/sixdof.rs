//! `6gn`, the 6-DoF GraspNet-style baseline (Mousavian et al. 2019, as the G2N2 paper runs it).
//! Per visible target instance: its cloud (1,024 points, centred), 100 grasps decoded by the
//! VAE sampler from latents drawn from the prior, each refined by gradient ascent of the
//! evaluator's success probability (10 steps, at most 1 cm a step; the best grasp of each
//! trajectory kept), the opening fitted to the observed cloud, and the GSP planners' collision
//! check (the scene mesh reconstructed from the depth image).
//!
//! Ranking: the collision-free candidates scoring at least 0.8 first, best first; then every
//! other candidate, best first (so the harness executes the best collision-free grasp above
//! the threshold, else the best remaining one, colliding or not).
//!
//! Option `refine=K` refines only the K best (by the evaluator's first score) of each
//! instance's samples; the default refines all of them, as published.
use super::spec::{load_weights, PlannerSpec};
use super::{scene_collider, Candidate, Lap, PlanInput, Planner};
use crate::grasp::{opening_for, Grasp, HandGeometry, WidthFit, MAX_WIDTH};
use crate::nn::graspnet::{grasp_tensors, standard_normal, GraspEvaluator, GraspVae, RefineConfig};
use crate::nn::pointnet::points_tensor;
use crate::perception::cloud::subsample_centred;
use crate::train::examples::CLOUD_POINTS;
use anyhow::{bail, Result};
use candle_core::Device;
use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use std::path::PathBuf;

/// Evaluator score a grasp needs to go first (the public threshold).
pub const THRESHOLD: f64 = 0.8;

/// The planner.
pub struct SixDofPlanner {
    sampler: GraspVae,
    evaluator: GraspEvaluator,
    refine: RefineConfig,
    refine_best: Option<usize>,
    weights: Vec<PathBuf>,
}

impl SixDofPlanner {
    /// From a spec: options `sampler`, `evaluator` (weights) and `refine` (K best refined).
    pub fn from_spec(spec: &PlannerSpec) -> Result<SixDofPlanner> {
        spec.only(&["sampler", "evaluator", "refine"])?;
        let (sp, ep) = (spec.weights("sampler", "6gn-sampler"), spec.weights("evaluator", "6gn-evaluator"));
        let sampler: GraspVae = load_weights(&spec.name, &sp, "6gn-sampler", "sampler")?;
        let evaluator: GraspEvaluator = load_weights(&spec.name, &ep, "6gn-evaluator", "evaluator")?;
        let refine_best = match spec.options.get("refine") {
            None => None,
            Some(v) => match v.parse::<usize>() {
                Ok(k) if k > 0 => Some(k),
                _ => bail!("--planner {}: refine={v} must be a whole number of candidates (at least 1)", spec.name),
            },
        };
        Ok(SixDofPlanner { sampler, evaluator, refine: RefineConfig::default(), refine_best, weights: vec![sp, ep] })
    }
}

impl Planner for SixDofPlanner {
    fn name(&self) -> &str {
        "6gn"
    }

    fn plan(&self, input: PlanInput<'_>, rng: &mut ChaCha8Rng) -> Result<Vec<Candidate>> {
        let (obs, times) = (input.obs, input.times);
        let mut lap = Lap::start();
        let dev = Device::Cpu;
        let hand = HandGeometry::default();
        let k = input.config.candidates_per_instance;
        let mut out = Vec::new();
        for &inst in &obs.target_instances {
            let seed: u64 = rng.gen();
            let Some(cloud) = obs.cloud(inst) else { continue };
            if k == 0 {
                continue;
            }
            let (mean, pts) = subsample_centred(&cloud.points, CLOUD_POINTS, crate::rng::derive(seed, "cloud"));
            let xyz = points_tensor(&vec![pts; k], &dev)?;
            // Latents from the prior, drawn from the trial's stream.
            let z = standard_normal(crate::rng::derive(seed, "latent"), k, self.sampler.latent())?;
            let (r, t) = self.sampler.decode(&xyz, &z)?;
            let (r, t): (Vec<Vec<Vec<f32>>>, Vec<Vec<f32>>) = (r.to_vec3()?, t.to_vec2()?);
            let mut grasps: Vec<([[f32; 3]; 3], [f32; 3])> = r.iter().zip(&t).map(|(r, t)| (std::array::from_fn(|i| [r[i][0], r[i][1], r[i][2]]), [t[0], t[1], t[2]])).collect();
            lap.lap(&mut times.sampling);
            // Which samples to refine: all, or the K best by the evaluator's first score (the
            // others keep that score).
            let (order, mut scores): (Vec<usize>, Vec<f32>) = match self.refine_best {
                None => ((0..k).collect(), vec![0.0; k]),
                Some(best) => {
                    let (rt, tt) = grasp_tensors(&grasps, &dev)?;
                    let s = self.evaluator.scores(&xyz, &rt, &tt)?;
                    let mut ix: Vec<usize> = (0..k).collect();
                    ix.sort_by(|&a, &b| s[b].total_cmp(&s[a]));
                    ix.truncate(best.min(k));
                    (ix, s)
                }
            };
            let chosen: Vec<_> = order.iter().map(|&i| grasps[i]).collect();
            let refined = self.evaluator.refine(&xyz.narrow(0, 0, chosen.len())?, &chosen, &self.refine)?;
            for (j, &i) in order.iter().enumerate() {
                grasps[i] = (refined.rotation[j], refined.translation[j]);
                scores[i] = refined.score[j];
            }
            lap.lap(&mut times.network);
            for (g, s) in grasps.iter().zip(scores) {
                let m = Matrix3::from_fn(|i, j| g.0[i][j] as f64);
                // Re-orthonormalise the decoded rotation (f32 round-off) before it becomes a pose.
                let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix(&m));
                let pose = Isometry3::from_parts(Translation3::new(g.1[0] as f64 + mean[0], g.1[1] as f64 + mean[1], g.1[2] as f64 + mean[2]), rot);
                let local: Vec<Point3<f64>> = cloud.points.iter().map(|p| pose.inverse_transform_point(p)).collect();
                let width = opening_for(&local, &hand, &WidthFit::default()).unwrap_or(MAX_WIDTH);
                out.push(Candidate { pose, width, score: s as f64, instance: inst, sampler: "6gn_vae", collides: None });
            }
            lap.lap(&mut times.graphs);
        }
        if !out.is_empty() {
            let collider = scene_collider(obs)?;
            for c in &mut out {
                c.collides = Some(collider.collides(&hand, &Grasp { pose: c.pose, width: c.width }));
            }
            lap.lap(&mut times.collision);
        }
        let first = |c: &Candidate| !(c.collides == Some(false) && c.score >= THRESHOLD);
        out.sort_by(|a, b| first(a).cmp(&first(b)).then(b.score.total_cmp(&a.score)));
        Ok(out)
    }

    fn config(&self) -> serde_json::Value {
        serde_json::json!({ "sampler": "vae", "refine_steps": self.refine.steps, "max_translation_step": self.refine.max_translation_step, "refine_best": self.refine_best, "threshold": THRESHOLD, "collision_check": "reconstructed mesh (grasp, approach, table)" })
    }

    fn weights(&self) -> Vec<PathBuf> {
        self.weights.clone()
    }
}
