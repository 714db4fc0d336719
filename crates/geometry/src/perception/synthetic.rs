//! Synthetic views without a simulator, for unit tests and the perception benchmark: spheres
//! (and a table plane) rendered analytically into z-depth and instance masks, and the look-at
//! camera pose they are seen from.
pub use crate::math::look_at;
use crate::math::Pose;
use crate::observation::{Intrinsics, NO_INSTANCE};
use nalgebra::{Point3, Vector3};

/// An analytic z-depth image of spheres (and an optional horizontal plane)
/// seen by a pinhole camera, with the instance mask (sphere index; the plane is
/// [`NO_INSTANCE`]). Used by unit tests and the perception benchmark.
pub fn render_spheres(intr: &Intrinsics, world_from_camera: &Pose, spheres: &[(Point3<f64>, f64)], plane_z: Option<f64>) -> (Vec<f32>, Vec<i32>) {
    let mut depth = vec![0.0f32; intr.width * intr.height];
    let mut mask = vec![NO_INSTANCE; intr.width * intr.height];
    let o = Point3::from(world_from_camera.translation.vector);
    for v in 0..intr.height {
        for u in 0..intr.width {
            let rc = Vector3::from(intr.ray(u, v)); // z = 1
            let dir = world_from_camera.rotation * rc;
            // Ray o + s * dir: s is the z-depth because rc.z = 1.
            let mut best = f64::INFINITY;
            let mut hit = NO_INSTANCE;
            for (n, (c, r)) in spheres.iter().enumerate() {
                let oc = o - c;
                let a = dir.norm_squared();
                let b = oc.dot(&dir);
                let disc = b * b - a * (oc.norm_squared() - r * r);
                if disc >= 0.0 {
                    let s = (-b - disc.sqrt()) / a;
                    if s > 0.0 && s < best {
                        best = s;
                        hit = n as i32;
                    }
                }
            }
            if let Some(z) = plane_z {
                if dir.z.abs() > 1e-12 {
                    let s = (z - o.z) / dir.z;
                    if s > 0.0 && s < best {
                        best = s;
                        hit = NO_INSTANCE;
                    }
                }
            }
            if best.is_finite() {
                depth[v * intr.width + u] = best as f32;
                mask[v * intr.width + u] = hit;
            }
        }
    }
    (depth, mask)
}
