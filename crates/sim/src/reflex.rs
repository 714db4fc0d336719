//! The Panda's collision reflex. A real Panda under libfranka stops with a reflex when the
//! estimated external joint torque or end-effector wrench crosses its collision thresholds
//! (`franka::Robot::setCollisionBehavior`; the defaults here are those of libfranka's
//! examples, `examples_common.cpp` `setDefaultBehavior`, and of franka_ros's
//! `franka_control` node: joint torques 20, 20, 18, 18, 16, 14, 12 Nm; forces 20 N and
//! torques 25 Nm per Cartesian axis).
//!
//! In simulation the external load is known exactly: every contact between a robot geom and
//! anything else, mapped through its contact Jacobian onto the seven arm joints
//! (tau_ext = sum J_c^T f_c). The fingers' squeeze on a free object is internal: its two pad
//! forces cancel, and what remains is the object's weight and whatever the object itself is
//! pushed by. The end-effector wrench is estimated from tau_ext the way libfranka estimates
//! `O_F_ext_hat_K`: the wrench at the TCP, in the base frame, whose J^T best gives tau_ext.
use super::world::Layout;
use mujoco_rs::prelude::*;
use mujoco_rs::wrappers::mj_model::traits::ModelType;
use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};
use std::fmt;

/// Collision thresholds (the upper, "collision" thresholds of setCollisionBehavior).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReflexThresholds {
    /// External torque per arm joint, Nm.
    pub joint_torque_nm: [f64; 7],
    /// External force at the end effector per base-frame axis (x, y, z), N.
    pub force_n: [f64; 3],
    /// External torque at the end effector per base-frame axis, Nm.
    pub torque_nm: [f64; 3],
}

impl Default for ReflexThresholds {
    fn default() -> Self {
        ReflexThresholds { joint_torque_nm: [20.0, 20.0, 18.0, 18.0, 16.0, 14.0, 12.0], force_n: [20.0; 3], torque_nm: [25.0; 3] }
    }
}

/// The reflex's settings: whether it stops the arm, and at which load. The load is measured
/// (and its peak recorded) whether or not the reflex is on.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ReflexConfig {
    /// When true the arm stops and the trial ends as `collision` once a threshold is crossed.
    pub enabled: bool,
    /// The thresholds.
    pub thresholds: ReflexThresholds,
}

impl Default for ReflexConfig {
    fn default() -> Self {
        ReflexConfig { enabled: true, thresholds: ReflexThresholds::default() }
    }
}

/// One monitored quantity: an arm joint's torque, or a component of the end-effector force
/// or torque.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum LoadAxis {
    /// Arm joint i (0-based; named joint1..joint7).
    Joint(u8),
    /// End-effector force along base axis 0, 1, 2 (x, y, z).
    Force(u8),
    /// End-effector torque about base axis 0, 1, 2.
    Torque(u8),
}

impl fmt::Display for LoadAxis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        const XYZ: [&str; 3] = ["x", "y", "z"];
        match *self {
            LoadAxis::Joint(i) => write!(f, "joint{}", i + 1),
            LoadAxis::Force(i) => write!(f, "force_{}", XYZ[i as usize]),
            LoadAxis::Torque(i) => write!(f, "torque_{}", XYZ[i as usize]),
        }
    }
}

/// The external load on the arm at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ExternalLoad {
    /// External torque on each arm joint, Nm.
    pub tau: [f64; 7],
    /// Estimated end-effector wrench at the TCP, base frame: force (N) then torque (Nm).
    pub wrench: [f64; 6],
}

impl ExternalLoad {
    /// Magnitude of the estimated end-effector force, N.
    pub fn force_norm(&self) -> f64 {
        self.wrench[..3].iter().map(|v| v * v).sum::<f64>().sqrt()
    }

    /// Largest |tau_i| / threshold_i over the seven joints.
    pub fn joint_ratio(&self, t: &ReflexThresholds) -> f64 {
        (0..7).map(|i| self.tau[i].abs() / t.joint_torque_nm[i]).fold(0.0, f64::max)
    }

    /// The monitored quantity closest to (or furthest past) its threshold: its axis, its
    /// value (Nm or N, signed) and value / threshold in magnitude.
    pub fn worst(&self, t: &ReflexThresholds) -> (LoadAxis, f64, f64) {
        let mut worst = (LoadAxis::Joint(0), self.tau[0], self.tau[0].abs() / t.joint_torque_nm[0]);
        let mut consider = |axis: LoadAxis, v: f64, limit: f64| {
            let r = v.abs() / limit;
            if r > worst.2 {
                worst = (axis, v, r);
            }
        };
        for i in 0..7 {
            consider(LoadAxis::Joint(i as u8), self.tau[i], t.joint_torque_nm[i]);
        }
        for i in 0..3 {
            consider(LoadAxis::Force(i as u8), self.wrench[i], t.force_n[i]);
            consider(LoadAxis::Torque(i as u8), self.wrench[3 + i], t.torque_nm[i]);
        }
        worst
    }
}

