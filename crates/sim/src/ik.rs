//! Damped-least-squares inverse kinematics for the Panda's TCP on MuJoCo's own Jacobians.
//! Runs on a private arm-only model (mjcf/panda.xml, base at the world origin as in every
//! scene), so it never touches a trial's simulation state and each worker can own one.
use super::world::{Layout, READY_Q};
use anyhow::{Context, Result};
use geometry::math::Pose;
use mujoco_rs::prelude::*;
use nalgebra::{Matrix6, SMatrix, Vector6};
use rand::Rng;
use std::sync::Arc;

/// Convergence and effort settings.
#[derive(Clone, Copy, Debug)]
pub struct IkConfig {
    /// Position tolerance, metres.
    pub pos_tol: f64,
    /// Orientation tolerance, radians.
    pub rot_tol: f64,
    /// Iterations per attempt.
    pub max_iters: usize,
    /// Random restarts after the first attempt from the seed configuration.
    pub restarts: usize,
    /// Damping factor lambda.
    pub damping: f64,
    /// Largest joint step per iteration, radians.
    pub max_step: f64,
}

impl Default for IkConfig {
    fn default() -> Self {
        IkConfig { pos_tol: 1e-4, rot_tol: 1e-3, max_iters: 150, restarts: 4, damping: 0.05, max_step: 0.25 }
    }
}

/// A converged solution.
#[derive(Clone, Copy, Debug)]
pub struct IkSolution {
    /// Joint angles, within limits.
    pub q: [f64; 7],
    /// Remaining position error, metres.
    pub pos_err: f64,
    /// Remaining orientation error, radians.
    pub rot_err: f64,
}

/// An IK solver owning its arm-only model and scratch data.
pub struct ArmIk {
    data: MjData<Arc<MjModel>>,
    layout: Layout,
    /// Settings.
    pub config: IkConfig,
}

impl ArmIk {
    /// Loads mjcf/panda.xml.
    pub fn new() -> Result<ArmIk> {
        let path = super::mjcf::mjcf_dir().join("panda.xml");
        let model = MjModel::from_xml(&path).with_context(|| format!("loading {}", path.display()))?;
        let layout = Layout::new(&model, 0)?;
        Ok(ArmIk { data: MjData::new(Arc::new(model)), layout, config: IkConfig::default() })
    }

    /// Joint limits of the arm.
    pub fn limits(&self) -> [(f64, f64); 7] {
        self.layout.arm_range
    }

    /// TCP pose at joint angles `q` (forward kinematics).
    pub fn fk(&mut self, q: &[f64; 7]) -> Pose {
        self.layout.set_arm_q(&mut self.data, q);
        self.data.kinematics();
        self.layout.tcp_pose(&self.data)
    }

    /// One DLS descent from `q0`; returns the final q and errors.
    fn descend(&mut self, target: &Pose, q0: [f64; 7]) -> IkSolution {
        let cfg = self.config;
        let limits = self.layout.arm_range;
        let mut q = q0;
        let (mut pos_err, mut rot_err) = (f64::INFINITY, f64::INFINITY);
        for _ in 0..cfg.max_iters {
            self.layout.set_arm_q(&mut self.data, &q);
            self.data.kinematics();
            self.data.com_pos();
            let cur = self.layout.tcp_pose(&self.data);
            let ep = target.translation.vector - cur.translation.vector;
            let er = (target.rotation * cur.rotation.inverse()).scaled_axis();
            pos_err = ep.norm();
            rot_err = er.norm();
            if pos_err < cfg.pos_tol && rot_err < cfg.rot_tol {
                break;
            }
            let (jp, jr) = self.data.jac_site(true, true, self.layout.tcp_site);
            let nv = jp.len() / 3;
            let mut j = SMatrix::<f64, 6, 7>::zeros();
            for c in 0..7 {
                let d = self.layout.arm_dof[c];
                for r in 0..3 {
                    j[(r, c)] = jp[r * nv + d];
                    j[(r + 3, c)] = jr[r * nv + d];
                }
            }
            let e = Vector6::new(ep.x, ep.y, ep.z, er.x, er.y, er.z);
            let jjt: Matrix6<f64> = j * j.transpose() + Matrix6::identity() * (cfg.damping * cfg.damping);
            let Some(inv) = jjt.try_inverse() else { break };
            let mut dq = j.transpose() * (inv * e);
            let n = dq.amax();
            if n > cfg.max_step {
                dq *= cfg.max_step / n;
            }
            for i in 0..7 {
                q[i] = (q[i] + dq[i]).clamp(limits[i].0, limits[i].1);
            }
        }
        IkSolution { q, pos_err, rot_err }
    }

