//! Grasp execution with the simulated arm: IK from the ready pose, move to a pre-grasp pose
//! 10 cm back along the approach axis, approach in a straight line, wait until the TCP has
//! arrived, close at the hand's own speed with the squeeze force, lift, hold; then judge the
//! outcome from the physics alone. Throughout, the collision reflex ([`super::reflex`])
//! watches the external load on the arm and ends the trial as `collision` when it trips.
use super::ik::ArmIk;
use super::reflex::{external_load, ExternalLoad, LoadAxis, ReflexConfig};
use super::step_profile::{self, StepProfile};
use super::world::{Layout, FINGER_COMMAND_SPEED, FINGER_MAX, FINGER_POSITION_GAIN, FINGER_SPEED, READY_Q};
use geometry::math::Pose;
use geometry::outcome::Outcome;
use mujoco_rs::prelude::*;
use mujoco_rs::wrappers::mj_model::traits::ModelType;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::time::Instant;

/// Phase durations, distances and tolerances.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExecConfig {
    /// Pre-grasp stand-off along the approach axis, metres.
    pub pregrasp_distance: f64,
    /// Lift height commanded for the TCP, metres. Above the success threshold so that a
    /// held object that sags a few millimetres in the fingers still clears it.
    pub lift_height: f64,
    /// Success threshold: target rise above its rest height, metres.
    pub success_height: f64,
    /// Extra opening beyond the planned width, metres (total).
    pub open_margin: f64,
    /// Seconds for ready -> pre-grasp (joint space).
    pub t_move: f64,
    /// Seconds for the straight-line approach.
    pub t_approach: f64,
    /// Arrival tolerance at the pre-grasp and at the grasp: TCP position error, metres.
    pub arrive_pos_tol: f64,
    /// Arrival tolerance: TCP orientation error, radians.
    pub arrive_rot_tol: f64,
    /// Longest wait for arrival at each of the pre-grasp and the grasp, seconds; closing
    /// starts anyway after it (the record says the arm did not arrive).
    pub t_arrive_max: f64,
    /// Longest closing, seconds (the fingers stop earlier when they stall on an object or
    /// close completely; at 0.05 m/s a full stroke takes 0.8 s).
    pub t_close_max: f64,
    /// Fingers count as stalled below this speed, m/s.
    pub stall_speed: f64,
    /// Seconds to lift.
    pub t_lift: f64,
    /// Seconds to hold before judging.
    pub t_hold: f64,
    /// Waypoints on each straight-line segment.
    pub line_waypoints: usize,
    /// Stop after closing when no target is between both fingers (the trial cannot succeed);
    /// for rehearsals only: the outcome is then `empty` even if a non-target would be lifted.
    pub stop_when_hopeless: bool,
    /// The collision reflex (on by default, as on the real robot).
    #[serde(default)]
    pub reflex: ReflexConfig,
    /// MuJoCo's sleeping during the execution (objects at rest are not simulated until
    /// something touches them). Off: the published setting; the speed issue's sleeping study
    /// turns it on. Left out of records when off, so they read as before it existed.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub sleep: bool,
}

impl Default for ExecConfig {
    fn default() -> Self {
        ExecConfig {
            pregrasp_distance: 0.10,
            lift_height: 0.20,
            success_height: 0.15,
            open_margin: 0.01,
            t_move: 1.0,
            t_approach: 0.6,
            arrive_pos_tol: 0.002,
            arrive_rot_tol: 2f64.to_radians(),
            t_arrive_max: 0.5,
            t_close_max: 1.2,
            stall_speed: 0.002,
            t_lift: 1.0,
            t_hold: 0.5,
            line_waypoints: 6,
            stop_when_hopeless: false,
            reflex: ReflexConfig::default(),
            sleep: false,
        }
    }
}

/// The joint-space plan for one grasp.
#[derive(Clone, Debug)]
pub struct ArmPlan {
    /// Pre-grasp configuration.
    pub pregrasp: [f64; 7],
    /// Approach waypoints, ending at the grasp configuration.
    pub approach: Vec<[f64; 7]>,
    /// Lift waypoints.
    pub lift: Vec<[f64; 7]>,
    /// The TCP pose planned (the grasp, or its 180-degree roll twin, whichever IK preferred).
    pub tcp: Pose,
}

