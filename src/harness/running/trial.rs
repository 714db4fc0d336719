//! One trial, start to finish. Stopping rules, in order:
//! 1. build and settle the scene of (scenario, trial seed); draw the target kind;
//! 2. render one observation; the planner returns candidates, best first;
//! 3. the first candidate that IK can reach is executed; none reachable -> `no_grasp`;
//! 4. the outcome comes from the physics at the end of the hold.
//!
//! A simulation failure while settling is returned as a [`crate::sim::error::SimError`] (in
//! the error chain); the runner turns it into a `sim_error` row.
use super::records::TrialRecord;
use super::scene_cache::SceneCache;
use super::split::TrialSeeds;
use crate::math::{pos, quat_wxyz, Pose};
use crate::objects::ObjectKind;
use crate::outcome::Outcome;
use crate::planner::memo::StageMemo;
use crate::planner::{PlanConfig, PlanInput, PlanTimes, Planner, PlannerFailure, Privileged, TrialInfo};
use crate::rng;
use crate::sim::camera::CameraConfig;
use crate::sim::disturbance::{disturbance, lift_cleanliness};
use crate::sim::execute::{ExecConfig, StepObserver};
use crate::sim::rehearsal::Rehearsal;
use crate::sim::scenario::Scenario;
use crate::sim::scene::{Scene, SettleConfig};
use anyhow::{Context, Result};
use mujoco_rs::prelude::MjModel;
use std::sync::Arc;
use std::time::Instant;

/// Everything a trial needs besides its index; shared by all workers.
pub struct TrialContext<'a> {
    /// Scenario.
    pub scenario: Scenario,
    /// Where the trial seeds come from (split and base seed S0).
    pub seeds: TrialSeeds,
    /// The object set.
    pub kinds: &'a [ObjectKind],
    /// The planner.
    pub planner: &'a dyn Planner,
    /// The planner's name in the rows (its own name, or a suite's label).
    pub label: &'a str,
    /// Planner settings.
    pub plan: PlanConfig,
    /// Camera settings.
    pub camera: CameraConfig,
    /// Settling rules.
    pub settle: SettleConfig,
    /// Execution settings.
    pub exec: ExecConfig,
    /// Write every trial's ranked candidates to `DIR/trial_NNNN.csv` (`--save-candidates`).
    pub save_candidates: Option<std::path::PathBuf>,
    /// Settled scenes shared with the other pairs of a suite (None: settle every scene).
    pub scenes: Option<&'a SceneCache>,
    /// Stages the suite's planners share (None: every planner computes its own).
    pub memo: Option<&'a StageMemo>,
}

/// Runs trial `index`.
pub fn run_trial(ctx: &TrialContext<'_>, index: u64) -> Result<TrialRecord> {
    let seed = ctx.seeds.trial(ctx.scenario, index);
    let t0 = Instant::now();
    let scene = match ctx.scenes {
        Some(cache) => cache.scene(ctx.scenario, seed, ctx.kinds, &ctx.settle),
        None => Scene::build(ctx.scenario, seed, ctx.kinds.to_vec(), &ctx.settle),
    }
    .with_context(|| format!("building the scene of trial {index} (seed {seed})"))?;
    let mut rehearsal = Rehearsal::new(&scene, ctx.exec)?;
    let (_, obs) = scene.observe(rehearsal.data_mut(), &ctx.camera)?;
    let settle_ms = t0.elapsed().as_secs_f64() * 1e3;

    let t1 = Instant::now();
    let privileged = ctx.planner.privileged().then_some(Privileged { scene: &scene, exec: &ctx.exec });
    let mut planner_rng = rng::stream(rng::derive(seed, "planner"));
    let mut times = PlanTimes::default();
    let candidates = ctx
        .planner
        .plan(PlanInput { obs: &obs, config: ctx.plan, privileged, times: &mut times, trial: TrialInfo { scenario: ctx.scenario.name(), index, seed }, memo: ctx.memo }, &mut planner_rng)
        // Any planner's error is a failure of this trial (a planner_error row), not of the run.
        .map_err(|e| if e.is::<PlannerFailure>() { e } else { anyhow::Error::new(PlannerFailure(format!("{e:#}"))) })
        .with_context(|| format!("planner '{}' failed on trial {index}", ctx.planner.name()))?;
    let plan_ms = t1.elapsed().as_secs_f64() * 1e3;

    let t2 = Instant::now();
    let mut rec = TrialRecord::new(ctx.scenario.name(), ctx.label, index, seed);
    rec.target_kind = scene.target_kind_name().to_string();
    rec.n_objects = scene.instances.len();
    rec.n_target_instances = scene.target_instances.len();
    rec.visible_targets = scene.target_instances.iter().filter(|&&i| obs.cloud(i).is_some()).count();
    rec.candidates = candidates.len();
    rec.settle_steps = scene.stats.steps;
    rec.scene_at_rest = Some(scene.stats.at_rest as u8);
    rec.still_moving = Some(scene.stats.still_moving.len());
    rec.redrops = Some(scene.stats.redrops);
    rec.settle_rebuilds = Some(scene.stats.rebuilds);
    rec.off_table = Some(scene.stats.off_table.len());
    rec.set_outcome(Outcome::NoGrasp);
    let mut executed = None;
    for (rank, c) in candidates.iter().enumerate() {
        rec.ik_tried += 1;
        if !execute_recorded(&mut rehearsal, &c.pose, c.width, c.instance, &mut rec, &mut |_, _, _| {}) {
            continue;
        }
        executed = Some(rank);
        rec.score = Some(c.score);
        rec.sampler = Some(c.sampler.to_string());
        break;
    }
    if executed.is_none() {
        // Nothing executed: nothing lifted, nothing moved.
        (rec.clean_success, rec.co_lifted) = (Some(0), Some(0));
    }
    // A shared stage's time counts as this planner's, as it was measured when computed.
    rec.plan_ms = plan_ms + times.reused * 1e3;
    rec.plan_reused_ms = Some(times.reused * 1e3);
    let ms = |s: f64| Some(s * 1e3);
    (rec.plan_sampling_ms, rec.plan_completion_ms, rec.plan_graphs_ms, rec.plan_network_ms, rec.plan_collision_ms) =
        (ms(times.sampling), ms(times.completion), ms(times.graphs), ms(times.network), ms(times.collision));
    rec.sim_ms = t2.elapsed().as_secs_f64() * 1e3;
    rec.settle_ms = settle_ms;
    if let Some(dir) = &ctx.save_candidates {
        write_candidates(&dir.join(format!("trial_{index:04}.csv")), &candidates, rec.ik_tried, executed)?;
    }
    Ok(rec)
}