    /// Solves for `target`, starting from `seed` (usually the current or ready pose), then
    /// from random configurations drawn from `rng`. Returns the converged solution closest to
    /// `seed`, or None when no attempt converged within tolerance.
    pub fn solve<R: Rng>(&mut self, target: &Pose, seed: &[f64; 7], rng: &mut R) -> Option<IkSolution> {
        let limits = self.layout.arm_range;
        let cfg = self.config;
        let ok = |s: &IkSolution| s.pos_err < cfg.pos_tol && s.rot_err < cfg.rot_tol;
        let first = self.descend(target, *seed);
        if ok(&first) {
            return Some(first);
        }
        let mut best: Option<IkSolution> = None;
        for attempt in 0..cfg.restarts {
            let start: [f64; 7] = if attempt == 0 { READY_Q } else { std::array::from_fn(|i| rng.gen_range(limits[i].0..limits[i].1)) };
            let s = self.descend(target, start);
            if ok(&s) {
                let dist = |s: &IkSolution| s.q.iter().zip(seed).map(|(a, b)| (a - b).powi(2)).sum::<f64>();
                if best.is_none_or(|b| dist(&s) < dist(&b)) {
                    best = Some(s);
                }
                break;
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use geometry::math::rotation_from_z_x;
    use nalgebra::{Isometry3, Translation3, Vector3};

    #[test]
    fn ready_pose_points_the_hand_down() {
        let mut ik = ArmIk::new().unwrap();
        let p = ik.fk(&READY_Q);
        let z = p.rotation * Vector3::z();
        assert!(z.z < -0.999, "approach axis at ready: {z:?}");
        let t = p.translation.vector;
        assert!((t.x - 0.307).abs() < 0.01 && t.y.abs() < 1e-6, "tcp at ready: {t:?}");
    }

    #[test]
    fn reaches_random_workspace_poses_or_reports_failure() {
        let mut ik = ArmIk::new().unwrap();
        let mut rng = geometry::rng::stream(11);
        let (mut solved, n) = (0, 60);
        for _ in 0..n {
            // Positions over the workspace footprint, approach within 60 deg of straight down.
            let p = Vector3::new(rng.gen_range(0.35..0.65), rng.gen_range(-0.15..0.15), rng.gen_range(0.02..0.2));
            let tilt: f64 = rng.gen_range(0.0..1.0);
            let az: f64 = rng.gen_range(0.0..std::f64::consts::TAU);
            let approach = Vector3::new(tilt * az.cos(), tilt * az.sin(), -1.0).normalize();
            let hint = Vector3::new(rng.gen_range(-1.0..1.0), rng.gen_range(-1.0..1.0), 0.0);
            let target = Isometry3::from_parts(Translation3::from(p), rotation_from_z_x(approach, hint));
            if let Some(s) = ik.solve(&target, &READY_Q, &mut rng) {
                let reached = ik.fk(&s.q);
                let dp = (reached.translation.vector - p).norm();
                let dr = reached.rotation.angle_to(&target.rotation);
                assert!(dp < 1e-3 && dr < 1f64.to_radians(), "claimed solution off by {dp} m, {dr} rad");
                for (qi, (lo, hi)) in s.q.iter().zip(ik.limits()) {
                    assert!(*qi >= lo - 1e-12 && *qi <= hi + 1e-12);
                }
                solved += 1;
            }
        }
        eprintln!("IK solved {solved}/{n} workspace poses");
        assert!(solved >= n * 8 / 10, "IK solved only {solved}/{n} reachable workspace poses");
    }

    #[test]
    fn unreachable_pose_is_reported() {
        let mut ik = ArmIk::new().unwrap();
        let mut rng = geometry::rng::stream(1);
        let far = Isometry3::translation(2.0, 0.0, 0.3);
        assert!(ik.solve(&far, &READY_Q, &mut rng).is_none());
    }
}