/// What happened in one execution.
#[derive(Clone, Debug, Serialize)]
pub struct Execution {
    /// Outcome.
    pub outcome: Outcome,
    /// The instance held at the end (target or not), if any.
    pub held_instance: Option<usize>,
    /// Simulation steps taken.
    pub steps: usize,
    /// What the execution measured about itself.
    pub diagnostics: ExecDiagnostics,
}

impl Execution {
    /// The record of a pose IK cannot reach: `ik_failed`, no step taken.
    pub fn unreachable() -> Execution {
        Execution { outcome: Outcome::IkFailed, held_instance: None, steps: 0, diagnostics: ExecDiagnostics::default() }
    }
}

pub use crate::phase::Phase;

impl fmt::Display for Phase {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Where and how the collision reflex tripped.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ReflexTrip {
    /// The phase it tripped in.
    pub phase: Phase,
    /// The quantity that crossed its threshold (the one furthest past it).
    pub axis: LoadAxis,
    /// Its value, Nm or N (signed).
    pub value: f64,
    /// |value| / threshold (above 1).
    pub ratio: f64,
}

/// Fidelity measurements of one execution (for records and the fidelity tests).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ExecDiagnostics {
    /// TCP position error (actual vs planned grasp) when closing started, metres.
    pub tcp_error_m: Option<f64>,
    /// TCP orientation error when closing started, radians.
    pub tcp_error_rad: Option<f64>,
    /// The arm reached the pre-grasp and the grasp within tolerance before closing.
    pub arrived: Option<bool>,
    /// Fastest finger speed in each phase ([`Phase::ALL`] order), m/s.
    pub finger_speed_by_phase: [f64; 7],
    /// The last phase the execution entered.
    pub last_phase: Phase,
    /// Largest |external joint torque| / threshold over the arm joints and the execution.
    pub peak_torque_ratio: f64,
    /// Largest estimated end-effector force over the execution, N.
    pub peak_force_n: f64,
    /// Largest load / threshold over every monitored quantity (joints and end-effector
    /// wrench); above 1 the reflex trips (when enabled).
    pub peak_load_ratio: f64,
    /// The reflex's trip, when it ended the execution.
    pub reflex: Option<ReflexTrip>,
    /// Finger speed at the first pad-object contact while closing, m/s.
    pub contact_finger_speed: Option<f64>,
    /// Deepest pad-object penetration over the execution, metres.
    pub max_pad_penetration: f64,
}

impl ExecDiagnostics {
    /// The fastest finger speed over every phase, m/s.
    pub fn peak_finger_speed(&self) -> f64 {
        self.finger_speed_by_phase.into_iter().fold(0.0, f64::max)
    }

    /// The fastest finger speed while closing, m/s (from qvel).
    pub fn max_finger_speed(&self) -> f64 {
        self.finger_speed_by_phase[Phase::Close.index()]
    }

    /// The per-phase finger speed maxima as `move=0.0490;...` (m/s, 4 decimals), up to the
    /// last phase the execution reached.
    pub fn finger_speeds_text(&self) -> String {
        let reached = self.last_phase.index();
        Phase::ALL[..=reached].iter().map(|p| format!("{}={:.4}", p.name(), self.finger_speed_by_phase[p.index()])).collect::<Vec<_>>().join(";")
    }
}

/// Per-step bookkeeping for [`ExecDiagnostics`], and the reflex's watch.
/// The phase now is `diag.last_phase`.
struct Monitor {
    diag: ExecDiagnostics,
    reflex: ReflexConfig,
    /// The external loads of the last steps (the reflex's averaging window).
    recent: LoadWindow,
}

