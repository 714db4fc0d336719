//! Grasps and grasp samplers.
//!
//! A [`Grasp`] is a pose of the Franka hand's tool centre point (TCP) in the world plus the
//! finger opening. TCP frame: origin between the finger pads at the TCP height (0.1034 m beyond
//! the flange), **+z = approach** (from the hand towards the object), **+y = closing axis**
//! (the fingers slide along +-y), x = y x z completes a right-handed frame. The TCP frame has the
//! orientation of MuJoCo's `panda_hand` body frame.
//!
//! - [`hand`]: the hand's box geometry, read from `mjcf/panda.xml` (or the built-in copy).
//! - [`fit`]: grasp frames from an approach and a roll, and the opening that fits an object.
//! - [`sampler_uniform`]: the GSP sampler (uniform on the target's cloud).
//! - [`sampler_normal`]: normal-constrained sampling on a (completed) occupancy grid.
use crate::math::Pose;

pub mod fit;
pub mod gripper_points;
pub mod hand;
pub mod sampler_normal;
pub mod sampler_uniform;

pub use fit::{clears_table, grasp_rotation, opening_for, WidthFit};
pub use hand::{HandBox, HandGeometry};
pub use sampler_normal::{NormalSampler, NormalSamplerConfig};
pub use sampler_uniform::{Hemisphere, UniformSampler, UniformSamplerConfig};

/// Largest opening of the Franka hand (2 x 40 mm stroke), metres.
pub const MAX_WIDTH: f64 = 0.08;

/// Default length of the straight approach from the pre-grasp to the grasp, metres.
pub const APPROACH_DISTANCE: f64 = 0.10;

/// One grasp candidate. (Not serde: nalgebra's serde feature is off; log poses with
/// [`crate::math::pos`] and [`crate::math::quat_wxyz`].)
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grasp {
    /// `world_from_tcp`: the TCP frame (see the module docs) in the world.
    pub pose: Pose,
    /// Opening between the finger pads, metres, in `(0, MAX_WIDTH]`.
    pub width: f64,
}

impl Grasp {
    /// The approach direction (TCP +z) in the world frame.
    pub fn approach(&self) -> nalgebra::Vector3<f64> {
        self.pose.rotation * nalgebra::Vector3::z()
    }

    /// The closing axis (TCP +y) in the world frame.
    pub fn closing_axis(&self) -> nalgebra::Vector3<f64> {
        self.pose.rotation * nalgebra::Vector3::y()
    }

    /// The TCP position in the world.
    pub fn position(&self) -> nalgebra::Point3<f64> {
        nalgebra::Point3::from(self.pose.translation.vector)
    }

    /// `world_from_tcp` of the pre-grasp, `distance` metres back along the approach.
    pub fn pregrasp(&self, distance: f64) -> Pose {
        let tcp_from_pregrasp = Pose::translation(0.0, 0.0, -distance);
        self.pose * tcp_from_pregrasp
    }
}

/// The candidates of one target instance, as produced by a sampler.
#[derive(Clone, Debug)]
pub struct Candidates {
    /// The instance the candidates were sampled on.
    pub instance: usize,
    /// The grasps, in sampling order.
    pub grasps: Vec<Grasp>,
}
