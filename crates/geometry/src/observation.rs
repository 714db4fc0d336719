//! What a planner sees: one single-view depth observation with instance masks and the
//! target instance ids. Built by the simulator's ray-cast camera; never contains simulator
//! state (object poses, meshes, contacts).
use crate::math::Pose;
use nalgebra::Point3;
use serde::{Deserialize, Serialize};

/// Pinhole intrinsics in pixels. Image x grows to the right, y downwards; the camera frame
/// is the OpenCV one: +z forward along the optical axis, +x right, +y down.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Intrinsics {
    /// Image width in pixels.
    pub width: usize,
    /// Image height in pixels.
    pub height: usize,
    /// Focal length along x, pixels.
    pub fx: f64,
    /// Focal length along y, pixels.
    pub fy: f64,
    /// Principal point x, pixels.
    pub cx: f64,
    /// Principal point y, pixels.
    pub cy: f64,
}

impl Intrinsics {
    /// The unit-depth ray (z = 1) through the centre of pixel (u, v), camera frame.
    pub fn ray(&self, u: usize, v: usize) -> [f64; 3] {
        [(u as f64 + 0.5 - self.cx) / self.fx, (v as f64 + 0.5 - self.cy) / self.fy, 1.0]
    }

    /// Projects a camera-frame point to continuous pixel coordinates (None behind the camera).
    pub fn project(&self, p: [f64; 3]) -> Option<(f64, f64)> {
        if p[2] <= 1e-9 {
            return None;
        }
        Some((self.fx * p[0] / p[2] + self.cx, self.fy * p[1] / p[2] + self.cy))
    }
}

/// Mask value of pixels that show no object (table, robot, background).
pub const NO_INSTANCE: i32 = -1;

/// The points of one object instance, back-projected from its mask, in the world frame.
#[derive(Clone, Debug)]
pub struct InstanceCloud {
    /// Instance id (index into the scene's object list).
    pub instance: usize,
    /// World-frame points, metres.
    pub points: Vec<Point3<f64>>,
}

/// One observation of a scene.
#[derive(Clone, Debug)]
pub struct Observation {
    /// Camera intrinsics.
    pub intrinsics: Intrinsics,
    /// Pose of the camera (OpenCV frame) in the world.
    pub world_from_camera: Pose,
    /// Depth along the optical axis (z), metres, row-major `height x width`; 0 = no return.
    pub depth: Vec<f32>,
    /// Instance id per pixel, row-major; [`NO_INSTANCE`] where no object is seen.
    pub instance_mask: Vec<i32>,
    /// Colour per pixel, row-major RGB (3 bytes a pixel).
    pub rgb: Vec<u8>,
    /// Per visible instance, its world-frame point cloud (instances sorted by id).
    pub clouds: Vec<InstanceCloud>,
    /// The instances of the target kind (every instance of that kind in the scene,
    /// visible or not; a planner can only act on those it sees).
    pub target_instances: Vec<usize>,
    /// Height of the table surface in the world frame, metres (a known fixture).
    pub table_height: f64,
}

impl Observation {
    /// The cloud of one instance, if it is visible.
    pub fn cloud(&self, instance: usize) -> Option<&InstanceCloud> {
        self.clouds.iter().find(|c| c.instance == instance)
    }
}

/// Intrinsics from a vertical field of view and a resolution (square pixels, centred).
pub fn intrinsics_from_fovy(fovy_deg: f64, width: usize, height: usize) -> Intrinsics {
    let f = 0.5 * height as f64 / (0.5 * fovy_deg.to_radians()).tan();
    Intrinsics { width, height, fx: f, fy: f, cx: 0.5 * width as f64, cy: 0.5 * height as f64 }
}