impl Monitor {
    /// Records this step; returns the reflex's trip when it stops the arm now.
    fn observe<M: ModelType>(&mut self, data: &MjData<M>, layout: &Layout) -> Option<ReflexTrip> {
        let mut pad_contact = false;
        for c in data.contact() {
            let (g1, g2) = (c.geom1 as usize, c.geom2 as usize);
            let pad = layout.finger_geoms.contains(&g1) || layout.finger_geoms.contains(&g2);
            if pad && (layout.geom_instance[g1] >= 0 || layout.geom_instance[g2] >= 0) {
                pad_contact = true;
                self.diag.max_pad_penetration = self.diag.max_pad_penetration.max(-c.dist);
            }
        }
        let phase = self.diag.last_phase;
        let v = layout.finger_speed(data);
        let peak = &mut self.diag.finger_speed_by_phase[phase.index()];
        *peak = peak.max(v);
        if phase == Phase::Close && pad_contact && self.diag.contact_finger_speed.is_none() {
            self.diag.contact_finger_speed = Some(v);
        }
        let load = self.recent.push(external_load(data, layout));
        let t = &self.reflex.thresholds;
        let (axis, value, ratio) = load.worst(t);
        self.diag.peak_torque_ratio = self.diag.peak_torque_ratio.max(load.joint_ratio(t));
        self.diag.peak_force_n = self.diag.peak_force_n.max(load.force_norm());
        self.diag.peak_load_ratio = self.diag.peak_load_ratio.max(ratio);
        (self.reflex.enabled && ratio > 1.0).then_some(ReflexTrip { phase, axis, value, ratio })
    }
}

/// The external load averaged over the last [`REFLEX_WINDOW_S`]. The real robot's collision
/// detection acts on a filtered estimate of the external torque, not on single samples; and
/// MuJoCo resolves a rigid impact (a finger pad meeting an object at 0.05 m/s with the
/// spindle's 2 kg reflected inertia) within one or two 2 ms steps, a spike of tens of newtons
/// that no torque sensor would report. A load held for the window (pressing on the table,
/// pushing a pile) is reported in full.
struct LoadWindow {
    loads: std::collections::VecDeque<ExternalLoad>,
    len: usize,
}

/// The reflex's averaging window, seconds.
pub const REFLEX_WINDOW_S: f64 = 0.01;

impl LoadWindow {
    fn new(dt: f64) -> LoadWindow {
        let len = ((REFLEX_WINDOW_S / dt).round() as usize).max(1);
        LoadWindow { loads: std::collections::VecDeque::with_capacity(len + 1), len }
    }

    /// Adds this step's load; returns the mean over the window (over fewer steps at first).
    fn push(&mut self, load: ExternalLoad) -> ExternalLoad {
        self.loads.push_back(load);
        if self.loads.len() > self.len {
            self.loads.pop_front();
        }
        let n = self.loads.len() as f64;
        let mut mean = ExternalLoad::default();
        for l in &self.loads {
            (0..7).for_each(|i| mean.tau[i] += l.tau[i] / n);
            (0..6).for_each(|i| mean.wrench[i] += l.wrench[i] / n);
        }
        mean
    }
}

fn offset_along_approach(grasp: &Pose, d: f64) -> Pose {
    let z = grasp.rotation * Vector3::z();
    Isometry3::from_parts(Translation3::from(grasp.translation.vector - z * d), grasp.rotation)
}

