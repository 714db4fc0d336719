//! A compiled MuJoCo model plus the indices the harness needs (robot joints, actuators, finger
//! geoms, TCP site, object bodies, and the geom-to-instance map), looked up once by name.
use anyhow::{anyhow, Context, Result};
use geometry::math::{pose_from_pos_mat, Pose};
use mujoco_rs::prelude::*;
use mujoco_rs::wrappers::mj_model::traits::ModelType;

/// Names of the seven arm joints in mjcf/panda.xml.
pub const ARM_JOINTS: [&str; 7] = ["joint1", "joint2", "joint3", "joint4", "joint5", "joint6", "joint7"];
/// The Panda's ready pose (libfranka's examples and franka_ros: q = (0, -pi/4, 0, -3pi/4, 0,
/// pi/2, pi/4)).
pub const READY_Q: [f64; 7] = [0.0, -std::f64::consts::FRAC_PI_4, 0.0, -3.0 * std::f64::consts::FRAC_PI_4, 0.0, std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_4];
/// Largest finger opening per finger, metres (the hand opens 2 x this).
pub const FINGER_MAX: f64 = 0.04;
/// The Franka Hand's finger speed limit, m/s per finger (Franka Emika, Franka Hand product
/// manual / datasheet: 0.05 m/s per finger; libfranka's `Gripper::move` speed).
pub const FINGER_SPEED: f64 = 0.05;
/// The finger speed the execution commands: 5% under the limit, the margin the drive needs
/// so that its transients stay under it (a finger catching up with the other through their
/// coupling, or leaving its stop, runs up to 3 mm/s faster than its servo's command).
pub const FINGER_COMMAND_SPEED: f64 = 0.95 * FINGER_SPEED;
/// Gain of the execution's finger position loop, 1/s: the speed commanded per metre of
/// error (capped at [`FINGER_COMMAND_SPEED`]), so the fingers slow down over the last 2 mm.
pub const FINGER_POSITION_GAIN: f64 = 25.0;

/// Indices into a compiled model.
#[derive(Clone, Debug)]
pub struct Layout {
    /// qpos address of each arm joint.
    pub arm_qpos: [usize; 7],
    /// dof address of each arm joint.
    pub arm_dof: [usize; 7],
    /// Joint limits of each arm joint.
    pub arm_range: [(f64, f64); 7],
    /// qpos addresses of the two finger joints.
    pub finger_qpos: [usize; 2],
    /// dof addresses of the two finger joints.
    pub finger_dof: [usize; 2],
    /// Actuator index of each arm joint servo.
    pub arm_act: [usize; 7],
    /// Actuator index of each finger's drive (command = finger speed, m/s).
    pub finger_act: [usize; 2],
    /// Actuator index of each finger's spindle lock (command 1 = locked, 0 = turning).
    pub finger_lock: [usize; 2],
    /// Actuator indices of each finger's stops against opening and closing faster than the
    /// spindle's speed band (command = the band's upper and lower edge, m/s).
    pub finger_stops: [[usize; 2]; 2],
    /// The finger drive's force limit, N per finger.
    pub finger_force_limit: f64,
    /// Per arm joint: (kv + joint damping) / kp of its servo, the lag per unit joint speed
    /// that the velocity feed-forward adds to the target.
    pub arm_lead: [f64; 7],
    /// The TCP site.
    pub tcp_site: usize,
    /// Left and right finger pad geoms.
    pub finger_geoms: [usize; 2],
    /// Per geom: the object instance it belongs to, or -1.
    pub geom_instance: Vec<i32>,
    /// Per geom: true for robot geoms.
    pub geom_is_robot: Vec<bool>,
    /// Per object instance: its body id.
    pub object_body: Vec<usize>,
    /// Per object instance: qpos address of its free joint (x y z qw qx qy qz).
    pub object_qpos: Vec<usize>,
    /// Per object instance: dof address of its free joint.
    pub object_dof: Vec<usize>,
    /// The depth camera, if the model has one.
    pub camera: Option<usize>,
}

/// True when `root` is `body` or one of its ancestors (`parent` = the model's body_parentid).
pub fn descends_from(parent: &[i32], mut body: usize, root: usize) -> bool {
    loop {
        if body == root {
            return true;
        }
        if body == 0 {
            return false;
        }
        body = parent[body] as usize;
    }
}

