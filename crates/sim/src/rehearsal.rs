//! The one execution path: a settled scene, the arm's IK and the execution settings, ready to
//! attempt grasp candidates from the same settled state again and again. Trials, the oracle,
//! the sample-quality study and data collection all attempt grasps through a [`Rehearsal`].
//!
//! Restoring reuses one MjData (`mj_resetData`, then the settled qpos and controls, then a
//! forward pass): the state is bit-identical to a freshly allocated MjData in the settled
//! state (tested below), without allocating MuJoCo's arena per attempt.
//!
//! [`Rehearsal::sleeping`] runs the attempts on a copy of the scene's model with MuJoCo's
//! sleeping enabled: objects at rest are not simulated until something touches them. That
//! is a shortcut for data collection (trials sleep only when `ExecConfig::sleep` asks, for the
//! sleeping study); its labels are checked
//! against full execution before they are relied on (`clutterbench collect --verify-shortcut`).
use super::execute::{self, ArmPlan, ExecConfig, Execution};
use super::ik::ArmIk;
use super::scene::Scene;
use super::timers::MjTimes;
use anyhow::Result;
use mujoco_rs::prelude::*;
use std::sync::Arc;

/// Grasp attempts on one settled scene.
pub struct Rehearsal<'s> {
    scene: &'s Scene,
    data: MjData<Arc<MjModel>>,
    ik: ArmIk,
    exec: ExecConfig,
    rest_heights: Vec<f64>,
    times: MjTimes,
}

impl<'s> Rehearsal<'s> {
    /// Prepares attempts on `scene` with the execution settings `exec` (sleeping where
    /// `exec.sleep` asks for it).
    pub fn new(scene: &'s Scene, exec: ExecConfig) -> Result<Rehearsal<'s>> {
        if exec.sleep {
            return Rehearsal::sleeping(scene, exec);
        }
        Rehearsal::on_model(scene, scene.model.clone(), exec)
    }

    /// Like [`Rehearsal::new`], on a copy of the scene's model with MuJoCo's sleeping
    /// enabled (the flag must be set before MjData exists).
    pub fn sleeping(scene: &'s Scene, exec: ExecConfig) -> Result<Rehearsal<'s>> {
        Rehearsal::on_model(scene, Arc::new(super::scene::with_sleep(&scene.model)), exec)
    }

    fn on_model(scene: &'s Scene, model: Arc<MjModel>, exec: ExecConfig) -> Result<Rehearsal<'s>> {
        let rest_heights = scene.rest_poses.iter().map(|p| p.translation.vector.z).collect();
        let mut data = MjData::new(model);
        scene.restore_settled(&mut data);
        Ok(Rehearsal { scene, data, ik: ArmIk::new()?, exec, rest_heights, times: MjTimes::default() })
    }

    /// MuJoCo's timers summed over every execution so far (zero unless
    /// [`super::timers::enable`] was called).
    pub fn mujoco_times(&self) -> &MjTimes {
        &self.times
    }

    /// The scene.
    pub fn scene(&self) -> &'s Scene {
        self.scene
    }

    /// The execution settings.
    pub fn config(&self) -> &ExecConfig {
        &self.exec
    }

    /// Puts the simulation back into the settled state.
    pub fn restore(&mut self) {
        self.scene.restore_settled(&mut self.data);
    }

    /// The simulation state: settled after [`Rehearsal::restore`], the end of the last
    /// execution after [`Rehearsal::execute`].
    pub fn data(&self) -> &MjData<Arc<MjModel>> {
        &self.data
    }

    /// Mutable access to the simulation (e.g. for rendering the settled state).
    pub fn data_mut(&mut self) -> &mut MjData<Arc<MjModel>> {
        &mut self.data
    }

    /// The arm plan for a TCP pose, or None when IK cannot reach it.
    pub fn plan(&mut self, tcp: &geometry::math::Pose) -> Option<ArmPlan> {
        execute::plan(&mut self.ik, tcp, &self.exec)
    }

    /// Restores the settled state and executes `plan` with opening `width`.
    pub fn execute(&mut self, plan: &ArmPlan, width: f64) -> Execution {
        self.execute_observed(plan, width, &mut |_, _, _| {})
    }

    /// [`Rehearsal::execute`], showing every step to `observer` (a replay's frames).
    pub fn execute_observed(&mut self, plan: &ArmPlan, width: f64, observer: &mut execute::StepObserver<'_, Arc<MjModel>>) -> Execution {
        self.restore();
        let s = self.scene;
        let e = execute::execute_observed(&mut self.data, &s.layout, plan, width, &self.rest_heights, &s.target_instances, &self.exec, observer);
        self.times.add(&self.data);
        e
    }

    /// Plans and executes one candidate from the settled state; `ik_failed` (no step taken)
    /// when it is out of reach.
    pub fn attempt(&mut self, tcp: &geometry::math::Pose, width: f64) -> Execution {
        match self.plan(tcp) {
            Some(p) => self.execute(&p, width),
            None => Execution::unreachable(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;
    use crate::scene::{test_kinds, SettleConfig};
    use geometry::math::rotation_from_z_x;
    use nalgebra::{Isometry3, Translation3, Vector3};

    #[test]
    fn reused_data_gives_bit_identical_outcomes_to_fresh_data() {
        reuse_is_bit_identical(false);
    }

    #[test]
    fn reused_sleeping_data_gives_bit_identical_outcomes_to_fresh_data() {
        reuse_is_bit_identical(true);
    }

    fn reuse_is_bit_identical(sleep: bool) {
        let scene = Scene::build(Scenario::BlockNormal, 4, test_kinds::three(), &SettleConfig::default()).unwrap();
        let exec = ExecConfig::default();
        let make = || if sleep { Rehearsal::sleeping(&scene, exec).unwrap() } else { Rehearsal::new(&scene, exec).unwrap() };
        let mut reused = make();
        // Top-down grasps over every object: some lift, some miss, some push neighbours.
        let poses: Vec<_> = scene.rest_poses.iter().take(6).map(|p| Isometry3::from_parts(Translation3::from(p.translation.vector), rotation_from_z_x(-Vector3::z(), Vector3::x()))).collect();
        let mut ran = 0;
        for pose in &poses {
            let a = reused.attempt(pose, 0.06);
            let after_reuse = reused.data().qpos().to_vec();
            // A fresh arena for the same attempt.
            let mut fresh = make();
            let b = fresh.attempt(pose, 0.06);
            assert_eq!(format!("{a:?}"), format!("{b:?}"), "same execution record");
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&after_reuse), bits(fresh.data().qpos()), "final state bit for bit");
            ran += (a.steps > 0) as usize;
        }
        assert!(ran >= 3, "only {ran} of the poses were reachable");
    }
}