fn max_joint_jump(a: &[f64; 7], b: &[f64; 7]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// Plans the arm motion for a grasp (TCP pose). A parallel gripper is symmetric under a
/// half turn about its approach axis, so both rolls are tried and the one needing less
/// motion from the ready pose is used. None when any pose is out of IK's reach.
/// The plan is a function of the pose alone (IK restarts draw from a fixed-seed stream), so
/// a privileged planner's rehearsal and the harness's execution move the arm identically.
pub fn plan(ik: &mut ArmIk, grasp: &Pose, cfg: &ExecConfig) -> Option<ArmPlan> {
    let rng = &mut geometry::rng::stream(0x1c_5eed);
    let twin = Isometry3::from_parts(grasp.translation, grasp.rotation * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI));
    let mut best: Option<(f64, ArmPlan)> = None;
    for tcp in [*grasp, twin] {
        let Some(g) = ik.solve(&tcp, &READY_Q, rng) else { continue };
        // Walk back from the grasp to the pre-grasp so the approach line is continuous.
        let n = cfg.line_waypoints.max(1);
        let mut back = vec![g.q];
        let mut ok = true;
        for k in 1..=n {
            let p = offset_along_approach(&tcp, cfg.pregrasp_distance * k as f64 / n as f64);
            match ik.solve(&p, back.last().unwrap(), rng) {
                Some(s) if max_joint_jump(&s.q, back.last().unwrap()) < 0.6 => back.push(s.q),
                _ => {
                    ok = false;
                    break;
                }
            }
        }
        if !ok {
            continue;
        }
        let pregrasp = *back.last().unwrap();
        let approach: Vec<[f64; 7]> = back.iter().rev().skip(1).copied().collect();
        let mut lift = Vec::with_capacity(n);
        let mut prev = g.q;
        for k in 1..=n {
            let mut p = tcp;
            p.translation.vector.z += cfg.lift_height * k as f64 / n as f64;
            match ik.solve(&p, &prev, rng) {
                Some(s) if max_joint_jump(&s.q, &prev) < 0.6 => {
                    prev = s.q;
                    lift.push(s.q)
                }
                _ => {
                    ok = false;
                    break;
                }
            }
        }
        if !ok {
            continue;
        }
        let cost = max_joint_jump(&pregrasp, &READY_Q);
        if best.as_ref().is_none_or(|(c, _)| cost < *c) {
            best = Some((cost, ArmPlan { pregrasp, approach, lift, tcp }));
        }
    }
    best.map(|(_, p)| p)
}

/// Instances touching each finger pad now.
fn finger_contacts<M: ModelType>(data: &MjData<M>, layout: &Layout) -> (Vec<usize>, Vec<usize>) {
    let (mut left, mut right) = (Vec::new(), Vec::new());
    for c in data.contact() {
        let (g1, g2) = (c.geom1 as usize, c.geom2 as usize);
        for (a, b) in [(g1, g2), (g2, g1)] {
            let inst = layout.geom_instance[b];
            if inst < 0 {
                continue;
            }
            if a == layout.finger_geoms[0] {
                left.push(inst as usize);
            } else if a == layout.finger_geoms[1] {
                right.push(inst as usize);
            }
        }
    }
    (left, right)
}

/// Instances in contact with both fingers.
pub fn pinched<M: ModelType>(data: &MjData<M>, layout: &Layout) -> Vec<usize> {
    let (l, r) = finger_contacts(data, layout);
    let mut both: Vec<usize> = l.into_iter().filter(|i| r.contains(i)).collect();
    both.sort_unstable();
    both.dedup();
    both
}

fn smoothstep(s: f64) -> f64 {
    let s = s.clamp(0.0, 1.0);
    s * s * (3.0 - 2.0 * s)
}

fn lerp(a: &[f64; 7], b: &[f64; 7], s: f64) -> [f64; 7] {
    std::array::from_fn(|i| a[i] + (b[i] - a[i]) * s)
}

/// A piecewise-linear joint path through `points` (starting at `from`), timed uniformly.
fn path_at(from: &[f64; 7], points: &[[f64; 7]], s: f64) -> [f64; 7] {
    if points.is_empty() {
        return *from;
    }
    let x = smoothstep(s) * points.len() as f64;
    let k = (x.floor() as usize).min(points.len() - 1);
    let a = if k == 0 { from } else { &points[k - 1] };
    lerp(a, &points[k], x - k as f64)
}

/// True when MuJoCo flagged an instability or the state is non-finite.
fn unstable<M: ModelType>(data: &MjData<M>) -> bool {
    let w = data.warning();
    w[MjtWarning::mjWARN_BADQACC as usize].number > 0 || data.qpos().iter().any(|v| !v.is_finite())
}

/// Called with the simulation before the first step (step 0) and after every step (its
/// count), with the phase the step belongs to, e.g. to render frames of a replay or to
/// measure the grip. It must leave the state as it found it.
pub type StepObserver<'o, M> = dyn FnMut(&mut MjData<M>, usize, Phase) + 'o;

