//! `clutterbench evaluate-6gn`: the trained 6gn networks on held-out arrangements (the
//! validation side of the training split):
//! - the evaluator's ROC-AUC, accuracy and precision on every held-out attempt;
//! - the sampler's coverage: the share of held-out successful grasps within 1 cm and 15
//!   degrees (either finger order) of at least one of `samples` grasps drawn from the prior
//!   on their cloud (the public paper's coverage measure), on the first `max_clouds` clouds;
//! - refinement: the evaluator's mean success probability of sampled grasps before and after
//!   refinement (the kept grasp of each trajectory), on the first `refine_clouds` clouds;
//! - refinement in the physics: the first `execute` samples of each refined cloud executed
//!   with the arm in their arrangement's recorded settled state, as sampled and as refined
//!   (the hand fully open, the trial's success rule; no collision check), and the exact
//!   McNemar p of the paired outcomes. The evaluator's own scores always rise under its
//!   gradient; only the physics says whether the grasps got better.
use super::examples::{self, DatasetFiles, Needs};
use super::metrics::{evaluate as metrics_of, Metrics};
use super::sixdof::{grasp_items, EvaluatorTask, GraspItem};
use super::split::is_validation;
use super::tasks::Classifier;
use crate::dataset::arrangement::World;
use crate::nn::graspnet::{standard_normal, GraspArrays, GraspEvaluator, GraspVae, RefineConfig};
use crate::nn::{checkpoint, NetKind};
use crate::objects::ObjectKind;
use crate::report::stats::median;
use anyhow::{bail, Context, Result};
use candle_core::Device;
use std::fmt::Write as _;
use std::path::PathBuf;

/// Where `evaluate-6gn` writes its metrics by default.
pub const DEFAULT_OUT: &str = "results/training/6gn-heldout.csv";
/// By default: grasps sampled per held-out cloud, clouds sampled for coverage, clouds whose
/// samples are refined.
pub const DEFAULT_SAMPLES: usize = 100;
/// See [`DEFAULT_SAMPLES`].
pub const DEFAULT_MAX_CLOUDS: usize = 100;
/// See [`DEFAULT_SAMPLES`].
pub const DEFAULT_REFINE_CLOUDS: usize = 10;
/// Samples of each refined cloud executed before and after refinement, by default.
pub const DEFAULT_EXECUTE: usize = 10;

/// Distance within which a sample covers a grasp, metres.
pub const COVER_DISTANCE: f64 = 0.01;
/// Angle within which a sample covers a grasp, degrees.
pub const COVER_ANGLE_DEG: f64 = 15.0;
/// Grasps per network pass (see [`GraspVae::decode_on_cloud`]).
const BATCH: usize = 16;

/// An evaluation request.
pub struct SixDofEvalRequest<'a> {
    /// Dataset folders (their held-out arrangements are pooled).
    pub data: Vec<PathBuf>,
    /// Sampler weights.
    pub sampler: PathBuf,
    /// Evaluator weights.
    pub evaluator: PathBuf,
    /// Split seed and validation share (as in training).
    pub split_seed: u64,
    /// Validation share.
    pub val_fraction: f64,
    /// Samples drawn per cloud for coverage and refinement.
    pub samples: usize,
    /// Clouds sampled for coverage (the first ones with a successful attempt, in dataset order).
    pub max_clouds: usize,
    /// Clouds whose samples are refined (refinement costs 10 forward and backward passes).
    pub refine_clouds: usize,
    /// Samples of each refined cloud executed before and after refinement (0: none).
    pub execute: usize,
    /// Worker threads for regeneration.
    pub jobs: usize,
    /// The training blocks.
    pub blocks: &'a [ObjectKind],
    /// The world the dataset was collected in.
    pub world: World,
}

