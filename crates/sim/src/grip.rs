//! What the finger pads do to one object: the contact force each pad exerts on it, where its
//! centre of mass sits in the hand's frame, and its mass. For studies of why grasps slip;
//! the execution never reads it.
use super::reflex::contact_wrench_on;
use super::world::Layout;
use geometry::math::{pose_from_pos_mat, Pose};
use mujoco_rs::prelude::*;
use mujoco_rs::wrappers::mj_model::traits::ModelType;
use nalgebra::{Point3, Vector3};

/// One pad's contact with an object.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PadContact {
    /// Contacts between the pad and the object.
    pub contacts: usize,
    /// Summed normal force, N.
    pub normal_n: f64,
    /// Summed magnitude of the friction force in each contact's tangent plane, N.
    pub tangential_n: f64,
    /// The summed force the pad exerts on the object, in the TCP frame, N: a squeeze pushes
    /// along the closing axis (y), a fingertip resting on the object along the approach (z).
    pub force_tcp: [f64; 3],
    /// The contacts' mean point in the TCP frame, weighted by normal force, metres.
    pub point_tcp: [f64; 3],
}

/// The left and right pads' contact with object instance `i` now (valid after a step or a
/// forward pass).
pub fn pad_contacts<M: ModelType>(data: &MjData<M>, layout: &Layout, i: usize) -> [PadContact; 2] {
    let mut out = [PadContact::default(); 2];
    let tcp = layout.tcp_pose(data);
    let (r, t) = (tcp.rotation.to_rotation_matrix(), tcp.translation.vector);
    for (k, c) in data.contact().iter().enumerate() {
        // Excluded contacts carry no force.
        if c.efc_address < 0 {
            continue;
        }
        let (g1, g2) = (c.geom1 as usize, c.geom2 as usize);
        for (pad, other) in [(g1, g2), (g2, g1)] {
            if layout.geom_instance[other] != i as i32 {
                continue;
            }
            if let Some(side) = layout.finger_geoms.iter().position(|&f| f == pad) {
                // Contact frame: normal first, then the two tangents.
                let f = data.contact_force(k);
                let local = r.inverse() * Vector3::from(contact_wrench_on(data, k, other).0);
                let point = r.inverse() * (Vector3::from(c.pos) - t);
                let p = &mut out[side];
                p.contacts += 1;
                p.normal_n += f[0];
                p.tangential_n += f[1].hypot(f[2]);
                for a in 0..3 {
                    p.force_tcp[a] += local[a];
                    p.point_tcp[a] += f[0] * point[a];
                }
            }
        }
    }
    for p in &mut out {
        if p.normal_n > 0.0 {
            p.point_tcp = p.point_tcp.map(|v| v / p.normal_n);
        }
    }
    out
}

/// The centre of mass of object instance `i` in the TCP frame (x across the pads' width, y
/// the closing direction, z the approach), metres; valid after a step or a forward pass.
pub fn com_in_tcp<M: ModelType>(data: &MjData<M>, layout: &Layout, i: usize) -> Vector3<f64> {
    let c = data.xipos()[layout.object_body[i]];
    layout.tcp_pose(data).inverse_transform_point(&Point3::new(c[0], c[1], c[2])).coords
}

/// The pose of object instance `i`'s body in the TCP frame (from the same kinematics as
/// [`com_in_tcp`]: valid after a step or a forward pass).
pub fn pose_in_tcp<M: ModelType>(data: &MjData<M>, layout: &Layout, i: usize) -> Pose {
    let b = layout.object_body[i];
    layout.tcp_pose(data).inverse() * pose_from_pos_mat(data.xpos()[b], data.xmat()[b])
}

/// The mass of object instance `i`, kg.
pub fn mass(model: &MjModel, layout: &Layout, i: usize) -> f64 {
    model.body_mass()[layout.object_body[i]]
}
