//! Where an execution's simulation time goes, per phase: steps, wall seconds, and how much of
//! the scene MuJoCo simulated (awake trees and dofs under sleeping, constraint islands,
//! constraints, contacts), summed over every execution of the process while [`enable`]d.
//! Off by default; when off an execution pays one atomic load. For measuring collection
//! and trial speed (`cargo bench --bench collect_profile`), never for results.
use super::phase::Phase;
use mujoco_rs::prelude::*;
use mujoco_rs::wrappers::mj_model::traits::ModelType;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;
use std::time::Instant;

static ENABLED: AtomicBool = AtomicBool::new(false);
static TOTAL: Mutex<Option<StepProfile>> = Mutex::new(None);

/// Sums over the steps of one phase.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PhaseSums {
    /// Steps taken.
    pub steps: u64,
    /// Wall seconds of the steps (mj_step and the execution's own per-step work).
    pub seconds: f64,
    /// Kinematic trees awake (the arm and each free object is one tree), summed over steps.
    pub trees_awake: u64,
    /// Degrees of freedom awake, summed over steps.
    pub dofs_awake: u64,
    /// Constraint islands, summed over steps.
    pub islands: u64,
    /// Constraint rows, summed over steps.
    pub constraints: u64,
    /// Contacts, summed over steps.
    pub contacts: u64,
}

/// [`PhaseSums`] for every phase, indexed by [`Phase::index`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepProfile {
    /// Per phase.
    pub phases: [PhaseSums; Phase::ALL.len()],
    /// Executions profiled.
    pub executions: u64,
}

impl StepProfile {
    /// Adds one step of `phase` that took `seconds`, read from `data` after the step.
    pub fn record<M: ModelType>(&mut self, phase: Phase, seconds: f64, data: &MjData<M>) {
        let d = data.ffi();
        let p = &mut self.phases[phase.index()];
        p.steps += 1;
        p.seconds += seconds;
        p.trees_awake += d.ntree_awake.max(0) as u64;
        p.dofs_awake += d.nv_awake.max(0) as u64;
        p.islands += d.nisland.max(0) as u64;
        p.constraints += d.nefc.max(0) as u64;
        p.contacts += d.ncon.max(0) as u64;
    }

    fn merge(&mut self, other: &StepProfile) {
        for (a, b) in self.phases.iter_mut().zip(&other.phases) {
            a.steps += b.steps;
            a.seconds += b.seconds;
            a.trees_awake += b.trees_awake;
            a.dofs_awake += b.dofs_awake;
            a.islands += b.islands;
            a.constraints += b.constraints;
            a.contacts += b.contacts;
        }
        self.executions += other.executions;
    }

    /// CSV rows `phase,steps,seconds,us_per_step,trees_awake,dofs_awake,islands,constraints,contacts`
    /// (the last five are means per step), with a header.
    pub fn csv(&self) -> String {
        let mut s = String::from("phase,steps,seconds,us_per_step,trees_awake,dofs_awake,islands,constraints,contacts\n");
        for (phase, p) in Phase::ALL.iter().zip(&self.phases) {
            let n = p.steps.max(1) as f64;
            s.push_str(&format!(
                "{},{},{:.3},{:.1},{:.2},{:.2},{:.2},{:.1},{:.1}\n",
                phase.name(),
                p.steps,
                p.seconds,
                1e6 * p.seconds / n,
                p.trees_awake as f64 / n,
                p.dofs_awake as f64 / n,
                p.islands as f64 / n,
                p.constraints as f64 / n,
                p.contacts as f64 / n
            ));
        }
        s
    }
}

/// Starts summing every execution's profile (from zero).
pub fn enable() {
    *TOTAL.lock().unwrap_or_else(|e| e.into_inner()) = Some(StepProfile::default());
    ENABLED.store(true, Ordering::Release);
}

/// Stops summing and returns the sum since [`enable`].
pub fn take() -> StepProfile {
    ENABLED.store(false, Ordering::Release);
    TOTAL.lock().unwrap_or_else(|e| e.into_inner()).take().unwrap_or_default()
}

/// One execution's profile, if profiling is on: `None` costs nothing per step.
pub(crate) fn start() -> Option<(StepProfile, Instant)> {
    ENABLED.load(Ordering::Acquire).then(|| (StepProfile { executions: 1, ..Default::default() }, Instant::now()))
}

/// Adds one execution's profile to the process's sum.
pub(crate) fn finish(profile: Option<(StepProfile, Instant)>) {
    if let Some((p, _)) = profile {
        if let Some(total) = TOTAL.lock().unwrap_or_else(|e| e.into_inner()).as_mut() {
            total.merge(&p);
        }
    }
}