/// What the evaluation found.
#[derive(Clone, Debug)]
pub struct SixDofEval {
    /// The evaluator on every held-out attempt (threshold 0.5).
    pub evaluator: Metrics,
    /// Held-out clouds with at least one successful attempt.
    pub clouds: usize,
    /// Their successful attempts.
    pub positives: usize,
    /// Of those, covered by a sample.
    pub covered: usize,
    /// Median over those of the nearest sample's translation distance, metres.
    pub median_nearest_m: f64,
    /// Median over those of the nearest sample's rotation angle (either finger order), degrees.
    pub median_nearest_deg: f64,
    /// Mean over clouds of the samples' RMS distance from their mean position, metres.
    pub mean_spread_m: f64,
    /// The same of the held-out successful grasps (clouds with two or more): how spread the
    /// sampler should be.
    pub success_spread_m: f64,
    /// Mean over clouds of the mean angle between two samples (either finger order), degrees:
    /// the samples' spread in rotation, where grasps on one block differ most.
    pub rotation_spread_deg: f64,
    /// The same of the held-out successful grasps (clouds with two or more).
    pub success_rotation_spread_deg: f64,
    /// The encoder's KL to the prior per latent dimension, mean over the held-out successful
    /// grasps of the coverage clouds, nats: how much the latent says about the grasp (near 0:
    /// a collapsed sampler, whose decoder cannot depend on z).
    pub posterior_kl: Vec<f64>,
    /// Clouds refined, and the grasps refined on them.
    pub refined_clouds: usize,
    /// Grasps refined.
    pub refined: usize,
    /// Mean success probability of the samples before refinement.
    pub mean_before: f64,
    /// Mean success probability of the kept grasps.
    pub mean_after: f64,
    /// Share of refined grasps whose score rose.
    pub improved: f64,
    /// Largest translation step refinement took, metres.
    pub largest_step: f64,
    /// Refinement in the physics: grasps executed (each as sampled and as refined).
    pub executed: usize,
    /// Successes as sampled, and as refined.
    pub success_before: usize,
    /// See [`SixDofEval::success_before`].
    pub success_after: usize,
    /// Grasps the arm could not reach as sampled, and as refined (failures).
    pub unreachable_before: usize,
    /// See [`SixDofEval::unreachable_before`].
    pub unreachable_after: usize,
    /// Pairs that succeeded only as sampled, and only as refined.
    pub only_before: usize,
    /// See [`SixDofEval::only_before`].
    pub only_after: usize,
}

/// Grasp `g` of a cloud whose mean is `mean` executed in `rehearsal` with the hand fully
/// open: (reached, succeeded).
fn execute_grasp(rehearsal: &mut crate::sim::rehearsal::Rehearsal<'_>, g: &GraspArrays, mean: [f64; 3]) -> (bool, bool) {
    match rehearsal.plan(&crate::planner::grasp_pose(g, mean)) {
        None => (false, false),
        Some(plan) => (true, rehearsal.execute(&plan, crate::grasp::MAX_WIDTH).outcome == crate::outcome::Outcome::Success),
    }
}

/// Rotation angle between two rotations, radians.
fn angle_between(a: &[[f32; 3]; 3], b: &[[f32; 3]; 3]) -> f64 {
    // trace(a^T b) = sum of the element-wise products.
    let tr: f64 = (0..3).flat_map(|i| (0..3).map(move |j| (i, j))).map(|(i, j)| a[i][j] as f64 * b[i][j] as f64).sum();
    ((tr - 1.0) / 2.0).clamp(-1.0, 1.0).acos()
}

/// `g` with its fingers swapped: turned by pi about its approach (z) axis.
fn flipped(r: &[[f32; 3]; 3]) -> [[f32; 3]; 3] {
    std::array::from_fn(|i| [-r[i][0], -r[i][1], r[i][2]])
}

/// Distance between two grasps' positions, metres.
fn distance(a: &GraspArrays, b: &GraspArrays) -> f64 {
    (0..3).map(|k| (a.1[k] - b.1[k]) as f64).map(|x| x * x).sum::<f64>().sqrt()
}

/// Rotation angle between two grasps, the nearer finger order, radians.
fn angle_either_order(a: &[[f32; 3]; 3], b: &[[f32; 3]; 3]) -> f64 {
    angle_between(a, b).min(angle_between(&flipped(a), b))
}

/// Whether `sample` covers `grasp` (1 cm, 15 degrees, either finger order).
pub fn covers(sample: &GraspArrays, grasp: &GraspArrays) -> bool {
    distance(sample, grasp) <= COVER_DISTANCE && angle_either_order(&sample.0, &grasp.0) <= COVER_ANGLE_DEG.to_radians()
}

/// Mean of `v` (NaN when empty).
fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

