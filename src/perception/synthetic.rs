//! Synthetic views without a simulator, for unit tests and the perception benchmark: spheres
//! (and a table plane) rendered analytically into z-depth and instance masks, and a look-at
//! camera pose.
use crate::math::Pose;
use crate::observation::{Intrinsics, NO_INSTANCE};
use nalgebra::{Point3, Vector3};

/// An analytic z-depth image of spheres (and an optional horizontal plane)
/// seen by a pinhole camera, with the instance mask (sphere index; the plane is
/// [`NO_INSTANCE`]). Used by unit tests and the perception benchmark.
pub fn render_spheres(
    intr: &Intrinsics,
    world_from_camera: &Pose,
    spheres: &[(Point3<f64>, f64)],
    plane_z: Option<f64>,
) -> (Vec<f32>, Vec<i32>) {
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

/// The OpenCV camera pose at `eye` looking at `target`, with world +z towards
/// the image top (world -x when looking straight down).
pub fn look_at(eye: Point3<f64>, target: Point3<f64>) -> Pose {
    let z = (target - eye).normalize();
    let up = if z.z.abs() > 0.99 { Vector3::x() } else { Vector3::z() };
    let x = z.cross(&up).normalize();
    let y = z.cross(&x);
    let m = nalgebra::Matrix3::from_columns(&[x, y, z]);
    Pose::from_parts(
        nalgebra::Translation3::from(eye.coords),
        nalgebra::UnitQuaternion::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(m)),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn look_at_is_a_right_handed_camera_looking_at_the_target() {
        let cam = look_at(Point3::new(1.05, 0.0, 0.62), Point3::new(0.5, 0.0, 0.0));
        let m = cam.rotation.to_rotation_matrix();
        assert!((m.matrix().determinant() - 1.0).abs() < 1e-12);
        let p = cam.inverse() * Point3::new(0.5, 0.0, 0.0);
        assert!(p.x.abs() < 1e-12 && p.y.abs() < 1e-12 && p.z > 0.0);
        // World up appears towards the image top (-y).
        let up = cam.inverse() * Point3::new(0.5, 0.0, 0.1);
        assert!(up.y < 0.0);
    }
}
