//! The in-memory description of one object kind: what the simulator and the shape-grid
//! code consume. Built by the loader from a URDF file.
use super::material::Material;
use super::mesh::TriMesh;
use crate::math::{apply, Pose};
use nalgebra::Vector3;
use std::path::PathBuf;

/// A convex collision shape in its own frame.
#[derive(Clone, Debug, PartialEq)]
pub enum CollisionShape {
    /// A box with these half extents.
    Box {
        /// Half sizes along x, y, z, metres.
        half_extents: [f64; 3],
    },
    /// A cylinder along the local z axis, centred.
    Cylinder {
        /// Radius, metres.
        radius: f64,
        /// Full length along z, metres.
        length: f64,
    },
    /// A sphere, centred.
    Sphere {
        /// Radius, metres.
        radius: f64,
    },
    /// A convex mesh (checked convex by the loader), in the part frame.
    ConvexMesh(TriMesh),
}

/// One convex collision piece of an object.
#[derive(Clone, Debug, PartialEq)]
pub struct CollisionPart {
    /// Pose of the shape in the link frame.
    pub origin: Pose,
    /// The shape.
    pub shape: CollisionShape,
}

impl CollisionPart {
    /// Axis-aligned bounding box of the part in the link frame.
    pub fn aabb(&self) -> ([f64; 3], [f64; 3]) {
        let c = self.origin.translation.vector;
        let rot = self.origin.rotation.to_rotation_matrix();
        let half = match &self.shape {
            CollisionShape::Box { half_extents: h } => {
                let m = rot.matrix();
                let mut e = [0.0; 3];
                for (i, slot) in e.iter_mut().enumerate() {
                    *slot = (0..3).map(|j| m[(i, j)].abs() * h[j]).sum();
                }
                e
            }
            CollisionShape::Cylinder { radius, length } => {
                let a = rot * Vector3::z();
                let mut e = [0.0; 3];
                for (i, slot) in e.iter_mut().enumerate() {
                    *slot = a[i].abs() * length / 2.0 + radius * (1.0 - a[i] * a[i]).max(0.0).sqrt();
                }
                e
            }
            CollisionShape::Sphere { radius } => [*radius; 3],
            CollisionShape::ConvexMesh(m) => return m.transformed(&self.origin).aabb(),
        };
        ([c.x - half[0], c.y - half[1], c.z - half[2]], [c.x + half[0], c.y + half[1], c.z + half[2]])
    }

    /// The largest distance from the link origin to a point of the part (exact for boxes,
    /// spheres and meshes; an upper bound for off-centre cylinders).
    pub fn max_distance(&self) -> f64 {
        let c = self.origin.translation.vector.norm();
        match &self.shape {
            CollisionShape::Box { half_extents: h } => (0..8)
                .map(|i| {
                    let s = |b: usize| if i >> b & 1 == 1 { 1.0 } else { -1.0 };
                    Vector3::from(apply(&self.origin, [s(0) * h[0], s(1) * h[1], s(2) * h[2]])).norm()
                })
                .fold(0.0, f64::max),
            CollisionShape::Cylinder { radius, length } => c + (radius * radius + length * length / 4.0).sqrt(),
            CollisionShape::Sphere { radius } => c + radius,
            CollisionShape::ConvexMesh(m) => m.vertices.iter().map(|&p| Vector3::from(apply(&self.origin, p)).norm()).fold(0.0, f64::max),
        }
    }
}

/// One object kind of the library (a URDF file with one link).
#[derive(Clone, Debug)]
pub struct ObjectKind {
    /// File stem, e.g. "arch".
    pub name: String,
    /// Folder name, e.g. "blocks".
    pub set: String,
    /// The URDF file it was loaded from.
    pub urdf_path: PathBuf,
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass in the link frame, metres.
    pub com: [f64; 3],
    /// Inertia about the COM in link-frame axes: ixx, iyy, izz, ixy, ixz, iyz (tensor
    /// elements, ixy = -∫xy dm: the URDF and MuJoCo `fullinertia` convention), kg m^2.
    pub inertia: [f64; 6],
    /// Surface material and its friction.
    pub material: Material,
    /// Display colour, RGBA in 0..1.
    pub rgba: [f64; 4],
    /// The whole object's closed surface in the link frame, metres.
    pub visual: TriMesh,
    /// Convex collision parts.
    pub collision: Vec<CollisionPart>,
    /// Whether scenes may draw this kind as the target (all may, unless `--target-kind`
    /// names one).
    pub targetable: bool,
    /// What the loader assumed or did that the user should know (a material it did not
    /// know, a decomposed mesh); printed once when the set is loaded.
    pub warnings: Vec<String>,
}

impl ObjectKind {
    /// Radius of a sphere about the link origin enclosing the visual mesh and every
    /// collision part.
    pub fn bounding_radius(&self) -> f64 {
        let v = self.visual.vertices.iter().map(|p| Vector3::from(*p).norm()).fold(0.0, f64::max);
        self.collision.iter().map(|c| c.max_distance()).fold(v, f64::max)
    }

    /// Axis-aligned box (min, max) in the link frame enclosing the visual mesh and every
    /// collision part.
    pub fn aabb(&self) -> ([f64; 3], [f64; 3]) {
        let (mut lo, mut hi) = self.visual.aabb();
        for c in &self.collision {
            let (a, b) = c.aabb();
            for k in 0..3 {
                lo[k] = lo[k].min(a[k]);
                hi[k] = hi[k].max(b[k]);
            }
        }
        (lo, hi)
    }

    /// Size of [`ObjectKind::aabb`] along x, y, z.
    pub fn extents(&self) -> [f64; 3] {
        let (lo, hi) = self.aabb();
        [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion};

    #[test]
    fn tilted_cylinder_aabb() {
        let part = CollisionPart {
            origin: Pose::from_parts(Translation3::new(0.1, 0.0, 0.0), UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2)),
            shape: CollisionShape::Cylinder { radius: 0.01, length: 0.1 },
        };
        let (lo, hi) = part.aabb();
        assert!((hi[0] - lo[0] - 0.02).abs() < 1e-12);
        assert!((hi[1] - lo[1] - 0.1).abs() < 1e-12);
        assert!((hi[2] - lo[2] - 0.02).abs() < 1e-12);
        assert!(part.max_distance() >= 0.1 + 0.05);
    }
}