/// The stepping loop of one execution: arm servo targets with velocity feed-forward, the
/// instability check, the fidelity monitor and the caller's observer.
struct Stepper<'d, 'o, M: ModelType> {
    data: &'d mut MjData<M>,
    layout: &'d Layout,
    dt: f64,
    steps: usize,
    mon: Monitor,
    observer: &'d mut StepObserver<'o, M>,
    /// What the fingers are doing.
    fingers: Fingers,
    /// Whether the spindle is locked: at the opening of [`Fingers::To`], or with the
    /// fingers stalled on an object while squeezing.
    locked: bool,
    /// Steps both fingers have been stalled while squeezing.
    stalled_steps: usize,
    /// Steps the squeezing spindle has been locked.
    locked_steps: usize,
    /// This execution's step profile, when [`step_profile`] is enabled.
    profile: Option<(StepProfile, Instant)>,
}

/// Finger position error under which the spindle locks at its opening, m.
const FINGER_LOCK_ERROR: f64 = 2e-5;
/// Finger position error over which a locked spindle turns again, m.
const FINGER_UNLOCK_ERROR: f64 = 2e-4;
/// Finger speed under which squeezing fingers count as stalled, m/s.
const SQUEEZE_STALL_SPEED: f64 = 1e-3;
/// Steps both squeezing fingers must stay stalled before the spindle locks (10 ms at 2 ms).
const SQUEEZE_LOCK_STEPS: usize = 5;
/// Share of the drive's force the lock may take before a locked squeezing spindle turns
/// again: more means the object no longer holds the fingers back (it slipped or left), so
/// the motor closes them onto it. The two fingers' lock forces are summed: an object
/// jolted sideways pushes one finger open and drags the other closed, which cancels.
const SQUEEZE_UNLOCK_SHARE: f64 = 0.25;

/// The finger drive's task.
#[derive(Clone, Copy)]
enum Fingers {
    /// Move to this opening per finger (a position loop around the speed-limited drive).
    To(f64),
    /// Close at the hand's speed; blocked by an object, squeeze with the drive's full force.
    Squeeze,
}

/// Why an execution stopped early.
enum Stop {
    /// The simulation became unstable.
    Unstable,
    /// The collision reflex stopped the arm.
    Reflex(ReflexTrip),
}

impl<M: ModelType> Stepper<'_, '_, M> {
    /// One step towards arm target `q` moving at `qdot`.
    fn step(&mut self, q: &[f64; 7], qdot: &[f64; 7]) -> Result<(), Stop> {
        self.layout.set_arm_target(self.data, q, qdot);
        // A self-locking spindle turns only when its motor turns it: held at an opening, the
        // fingers are locked both ways (from when they reach it until a command or a load
        // moves them away); squeezing, they close no faster than the hand's speed, cannot be
        // pushed open, and a finger stalled on an object is locked where it stands (a jolt
        // of the object cannot kick it) until the object no longer holds it back.
        let (speed, band) = match self.fingers {
            Fingers::To(opening) => {
                let error = opening - self.layout.finger_opening(self.data);
                self.locked = error.abs() < if self.locked { FINGER_UNLOCK_ERROR } else { FINGER_LOCK_ERROR };
                (FINGER_POSITION_GAIN * error, (-FINGER_SPEED, FINGER_SPEED))
            }
            Fingers::Squeeze => {
                if self.locked {
                    // The lock's force in its first step is the damping of the creep it
                    // stopped (1e6 N s/m times under 1 mm/s: up to 1 kN), not a load it
                    // holds; from the second step on it is the load, so judge only then.
                    self.locked_steps += 1;
                    let limit = 2.0 * self.layout.finger_force_limit;
                    let holds = self.layout.finger_lock_force(self.data) <= SQUEEZE_UNLOCK_SHARE * limit;
                    self.locked = self.locked_steps < 2 || holds;
                    self.stalled_steps = 0;
                } else {
                    self.locked_steps = 0;
                    let stalled = self.layout.finger_speed(self.data) < SQUEEZE_STALL_SPEED;
                    self.stalled_steps = if stalled { self.stalled_steps + 1 } else { 0 };
                    self.locked = self.stalled_steps >= SQUEEZE_LOCK_STEPS;
                }
                (-FINGER_COMMAND_SPEED, (-FINGER_SPEED, 0.0))
            }
        };
        self.layout.set_finger_speed(self.data, speed);
        self.layout.set_finger_spindle(self.data, self.locked, band);
        self.data.step();
        self.steps += 1;
        if let Some((p, last)) = self.profile.as_mut() {
            let now = Instant::now();
            p.record(self.mon.diag.last_phase, (now - *last).as_secs_f64(), self.data);
            *last = now;
        }
        let trip = self.mon.observe(self.data, self.layout);
        (self.observer)(self.data, self.steps, self.mon.diag.last_phase);
        if self.steps.is_multiple_of(25) && unstable(self.data) {
            return Err(Stop::Unstable);
        }
        match trip {
            Some(t) => Err(Stop::Reflex(t)),
            None => Ok(()),
        }
    }