/// RMS distance of the grasps' positions from their mean, metres.
fn position_spread(g: &[GraspArrays]) -> f64 {
    let c: [f64; 3] = std::array::from_fn(|k| g.iter().map(|s| s.1[k] as f64).sum::<f64>() / g.len() as f64);
    (g.iter().map(|s| (0..3).map(|k| (s.1[k] as f64 - c[k]).powi(2)).sum::<f64>()).sum::<f64>() / g.len() as f64).sqrt()
}

/// Mean angle between two of the grasps (either finger order), degrees; None for fewer than 2.
fn mean_pair_angle_deg(g: &[GraspArrays]) -> Option<f64> {
    let angles: Vec<f64> = (0..g.len()).flat_map(|i| (i + 1..g.len()).map(move |j| (i, j))).map(|(i, j)| angle_either_order(&g[i].0, &g[j].0).to_degrees()).collect();
    (!angles.is_empty()).then(|| mean(&angles))
}

/// Runs the evaluation; writes nothing.
pub fn run(req: &SixDofEvalRequest<'_>) -> Result<SixDofEval> {
    let dev = Device::Cpu;
    let load_err = |p: &PathBuf, net: NetKind| format!("loading {} (make it with `clutterbench train {net}`)", p.display());
    let sampler = checkpoint::load_frozen::<GraspVae>(&req.sampler, &dev).with_context(|| load_err(&req.sampler, NetKind::SixDofSampler))?.0;
    let evaluator = checkpoint::load_frozen::<GraspEvaluator>(&req.evaluator, &dev).with_context(|| load_err(&req.evaluator, NetKind::SixDofEvaluator))?.0;
    let (mut clouds, mut items): (Vec<examples::CloudExample>, Vec<GraspItem>) = (Vec::new(), Vec::new());
    // Each cloud's folder, to rebuild its arrangement for execution.
    let (mut folders, mut folder_of): (Vec<DatasetFiles>, Vec<usize>) = (Vec::new(), Vec::new());
    for dir in &req.data {
        let mut files = DatasetFiles::read(dir, &req.world)?;
        files.arrangements.retain(|a| is_validation(req.split_seed, a.index, req.val_fraction));
        if files.arrangements.is_empty() {
            bail!("{} has no held-out arrangement under this split; collect more", dir.display());
        }
        let ex = examples::regenerate(&files, &req.world, req.blocks, Needs { graphs: false, objects: false, clouds: true }, None, req.jobs)?;
        items.extend(grasp_items(&files.candidates, &ex.clouds, clouds.len()));
        folder_of.extend(std::iter::repeat_n(folders.len(), ex.clouds.len()));
        clouds.extend(ex.clouds);
        folders.push(files);
    }
    // The evaluator on every held-out attempt, batched as in training.
    let task = EvaluatorTask { net: &evaluator, items: &items, clouds: &clouds };
    let mut scores = Vec::with_capacity(items.len());
    for start in (0..items.len()).step_by(BATCH) {
        let idx: Vec<usize> = (start..(start + BATCH).min(items.len())).collect();
        scores.extend(candle_nn::ops::sigmoid(&task.logits(&idx)?)?.to_vec1::<f32>()?);
    }
    let labels: Vec<u8> = items.iter().map(|g| g.label).collect();
    let mut out = SixDofEval {
        evaluator: metrics_of(&scores, &labels, 0.5),
        clouds: 0,
        positives: 0,
        covered: 0,
        median_nearest_m: f64::NAN,
        median_nearest_deg: f64::NAN,
        mean_spread_m: f64::NAN,
        success_spread_m: f64::NAN,
        rotation_spread_deg: f64::NAN,
        success_rotation_spread_deg: f64::NAN,
        posterior_kl: vec![0.0; sampler.latent()],
        refined_clouds: 0,
        refined: 0,
        mean_before: 0.0,
        mean_after: 0.0,
        improved: 0.0,
        largest_step: 0.0,
        executed: 0,
        success_before: 0,
        success_after: 0,
        unreachable_before: 0,
        unreachable_after: 0,
        only_before: 0,
        only_after: 0,
    };
    // Coverage and refinement per cloud with a successful attempt.
    let (mut before, mut after, mut up) = (0.0, 0.0, 0usize);
    let (mut nearest_m, mut nearest_deg, mut spread_m) = (Vec::new(), Vec::new(), Vec::new());
    let (mut win_spread_m, mut spread_deg, mut win_spread_deg) = (Vec::new(), Vec::new(), Vec::new());
    for (ci, cloud) in clouds.iter().enumerate() {
        let wins: Vec<_> = items.iter().filter(|g| g.cloud == ci && g.label == 1).map(|g| (g.rotation, g.translation)).collect();
        if wins.is_empty() || req.samples == 0 || out.clouds == req.max_clouds {
            continue;
        }
        let seed = crate::rng::derive_index(crate::rng::derive(req.split_seed, "6gn-coverage"), ci as u64);
        let z = standard_normal(seed, req.samples, sampler.latent())?;
        let samples = sampler.decode_on_cloud(&cloud.points, &z, BATCH)?;
        out.clouds += 1;
        out.positives += wins.len();
        for (acc, k) in out.posterior_kl.iter_mut().zip(sampler.posterior_kl_on_cloud(&cloud.points, &wins, BATCH)?) {
            *acc += k;
        }
        out.covered += wins.iter().filter(|w| samples.iter().any(|s| covers(s, w))).count();
        // How near the samples come, apart from the 1 cm / 15 degree verdict, and how spread
        // they are (a sampler that ignores its latent gives one grasp 100 times).
        for w in &wins {
            nearest_m.push(samples.iter().map(|s| distance(s, w)).fold(f64::INFINITY, f64::min));
            nearest_deg.push(samples.iter().map(|s| angle_either_order(&s.0, &w.0).to_degrees()).fold(f64::INFINITY, f64::min));
        }
        spread_m.push(position_spread(&samples));
        spread_deg.extend(mean_pair_angle_deg(&samples));
        if wins.len() >= 2 {
            win_spread_m.push(position_spread(&wins));
            win_spread_deg.extend(mean_pair_angle_deg(&wins));
        }
        if out.refined_clouds < req.refine_clouds {
            out.refined_clouds += 1;
            out.refined += samples.len();
            let refined = evaluator.refine_on_cloud(&cloud.points, &samples, &RefineConfig::default(), BATCH)?;
            before += refined.start_score.iter().map(|&s| s as f64).sum::<f64>();
            after += refined.score.iter().map(|&s| s as f64).sum::<f64>();
            up += refined.score.iter().zip(&refined.start_score).filter(|(a, b)| a > b).count();
            out.largest_step = out.largest_step.max(refined.largest_step as f64);
            if req.execute > 0 {
                let files = &folders[folder_of[ci]];
                let record = files.arrangements.iter().find(|a| a.index == cloud.arrangement).context("a held-out cloud's arrangement record")?;
                let (scene, _) = crate::dataset::collect::rebuild(&files.manifest.collect, &req.world, req.blocks, record)?;
                let mut rehearsal = crate::sim::rehearsal::Rehearsal::new(&scene, req.world.exec)?;
                for k in 0..req.execute.min(samples.len()) {
                    let after = (refined.rotation[k], refined.translation[k]);
                    let (reach_b, win_b) = execute_grasp(&mut rehearsal, &samples[k], cloud.mean);
                    let (reach_a, win_a) = execute_grasp(&mut rehearsal, &after, cloud.mean);
                    out.executed += 1;
                    out.success_before += win_b as usize;
                    out.success_after += win_a as usize;
                    out.unreachable_before += !reach_b as usize;
                    out.unreachable_after += !reach_a as usize;
                    out.only_before += (win_b && !win_a) as usize;
                    out.only_after += (win_a && !win_b) as usize;
                }
            }
        }
    }
    for k in &mut out.posterior_kl {
        *k /= out.positives.max(1) as f64;
    }
    out.median_nearest_m = median(nearest_m).unwrap_or(f64::NAN);
    out.median_nearest_deg = median(nearest_deg).unwrap_or(f64::NAN);
    (out.mean_spread_m, out.success_spread_m) = (mean(&spread_m), mean(&win_spread_m));
    (out.rotation_spread_deg, out.success_rotation_spread_deg) = (mean(&spread_deg), mean(&win_spread_deg));
    if out.refined > 0 {
        let n = out.refined as f64;
        (out.mean_before, out.mean_after, out.improved) = (before / n, after / n, up as f64 / n);
    }
    Ok(out)
}