fn id(model: &MjModel, ty: MjtObjBase, name: &str) -> Result<usize> {
    model.name_to_id(ty, name).ok_or_else(|| anyhow!("model has no {ty:?} named '{name}'"))
}

impl Layout {
    /// Looks every index up; `n_objects` bodies named obj0.. are expected.
    pub fn new(model: &MjModel, n_objects: usize) -> Result<Layout> {
        let mut arm_qpos = [0; 7];
        let mut arm_dof = [0; 7];
        let mut arm_range = [(0.0, 0.0); 7];
        let mut arm_act = [0; 7];
        for (i, name) in ARM_JOINTS.iter().enumerate() {
            let j = id(model, MjtObjBase::mjOBJ_JOINT, name)?;
            arm_qpos[i] = model.jnt_qposadr()[j] as usize;
            arm_dof[i] = model.jnt_dofadr()[j] as usize;
            let r = model.jnt_range()[j];
            arm_range[i] = (r[0], r[1]);
            arm_act[i] = id(model, MjtObjBase::mjOBJ_ACTUATOR, &format!("act_{name}"))?;
        }
        let fl = id(model, MjtObjBase::mjOBJ_JOINT, "finger_left")?;
        let fr = id(model, MjtObjBase::mjOBJ_JOINT, "finger_right")?;
        let finger_qpos = [model.jnt_qposadr()[fl] as usize, model.jnt_qposadr()[fr] as usize];
        let finger_dof = [model.jnt_dofadr()[fl] as usize, model.jnt_dofadr()[fr] as usize];
        let finger_act = [id(model, MjtObjBase::mjOBJ_ACTUATOR, "act_finger_left")?, id(model, MjtObjBase::mjOBJ_ACTUATOR, "act_finger_right")?];
        let finger_lock = [id(model, MjtObjBase::mjOBJ_ACTUATOR, "lock_finger_left")?, id(model, MjtObjBase::mjOBJ_ACTUATOR, "lock_finger_right")?];
        let stop = |kind: &str, side: &str| id(model, MjtObjBase::mjOBJ_ACTUATOR, &format!("{kind}_stop_finger_{side}"));
        let finger_stops = [[stop("open", "left")?, stop("close", "left")?], [stop("open", "right")?, stop("close", "right")?]];
        let finger_force_limit = model.actuator_forcerange()[finger_act[0]][1];
        let arm_lead = std::array::from_fn(|i| {
            let a = arm_act[i];
            let (kp, kv) = (model.actuator_gainprm()[a][0], -model.actuator_biasprm()[a][2]);
            (kv + model.dof_damping()[arm_dof[i]]) / kp
        });
        let tcp_site = id(model, MjtObjBase::mjOBJ_SITE, "tcp")?;
        let finger_geoms = [id(model, MjtObjBase::mjOBJ_GEOM, "left_finger_pad")?, id(model, MjtObjBase::mjOBJ_GEOM, "right_finger_pad")?];
        let robot_root = id(model, MjtObjBase::mjOBJ_BODY, "panda_link0")?;
        let nbody = model.ffi().nbody as usize;
        let parent = model.body_parentid();
        // A body is a robot body when panda_link0 is among its ancestors.
        let is_robot_body: Vec<bool> = (0..nbody).map(|b| descends_from(parent, b, robot_root)).collect();
        let mut object_body = Vec::with_capacity(n_objects);
        let mut object_qpos = Vec::with_capacity(n_objects);
        let mut object_dof = Vec::with_capacity(n_objects);
        let mut body_instance = vec![-1i32; nbody];
        for i in 0..n_objects {
            let b = id(model, MjtObjBase::mjOBJ_BODY, &super::mjcf::object_body_name(i)).context("the scene's object bodies do not match its object list")?;
            let j = model.body_jntadr()[b];
            if j < 0 {
                return Err(anyhow!("object body obj{i} has no free joint"));
            }
            object_body.push(b);
            object_qpos.push(model.jnt_qposadr()[j as usize] as usize);
            object_dof.push(model.jnt_dofadr()[j as usize] as usize);
            body_instance[b] = i as i32;
        }
        let geom_body = model.geom_bodyid();
        let geom_instance = geom_body.iter().map(|&b| body_instance[b as usize]).collect();
        let geom_is_robot = geom_body.iter().map(|&b| is_robot_body[b as usize]).collect();
        let camera = model.name_to_id(MjtObjBase::mjOBJ_CAMERA, "depth_cam");
        Ok(Layout {
            arm_qpos,
            arm_dof,
            arm_range,
            finger_qpos,
            finger_dof,
            arm_act,
            finger_act,
            finger_lock,
            finger_stops,
            finger_force_limit,
            arm_lead,
            tcp_site,
            finger_geoms,
            geom_instance,
            geom_is_robot,
            object_body,
            object_qpos,
            object_dof,
            camera,
        })
    }