/// The force and torque contact `k` exerts on `geom`, one of its two geoms, in world
/// coordinates.
pub fn contact_wrench_on<M: ModelType>(data: &MjData<M>, k: usize, geom: usize) -> ([f64; 3], [f64; 3]) {
    let c = &data.contact()[k];
    let local = data.contact_force(k);
    // Contact frame rows: normal (geom1 -> geom2), tangent 1, tangent 2. The force acts on
    // geom2 along +normal and on geom1 opposite (as MuJoCo's cfrc_ext adds it).
    let to_world = |v: &[f64]| -> [f64; 3] { std::array::from_fn(|a| (0..3).map(|r| c.frame[3 * r + a] * v[r]).sum()) };
    let (f, t) = (to_world(&local[..3]), to_world(&local[3..]));
    if geom == c.geom1 as usize {
        (f.map(|v| -v), t.map(|v| -v))
    } else {
        (f, t)
    }
}

/// The contact force on each robot geom in contact with a non-robot geom, in world
/// coordinates, with its point and the robot body it acts on: (body, point, force, torque).
fn robot_contact_wrenches<M: ModelType>(data: &MjData<M>, layout: &Layout) -> Vec<(usize, [f64; 3], [f64; 3], [f64; 3])> {
    let geom_body = data.model().geom_bodyid();
    let mut out = Vec::new();
    for (k, c) in data.contact().iter().enumerate() {
        let (g1, g2) = (c.geom1 as usize, c.geom2 as usize);
        let (r1, r2) = (layout.geom_is_robot[g1], layout.geom_is_robot[g2]);
        // Robot-robot pairs do not collide (contype 2 / conaffinity 0); excluded contacts
        // (efc_address < 0) carry no force.
        if r1 == r2 || c.efc_address < 0 {
            continue;
        }
        let robot = if r2 { g2 } else { g1 };
        let (f, t) = contact_wrench_on(data, k, robot);
        out.push((geom_body[robot] as usize, c.pos, f, t));
    }
    out
}

/// The external load on the arm now (from the contacts and constraint forces of the last
/// step; valid after `mj_step` or `mj_forward`).
pub fn external_load<M: ModelType>(data: &MjData<M>, layout: &Layout) -> ExternalLoad {
    let wrenches = robot_contact_wrenches(data, layout);
    let mut load = ExternalLoad::default();
    if wrenches.is_empty() {
        return load;
    }
    let nv = data.model().ffi().nv as usize;
    for (body, point, f, t) in &wrenches {
        let (jp, jr) = data.jac(true, true, point, *body);
        for (i, &d) in layout.arm_dof.iter().enumerate() {
            load.tau[i] += (0..3).map(|r| jp[r * nv + d] * f[r] + jr[r * nv + d] * t[r]).sum::<f64>();
        }
    }
    // libfranka's estimate: the least-squares wrench w at the TCP with J^T w = tau_ext.
    let (jp, jr) = data.jac_site(true, true, layout.tcp_site);
    let jt = SMatrix::<f64, 7, 6>::from_fn(|i, r| if r < 3 { jp[r * nv + layout.arm_dof[i]] } else { jr[(r - 3) * nv + layout.arm_dof[i]] });
    if let Ok(pinv) = jt.pseudo_inverse(1e-9) {
        let w = pinv * SVector::<f64, 7>::from(load.tau);
        load.wrench = std::array::from_fn(|k| w[k]);
    }
    load
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_worst_axis_is_the_one_furthest_past_its_threshold() {
        let t = ReflexThresholds::default();
        let mut load = ExternalLoad::default();
        load.tau[6] = -6.0; // 0.5 of joint 7's 12 Nm
        load.tau[0] = 9.0; // 0.45 of joint 1's 20 Nm
        assert_eq!(load.worst(&t), (LoadAxis::Joint(6), -6.0, 0.5));
        load.wrench[2] = 30.0; // 1.5 of 20 N
        assert_eq!(load.worst(&t), (LoadAxis::Force(2), 30.0, 1.5));
        assert_eq!(load.joint_ratio(&t), 0.5);
        assert_eq!(LoadAxis::Force(2).to_string(), "force_z");
        assert_eq!(LoadAxis::Joint(3).to_string(), "joint4");
        assert_eq!(LoadAxis::Torque(0).to_string(), "torque_x");
    }
}
