//! Poses and frames. A pose is named by its frames: `world_from_tcp` maps TCP-frame
//! coordinates into the world frame, so `world_from_a * a_from_b = world_from_b` reads right.
use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};

/// A rigid transform in metres.
pub type Pose = Isometry3<f64>;

/// Builds a pose from a position and a MuJoCo-order quaternion (w, x, y, z).
pub fn pose_from_pos_quat(pos: [f64; 3], quat_wxyz: [f64; 4]) -> Pose {
    let q = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(quat_wxyz[0], quat_wxyz[1], quat_wxyz[2], quat_wxyz[3]));
    Isometry3::from_parts(Translation3::new(pos[0], pos[1], pos[2]), q)
}

/// Builds a pose from a position and a row-major 3x3 rotation matrix (MuJoCo's xmat layout).
pub fn pose_from_pos_mat(pos: [f64; 3], mat_row_major: [f64; 9]) -> Pose {
    let m = Matrix3::from_row_slice(&mat_row_major);
    let r = Rotation3::from_matrix_unchecked(m);
    Isometry3::from_parts(Translation3::new(pos[0], pos[1], pos[2]), UnitQuaternion::from_rotation_matrix(&r))
}

/// The quaternion of a pose in MuJoCo order (w, x, y, z), with w >= 0 for a canonical sign.
pub fn quat_wxyz(pose: &Pose) -> [f64; 4] {
    let q = pose.rotation.quaternion();
    let s = if q.w < 0.0 { -1.0 } else { 1.0 };
    [s * q.w, s * q.i, s * q.j, s * q.k]
}

/// The position of a pose as an array.
pub fn pos(pose: &Pose) -> [f64; 3] {
    let t = pose.translation.vector;
    [t.x, t.y, t.z]
}

/// A rotation whose z axis is `z` (normalised) and whose x axis is as close as possible to
/// `x_hint` (projected onto the plane orthogonal to z).
pub fn rotation_from_z_x(z: Vector3<f64>, x_hint: Vector3<f64>) -> UnitQuaternion<f64> {
    let z = z.normalize();
    let mut x = x_hint - z * z.dot(&x_hint);
    if x.norm() < 1e-9 {
        // Hint parallel to z: pick any orthogonal axis.
        let alt = if z.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() };
        x = alt - z * z.dot(&alt);
    }
    let x = x.normalize();
    let y = z.cross(&x);
    let m = Matrix3::from_columns(&[x, y, z]);
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m))
}

/// Transforms a point with a pose.
pub fn apply(pose: &Pose, p: [f64; 3]) -> [f64; 3] {
    let q = pose * Point3::new(p[0], p[1], p[2]);
    [q.x, q.y, q.z]
}

/// The OpenCV camera pose at `eye` looking at `target`, with world +z towards
/// the image top (world -x when looking straight down).
pub fn look_at(eye: Point3<f64>, target: Point3<f64>) -> Pose {
    let z = (target - eye).normalize();
    let up = if z.z.abs() > 0.99 { Vector3::x() } else { Vector3::z() };
    let x = z.cross(&up).normalize();
    let y = z.cross(&x);
    let m = Matrix3::from_columns(&[x, y, z]);
    Pose::from_parts(Translation3::from(eye.coords), UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m)))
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

    #[test]
    fn quat_round_trip_matches_mujoco_order() {
        let p = pose_from_pos_quat([1.0, 2.0, 3.0], [0.5, 0.5, 0.5, 0.5]);
        let q = quat_wxyz(&p);
        for (a, b) in q.iter().zip([0.5, 0.5, 0.5, 0.5]) {
            assert!((a - b).abs() < 1e-12);
        }
        // A 120 degree turn about (1,1,1) maps x to y.
        let y = apply(&p, [1.0, 0.0, 0.0]);
        assert!((y[0] - 1.0).abs() < 1e-12 && (y[1] - 3.0).abs() < 1e-12 && (y[2] - 3.0).abs() < 1e-12);
    }

    #[test]
    fn rotation_from_z_x_is_orthonormal_and_aligned() {
        let r = rotation_from_z_x(Vector3::new(0.0, 0.0, -1.0), Vector3::new(1.0, 1.0, 0.0));
        let z = r * Vector3::z();
        assert!((z - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-12);
        let x = r * Vector3::x();
        assert!((x.dot(&Vector3::new(1.0, 1.0, 0.0).normalize()) - 1.0).abs() < 1e-12);
        let r2 = rotation_from_z_x(Vector3::z(), Vector3::z());
        assert!(((r2 * Vector3::z()) - Vector3::z()).norm() < 1e-12);
    }

    #[test]
    fn mat_and_quat_constructors_agree() {
        let a = pose_from_pos_quat([0.0; 3], [0.9238795, 0.0, 0.0, 0.3826834]);
        let m = a.rotation.to_rotation_matrix();
        let mut row = [0.0; 9];
        for i in 0..3 {
            for j in 0..3 {
                row[i * 3 + j] = m[(i, j)];
            }
        }
        let b = pose_from_pos_mat([0.0; 3], row);
        assert!(a.rotation.angle_to(&b.rotation) < 1e-6);
    }
}