    /// The arm joint angles in `data`.
    pub fn arm_q<M: ModelType>(&self, data: &MjData<M>) -> [f64; 7] {
        let qpos = data.qpos();
        std::array::from_fn(|i| qpos[self.arm_qpos[i]])
    }

    /// Sets arm joint angles (and zero velocities) in `data`; call forward/kinematics after.
    pub fn set_arm_q<M: ModelType>(&self, data: &mut MjData<M>, q: &[f64; 7]) {
        for i in 0..7 {
            data.qpos_mut()[self.arm_qpos[i]] = q[i];
            data.qvel_mut()[self.arm_dof[i]] = 0.0;
        }
    }

    /// Sets the arm servo targets to follow joint positions `q` moving at `qdot`: the
    /// position servos' damping would make the arm lag a moving target by
    /// (kv + damping) / kp x qdot, so that lead is added to the target (velocity feed-forward).
    pub fn set_arm_target<M: ModelType>(&self, data: &mut MjData<M>, q: &[f64; 7], qdot: &[f64; 7]) {
        for i in 0..7 {
            data.ctrl_mut()[self.arm_act[i]] = q[i] + self.arm_lead[i] * qdot[i];
        }
    }

    /// Commands the finger drive's speed, m/s per finger (negative closes), capped at the
    /// hand's speed.
    pub fn set_finger_speed<M: ModelType>(&self, data: &mut MjData<M>, speed: f64) {
        for a in self.finger_act {
            data.ctrl_mut()[a] = speed.clamp(-FINGER_COMMAND_SPEED, FINGER_COMMAND_SPEED);
        }
    }

    /// Engages the spindle's lock (the fingers hold their opening against loads either way)
    /// or frees it, and sets the speed band `(lower, upper)` (m/s, positive opens) the
    /// spindle lets the fingers move in.
    pub fn set_finger_spindle<M: ModelType>(&self, data: &mut MjData<M>, locked: bool, band: (f64, f64)) {
        for i in 0..2 {
            data.ctrl_mut()[self.finger_lock[i]] = if locked { 1.0 } else { 0.0 };
            data.ctrl_mut()[self.finger_stops[i][0]] = band.1;
            data.ctrl_mut()[self.finger_stops[i][1]] = band.0;
        }
    }

    /// The mean finger opening (per finger), m.
    pub fn finger_opening<M: ModelType>(&self, data: &MjData<M>) -> f64 {
        let q = data.qpos();
        0.5 * (q[self.finger_qpos[0]] + q[self.finger_qpos[1]])
    }

    /// True when both finger drives push at (98% of) their force limit.
    pub fn finger_saturated<M: ModelType>(&self, data: &MjData<M>) -> bool {
        self.finger_act.iter().all(|&a| data.actuator_force()[a].abs() >= 0.98 * self.finger_force_limit)
    }

    /// The force both fingers' spindle locks apply together, N (positive holds them open).
    pub fn finger_lock_force<M: ModelType>(&self, data: &MjData<M>) -> f64 {
        self.finger_lock.iter().map(|&a| data.actuator_force()[a]).sum()
    }

    /// The faster finger's speed, m/s.
    pub fn finger_speed<M: ModelType>(&self, data: &MjData<M>) -> f64 {
        let v = data.qvel();
        v[self.finger_dof[0]].abs().max(v[self.finger_dof[1]].abs())
    }

    /// World pose of the TCP site.
    pub fn tcp_pose<M: ModelType>(&self, data: &MjData<M>) -> Pose {
        pose_from_pos_mat(data.site_xpos()[self.tcp_site], data.site_xmat()[self.tcp_site])
    }

    /// World pose of object instance `i` (from qpos; valid without a forward pass).
    pub fn object_pose<M: ModelType>(&self, data: &MjData<M>, i: usize) -> Pose {
        let a = self.object_qpos[i];
        let q = &data.qpos()[a..a + 7];
        geometry::math::pose_from_pos_quat([q[0], q[1], q[2]], [q[3], q[4], q[5], q[6]])
    }
}