/// The result as CSV, one metric a row.
pub fn csv(e: &SixDofEval) -> String {
    let m = &e.evaluator;
    let f = |x: Option<f64>| x.map(|v| format!("{v:.4}")).unwrap_or_default();
    let mut s = String::from("metric,value\n");
    let _ = writeln!(
        s,
        "evaluator_attempts,{}\nevaluator_positives,{}\nevaluator_auc,{}\nevaluator_accuracy,{:.4}\nevaluator_precision,{}\nevaluator_recall,{}",
        m.n,
        m.positives,
        f(m.auc),
        m.accuracy,
        f(m.precision),
        f(m.recall)
    );
    let share = if e.positives > 0 { e.covered as f64 / e.positives as f64 } else { f64::NAN };
    let _ = writeln!(s, "coverage_clouds,{}\ncoverage_positives,{}\ncoverage_covered,{}\ncoverage,{share:.4}", e.clouds, e.positives, e.covered);
    let _ = writeln!(
        s,
        "nearest_sample_median_m,{:.4}\nnearest_sample_median_deg,{:.2}\nsample_spread_mean_m,{:.4}\nsuccess_spread_mean_m,{:.4}",
        e.median_nearest_m, e.median_nearest_deg, e.mean_spread_m, e.success_spread_m
    );
    let _ = writeln!(s, "sample_rotation_spread_deg,{:.2}\nsuccess_rotation_spread_deg,{:.2}", e.rotation_spread_deg, e.success_rotation_spread_deg);
    for (d, k) in e.posterior_kl.iter().enumerate() {
        let _ = writeln!(s, "posterior_kl_dim{d}_nats,{k:.4}");
    }
    let _ = writeln!(
        s,
        "refine_clouds,{}\nrefine_grasps,{}\nrefine_mean_before,{:.6}\nrefine_mean_after,{:.6}\nrefine_improved_share,{:.4}\nrefine_largest_step_m,{:.5}",
        e.refined_clouds, e.refined, e.mean_before, e.mean_after, e.improved, e.largest_step
    );
    let p = crate::report::stats::mcnemar_exact(e.only_before as u64, e.only_after as u64);
    let _ = writeln!(
        s,
        "executed_grasps,{}\nexecuted_success_before,{}\nexecuted_success_after,{}\nexecuted_unreachable_before,{}\nexecuted_unreachable_after,{}\nexecuted_only_before,{}\nexecuted_only_after,{}\nexecuted_mcnemar_p,{p:.4}",
        e.executed, e.success_before, e.success_after, e.unreachable_before, e.unreachable_after, e.only_before, e.only_after
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coverage_takes_distance_angle_and_the_finger_swap() {
        let eye = [[1f32, 0., 0.], [0., 1., 0.], [0., 0., 1.]];
        let g = (eye, [0f32, 0., 0.]);
        assert!(covers(&(eye, [0.009, 0., 0.]), &g));
        assert!(!covers(&(eye, [0.011, 0., 0.]), &g), "too far");
        let turn = |deg: f32| {
            let (c, s) = (deg.to_radians().cos(), deg.to_radians().sin());
            [[c, -s, 0.], [s, c, 0.], [0., 0., 1.]]
        };
        assert!(covers(&(turn(14.0), [0.; 3]), &g));
        assert!(!covers(&(turn(16.0), [0.; 3]), &g), "turned too far");
        assert!(covers(&(turn(180.0), [0.; 3]), &g), "the fingers swapped: the same grasp");
        assert!(covers(&(turn(170.0), [0.; 3]), &g));
        assert!(!covers(&(turn(90.0), [0.; 3]), &g));
    }

    #[test]
    fn spreads_measure_positions_and_rotations_up_to_the_finger_swap() {
        let turn = |deg: f32| {
            let (c, s) = (deg.to_radians().cos(), deg.to_radians().sin());
            [[c, -s, 0.], [s, c, 0.], [0., 0., 1.]]
        };
        let same = [(turn(0.0), [0.01f32, 0., 0.]), (turn(180.0), [-0.01, 0., 0.])];
        assert!((position_spread(&same) - 0.01).abs() < 1e-9);
        assert!(mean_pair_angle_deg(&same).unwrap().abs() < 1e-3, "fingers swapped: no rotation spread");
        // Pairs at 90, 30 and 60 degrees (120 is 60 with the fingers swapped).
        let three = [(turn(0.0), [0.; 3]), (turn(90.0), [0.; 3]), (turn(120.0), [0.; 3])];
        assert!((mean_pair_angle_deg(&three).unwrap() - 60.0).abs() < 1e-3);
        assert_eq!(mean_pair_angle_deg(&three[..1]), None);
    }
}