    /// Follows the joint path `target(s)`, s in [0, 1], over `seconds`.
    fn follow(&mut self, seconds: f64, target: impl Fn(f64) -> [f64; 7]) -> Result<(), Stop> {
        let n = (seconds / self.dt).round().max(1.0) as usize;
        for k in 0..n {
            let q = target((k + 1) as f64 / n as f64);
            let next = target(((k + 2) as f64 / n as f64).min(1.0));
            let qdot = std::array::from_fn(|i| (next[i] - q[i]) / self.dt);
            self.step(&q, &qdot)?;
        }
        if unstable(self.data) {
            return Err(Stop::Unstable);
        }
        Ok(())
    }

    /// Enters `phase` (for the per-phase records and the reflex's report).
    fn enter(&mut self, phase: Phase) {
        self.mon.diag.last_phase = phase;
    }

    /// The TCP's position and orientation error from `goal`.
    fn tcp_error(&self, goal: &Pose) -> (f64, f64) {
        let tcp = self.layout.tcp_pose(self.data);
        ((tcp.translation.vector - goal.translation.vector).norm(), tcp.rotation.angle_to(&goal.rotation))
    }

    /// Holds `q` until the TCP is within tolerance of `goal`, at most `t_arrive_max`.
    /// Returns whether it arrived and the error when the wait ended.
    fn arrive(&mut self, q: &[f64; 7], goal: &Pose, cfg: &ExecConfig) -> Result<(bool, f64, f64), Stop> {
        let n = (cfg.t_arrive_max / self.dt).round() as usize;
        for k in 0..=n {
            let (e, r) = self.tcp_error(goal);
            let arrived = e <= cfg.arrive_pos_tol && r <= cfg.arrive_rot_tol;
            if arrived || k == n {
                return Ok((arrived, e, r));
            }
            self.step(q, &[0.0; 7])?;
        }
        unreachable!("the loop returns at k == n")
    }

    /// Closes the fingers at the hand's speed, holding the arm at `q`, until they stall (on
    /// an object, or fully closed) with the drive at its force limit, or `t_close_max`
    /// passes. The drive goes on squeezing through the lift and the hold.
    fn close(&mut self, q: &[f64; 7], cfg: &ExecConfig) -> Result<(), Stop> {
        self.fingers = Fingers::Squeeze;
        (self.locked, self.stalled_steps, self.locked_steps) = (false, 0, 0);
        let n = (cfg.t_close_max / self.dt).round() as usize;
        let window = (0.03 / self.dt).round() as usize;
        let mut stalled = 0;
        for _ in 0..n {
            self.step(q, &[0.0; 7])?;
            let slow = self.layout.finger_speed(self.data) < cfg.stall_speed;
            stalled = if slow && self.layout.finger_saturated(self.data) { stalled + 1 } else { 0 };
            if stalled >= window {
                break;
            }
        }
        Ok(())
    }
}

