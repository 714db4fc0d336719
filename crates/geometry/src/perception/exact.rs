//! The exact scene from known object geometry, as one parry compound: the ground truth that
//! reconstructed-mesh collision verdicts are compared with, and the parry twin of a MuJoCo
//! scene (the simulator side maps its geoms to [`Primitive`]s at their world poses).
//! Primitives follow MuJoCo's conventions: box half-extents, cylinders and capsules about
//! their local z axis with half-lengths, meshes by their convex hull (MuJoCo collides mesh
//! geoms through their convex hulls too).
use super::collision::{to_parry, CollisionConfig, SceneCollider};
use crate::math::Pose;
use nalgebra::{Point3, UnitQuaternion, Vector3};
use parry3d::shape::{Ball, Capsule, Compound, ConvexPolyhedron, Cuboid, Cylinder, SharedShape};

/// One convex primitive, in its own frame.
#[derive(Clone, Debug, PartialEq)]
pub enum Primitive {
    /// A box with these half-extents, metres.
    Box {
        /// Half-extents along x, y, z.
        half: [f64; 3],
    },
    /// A sphere.
    Sphere {
        /// Radius, metres.
        radius: f64,
    },
    /// A cylinder about the local z axis.
    Cylinder {
        /// Radius, metres.
        radius: f64,
        /// Half of the length, metres.
        half_height: f64,
    },
    /// A capsule about the local z axis (half-length of the cylindrical part).
    Capsule {
        /// Radius, metres.
        radius: f64,
        /// Half of the cylindrical part's length, metres.
        half_height: f64,
    },
    /// The convex hull of these points (local frame).
    ConvexHull {
        /// Points, metres.
        points: Vec<Point3<f64>>,
    },
}

/// Why an exact scene could not be built.
#[derive(Debug, thiserror::Error)]
pub enum ExactError {
    /// A convex hull's points are degenerate (fewer than 4, or all coplanar).
    #[error("part {0}: its convex hull is degenerate (points coplanar or fewer than 4)")]
    DegenerateHull(usize),
}

/// Primitives at world poses.
#[derive(Clone, Debug, Default)]
pub struct ExactScene {
    /// (`world_from_part`, primitive) per part.
    pub parts: Vec<(Pose, Primitive)>,
}

impl ExactScene {
    /// An empty scene.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a part.
    pub fn push(&mut self, world_from_part: Pose, primitive: Primitive) {
        self.parts.push((world_from_part, primitive));
    }

    /// The scene as one parry compound (`None` when empty).
    pub fn to_shape(&self) -> Result<Option<SharedShape>, ExactError> {
        if self.parts.is_empty() {
            return Ok(None);
        }
        // parry's cylinders and capsules run along y; MuJoCo's along z.
        let y_to_z = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f32::consts::FRAC_PI_2);
        let mut shapes = Vec::with_capacity(self.parts.len());
        for (i, (pose, prim)) in self.parts.iter().enumerate() {
            let p = to_parry(pose);
            let (iso, shape) = match prim {
                Primitive::Box { half } => (p, SharedShape::new(Cuboid::new(Vector3::new(half[0] as f32, half[1] as f32, half[2] as f32)))),
                Primitive::Sphere { radius } => (p, SharedShape::new(Ball::new(*radius as f32))),
                Primitive::Cylinder { radius, half_height } => (p * y_to_z, SharedShape::new(Cylinder::new(*half_height as f32, *radius as f32))),
                Primitive::Capsule { radius, half_height } => (p, SharedShape::new(Capsule::new_z(*half_height as f32, *radius as f32))),
                Primitive::ConvexHull { points } => {
                    let pts: Vec<_> = points.iter().map(|q| q.cast::<f32>()).collect();
                    let hull = ConvexPolyhedron::from_convex_hull(&pts).ok_or(ExactError::DegenerateHull(i))?;
                    (p, SharedShape::new(hull))
                }
            };
            shapes.push((iso, shape));
        }
        Ok(Some(SharedShape::new(Compound::new(shapes))))
    }

    /// A collider over the scene.
    pub fn collider(&self, table_height: f64, config: CollisionConfig) -> Result<SceneCollider, ExactError> {
        Ok(SceneCollider::from_shape(self.to_shape()?, table_height, config))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grasp::{grasp_rotation, Grasp, HandGeometry};
    use nalgebra::Translation3;

    fn at(x: f64, y: f64, z: f64) -> Pose {
        Pose::from_parts(Translation3::new(x, y, z), UnitQuaternion::identity())
    }

    fn top(x: f64, y: f64, z: f64, width: f64) -> Grasp {
        Grasp { pose: Pose::from_parts(Translation3::new(x, y, z), grasp_rotation(&-Vector3::z(), 0.0)), width }
    }

    #[test]
    fn primitives_follow_mujoco_conventions() {
        let hand = HandGeometry::default();
        // A standing cylinder (z axis), 6 cm tall, 3 cm radius: open hand around it is clear,
        // a narrow one lands on it.
        let mut s = ExactScene::new();
        s.push(at(0.5, 0.0, 0.03), Primitive::Cylinder { radius: 0.03, half_height: 0.03 });
        let c = s.collider(0.0, CollisionConfig::default()).unwrap();
        assert!(!c.collides(&hand, &top(0.5, 0.0, 0.04, 0.075)));
        assert!(c.collides(&hand, &top(0.5, 0.0, 0.04, 0.04)));
        // Its top is at 6 cm, not at the radius: a hand whose fingertips stop 1 cm above it
        // is clear (parry's y-axis cylinder would reach 3 cm along y instead).
        assert!(!c.collides(&hand, &top(0.5, 0.0, 0.061 + 0.009 + 0.001, 0.02)));
        // A convex hull (a 4 cm cube given by corners) acts like the box.
        let corners: Vec<_> = (0..8)
            .map(|k| {
                let f = |b: usize| if k & b != 0 { 0.02 } else { -0.02 };
                Point3::new(f(1), f(2), f(4))
            })
            .collect();
        let mut h = ExactScene::new();
        h.push(at(0.5, 0.0, 0.02), Primitive::ConvexHull { points: corners });
        let mut b = ExactScene::new();
        b.push(at(0.5, 0.0, 0.02), Primitive::Box { half: [0.02; 3] });
        let (ch, cb) = (h.collider(0.0, Default::default()).unwrap(), b.collider(0.0, Default::default()).unwrap());
        for (x, w) in [(0.5, 0.07), (0.5, 0.03), (0.53, 0.07), (0.5, 0.05)] {
            assert_eq!(ch.check(&hand, &top(x, 0.0, 0.02, w)), cb.check(&hand, &top(x, 0.0, 0.02, w)));
        }
        let mut flat = ExactScene::new();
        flat.push(at(0.0, 0.0, 0.0), Primitive::ConvexHull { points: vec![Point3::origin(), Point3::new(1.0, 0.0, 0.0)] });
        assert!(flat.to_shape().is_err());
        assert!(ExactScene::new().to_shape().unwrap().is_none());
    }

    #[test]
    fn a_hand_inside_an_exact_object_collides() {
        let hand = HandGeometry::default();
        let mut s = ExactScene::new();
        s.push(at(0.5, 0.0, 0.3), Primitive::Box { half: [0.3; 3] });
        let c = s.collider(-1.0, CollisionConfig::default()).unwrap();
        assert!(c.check(&hand, &top(0.5, 0.0, 0.3, 0.08)).at_grasp);
    }
}