/// Plans the grasp (`pose`, opening `width`, aimed at `instance`) with IK and, when it is
/// reachable, executes it from the settled state and writes into `rec` what a trial records
/// of it: the grasp, the outcome, the held object, the arm's fidelity and the bystanders'
/// disturbance. False, with `rec` untouched, when IK cannot reach it. Trials and replays
/// both execute through here, so a replay repeats the trial's execution exactly.
pub fn execute_recorded(rehearsal: &mut Rehearsal<'_>, pose: &Pose, width: f64, instance: usize, rec: &mut TrialRecord, observer: &mut StepObserver<'_, Arc<MjModel>>) -> bool {
    let Some(plan) = rehearsal.plan(pose) else { return false };
    let e = rehearsal.execute_observed(&plan, width, observer);
    let scene = rehearsal.scene();
    let (p, q) = (pos(pose), quat_wxyz(pose));
    rec.chosen_instance = Some(instance);
    (rec.x, rec.y, rec.z) = (Some(p[0]), Some(p[1]), Some(p[2]));
    (rec.qw, rec.qx, rec.qy, rec.qz) = (Some(q[0]), Some(q[1]), Some(q[2]), Some(q[3]));
    rec.width = Some(width);
    rec.set_outcome(e.outcome);
    rec.held_instance = e.held_instance;
    rec.exec_steps = e.steps;
    let eq = quat_wxyz(&plan.tcp);
    (rec.exec_qw, rec.exec_qx, rec.exec_qy, rec.exec_qz) = (Some(eq[0]), Some(eq[1]), Some(eq[2]), Some(eq[3]));
    let d = e.diagnostics;
    rec.tcp_error_mm = d.tcp_error_m.map(|m| m * 1e3);
    rec.tcp_error_deg = d.tcp_error_rad.map(f64::to_degrees);
    rec.arrived = d.arrived.map(u8::from);
    rec.peak_torque_ratio = Some(d.peak_torque_ratio);
    rec.peak_force_n = Some(d.peak_force_n);
    rec.peak_load_ratio = Some(d.peak_load_ratio);
    rec.peak_finger_speed = Some(d.peak_finger_speed());
    rec.finger_speed_by_phase = Some(d.finger_speeds_text());
    rec.reflex_phase = d.reflex.map(|t| t.phase.name().to_string());
    rec.reflex_axis = d.reflex.map(|t| t.axis.to_string());
    rec.reflex_value = d.reflex.map(|t| t.value);
    let after: Vec<_> = (0..scene.instances.len()).map(|i| scene.layout.object_pose(rehearsal.data(), i)).collect();
    let mut exclude: Vec<usize> = scene.stats.off_table.clone();
    exclude.extend([Some(instance), e.held_instance].into_iter().flatten());
    let moved = disturbance(&scene.rest_poses, &after, &exclude);
    (rec.disturb_mean_mm, rec.disturb_max_mm, rec.disturb_moved) = (Some(moved.mean * 1e3), Some(moved.max * 1e3), Some(moved.moved));
    let lift = lift_cleanliness(&scene.rest_poses, &after, e.held_instance, &scene.stats.off_table);
    rec.co_lifted = Some(lift.co_lifted as u8);
    rec.clean_success = Some((e.outcome == Outcome::Success && lift.clean()) as u8);
    true
}

/// One trial's candidates as the planner ranked them: rank, instance, sampler, score, the
/// planner's collision verdict, whether IK could not reach it (for those tried before the
/// executed one), whether it was executed, and the grasp.
fn write_candidates(path: &std::path::Path, candidates: &[crate::planner::Candidate], tried: usize, executed: Option<usize>) -> Result<()> {
    use std::fmt::Write as _;
    let mut s = String::from("rank,instance,sampler,score,collides,ik_unreachable,executed,x,y,z,qw,qx,qy,qz,width\n");
    for (rank, c) in candidates.iter().enumerate() {
        let (p, q) = (pos(&c.pose), quat_wxyz(&c.pose));
        let unreachable = if rank < tried && Some(rank) != executed {
            "1"
        } else if rank < tried {
            "0"
        } else {
            ""
        };
        let collides = c.collides.map(|b| (b as u8).to_string()).unwrap_or_default();
        let _ = writeln!(
            s,
            "{rank},{},{},{},{collides},{unreachable},{},{},{},{},{},{},{},{},{}",
            c.instance,
            c.sampler,
            c.score,
            (Some(rank) == executed) as u8,
            p[0],
            p[1],
            p[2],
            q[0],
            q[1],
            q[2],
            q[3],
            c.width
        );
    }
    crate::report::write_atomic(path, s.as_bytes())?;
    Ok(())
}