/// Executes a planned grasp in `data` (which must be in the settled state, arm at ready).
/// Phases: open to the planned width while moving to the pre-grasp; wait there until the
/// TCP arrives; approach in a straight line; wait until the TCP arrives at the grasp; close
/// with the squeeze force; lift; hold; judge.
pub fn execute<M: ModelType>(data: &mut MjData<M>, layout: &Layout, plan: &ArmPlan, width: f64, rest_heights: &[f64], targets: &[usize], cfg: &ExecConfig) -> Execution {
    execute_observed(data, layout, plan, width, rest_heights, targets, cfg, &mut |_, _, _| {})
}

/// [`execute`], showing the simulation to `observer` before the first step and after each.
#[allow(clippy::too_many_arguments)]
pub fn execute_observed<M: ModelType>(
    data: &mut MjData<M>,
    layout: &Layout,
    plan: &ArmPlan,
    width: f64,
    rest_heights: &[f64],
    targets: &[usize],
    cfg: &ExecConfig,
    observer: &mut StepObserver<'_, M>,
) -> Execution {
    let dt = data.model().opt().timestep;
    let start = layout.arm_q(data);
    let open = ((width + cfg.open_margin) / 2.0).min(FINGER_MAX);
    observer(data, 0, Phase::Move);
    let mon = Monitor { diag: ExecDiagnostics::default(), reflex: cfg.reflex, recent: LoadWindow::new(dt) };
    let mut run = Stepper { data, layout, dt, steps: 0, mon, fingers: Fingers::To(open), locked: false, stalled_steps: 0, locked_steps: 0, profile: step_profile::start(), observer };
    let result = (|| -> Result<(Outcome, Option<usize>), Stop> {
        let pregrasp_tcp = offset_along_approach(&plan.tcp, cfg.pregrasp_distance);
        run.follow(cfg.t_move, |s| lerp(&start, &plan.pregrasp, smoothstep(s)))?;
        run.enter(Phase::PregraspWait);
        let (at_pregrasp, _, _) = run.arrive(&plan.pregrasp, &pregrasp_tcp, cfg)?;
        run.enter(Phase::Approach);
        run.follow(cfg.t_approach, |s| path_at(&plan.pregrasp, &plan.approach, s))?;
        let grasp_q = *plan.approach.last().unwrap_or(&plan.pregrasp);
        run.enter(Phase::GraspWait);
        let (at_grasp, e, r) = run.arrive(&grasp_q, &plan.tcp, cfg)?;
        run.mon.diag.arrived = Some(at_pregrasp && at_grasp);
        (run.mon.diag.tcp_error_m, run.mon.diag.tcp_error_rad) = (Some(e), Some(r));
        run.enter(Phase::Close);
        run.close(&grasp_q, cfg)?;
        let pinched_after_close = pinched(run.data, layout);
        if cfg.stop_when_hopeless && !pinched_after_close.iter().any(|i| targets.contains(i)) {
            return Ok((Outcome::Empty, None));
        }
        run.enter(Phase::Lift);
        run.follow(cfg.t_lift, |s| path_at(&grasp_q, &plan.lift, s))?;
        let top = *plan.lift.last().unwrap_or(&grasp_q);
        run.enter(Phase::Hold);
        run.follow(cfg.t_hold, |_| top)?;
        let held: Vec<usize> = pinched(run.data, layout).into_iter().filter(|&i| layout.object_pose(run.data, i).translation.vector.z - rest_heights[i] >= cfg.success_height).collect();
        Ok(if let Some(&t) = held.iter().find(|i| targets.contains(i)) {
            (Outcome::Success, Some(t))
        } else if let Some(&o) = held.first() {
            (Outcome::WrongObject, Some(o))
        } else if pinched_after_close.iter().any(|i| targets.contains(i)) {
            (Outcome::Slipped, None)
        } else {
            (Outcome::Empty, None)
        })
    })();
    let (outcome, held_instance) = match result {
        Ok(r) => r,
        Err(Stop::Unstable) => (Outcome::SimError, None),
        Err(Stop::Reflex(trip)) => {
            run.mon.diag.reflex = Some(trip);
            (Outcome::Collision, None)
        }
    };
    step_profile::finish(run.profile.take());
    Execution { outcome, held_instance, steps: run.steps, diagnostics: run.mon.diag }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;
    use crate::scene::{test_kinds, Scene, SettleConfig};
    use geometry::math::rotation_from_z_x;

    #[test]
    fn sleeping_is_left_out_of_records_while_off() {
        // Records (run.json, dataset manifests) made before the switch existed stay the same.
        let off = (serde_json::to_string(&ExecConfig::default()).unwrap(), serde_json::to_string(&SettleConfig::default()).unwrap());
        assert!(!off.0.contains("sleep") && !off.1.contains("sleep"), "{off:?}");
        let on: ExecConfig = serde_json::from_str(&serde_json::to_string(&ExecConfig { sleep: true, ..Default::default() }).unwrap()).unwrap();
        assert!(on.sleep);
        let old: SettleConfig = serde_json::from_str(&off.1).unwrap();
        assert!(!old.sleep);
    }

    fn top_down(p: Vector3<f64>, closing: Vector3<f64>) -> Pose {
        // Approach straight down; fingers close along `closing` (the TCP's y axis).
        let z = -Vector3::z();
        let x = closing.cross(&z);
        Isometry3::from_parts(Translation3::from(p), rotation_from_z_x(z, x))
    }

    #[test]
    fn scripted_grasps_lift_miss_and_pick_the_wrong_object() {
        // One lone cube: NovelSingle copies each kind once.
        let kinds = vec![test_kinds::boxed("cube", [0.02, 0.02, 0.02], [0.9, 0.2, 0.2, 1.0]), test_kinds::boxed("bar", [0.04, 0.015, 0.015], [0.2, 0.7, 0.2, 1.0])];
        let scene = Scene::build(Scenario::NovelSingle, 5, kinds, &SettleConfig::default()).unwrap();
        let mut ik = ArmIk::new().unwrap();
        let cfg = ExecConfig::default();
        let rest: Vec<f64> = scene.rest_poses.iter().map(|p| p.translation.vector.z).collect();
        let run = |ik: &mut ArmIk, inst: Option<usize>, targets: &[usize]| {
            let mut data = scene.settled_data();
            let (p, closing) = match inst {
                Some(i) => {
                    let pose = scene.rest_poses[i];
                    // Close across the narrowest of the object's nearly horizontal local axes.
                    let h = match &scene.kinds[scene.instances[i].kind].collision[0].shape {
                        geometry::objects::CollisionShape::Box { half_extents } => *half_extents,
                        _ => unreachable!(),
                    };
                    let ax = [Vector3::x(), Vector3::y(), Vector3::z()].map(|a| pose.rotation * a);
                    let k = (0..3).filter(|&k| ax[k].z.abs() < 0.7).min_by(|&a, &b| h[a].partial_cmp(&h[b]).unwrap()).unwrap();
                    let closing = ax[k];
                    (pose.translation.vector + Vector3::new(0.0, 0.0, 0.005), Vector3::new(closing.x, closing.y, 0.0).normalize())
                }
                None => (Vector3::new(0.5, 0.3, 0.1), Vector3::y()),
            };
            let pl = plan(ik, &top_down(p, closing), &cfg).expect("reachable");
            execute(&mut data, &scene.layout, &pl, 0.07, &rest, targets, &cfg)
        };
        let cube = scene.instances.iter().find(|i| i.kind_name == "cube").unwrap().id;
        let bar = scene.instances.iter().find(|i| i.kind_name == "bar").unwrap().id;
        assert_eq!(run(&mut ik, Some(cube), &[cube]).outcome, Outcome::Success);
        assert_eq!(run(&mut ik, None, &[cube]).outcome, Outcome::Empty);
        let wrong = run(&mut ik, Some(bar), &[cube]);
        assert_eq!(wrong.outcome, Outcome::WrongObject);
        assert_eq!(wrong.held_instance, Some(bar));
    }
}
