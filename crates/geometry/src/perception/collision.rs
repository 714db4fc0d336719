//! Collision checks of the Franka hand against a scene mesh (parry), for the object-centric
//! baselines (the paper used FCL). The hand is the geometry of `mjcf/panda.xml`
//! ([`HandGeometry`]) with the fingers open at the candidate's width.
//!
//! A candidate collides when any of these holds:
//! - **at the grasp**: a hand part touches a mesh triangle, or a part's centre lies inside the
//!   (closed, oriented) mesh: a part wholly inside a closed mesh touches no triangle, so
//!   triangle tests alone miss it;
//! - **on the approach**: the same test for the volume the hand sweeps moving in a straight
//!   line from the pre-grasp (`approach_distance` back along the TCP's -z) to the grasp.
//!   Every part is a box or a z-axis cylinder aligned with the TCP frame and the motion is
//!   along the TCP's z, so each part's swept volume is exactly the same part lengthened by
//!   the approach distance: one exact test per part, no pose sampling;
//! - **below the table**: a corner of a part lies below `table_height + table_clearance` at
//!   either pose (the motion is a straight line, so its lowest point is at an end).
//!
//! Why not parry's shape casts: on a reconstructed mesh `cast_shapes` (cuboid vs TriMesh)
//! reported a converged hit at toi 0.96 where the finger was 2.7 mm from every triangle; the
//! lengthened parts give the exact answer with one intersection test each.
//! parry3d 0.25 is f32 on nalgebra 0.34; the f64 -> f32 conversion lives only in this module.
//! The mesh and its BVH are built once per scene ([`SceneCollider::new`]).
use super::mesh::{MeshError, SceneMesh};
use crate::grasp::hand::{HandGeometry, PartShape};
use crate::grasp::Grasp;
use crate::math::Pose;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use parry3d::query;
use parry3d::shape::{Cuboid, Cylinder, SharedShape, TriMesh};
use serde::{Deserialize, Serialize};

/// Settings of the collision check.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CollisionConfig {
    /// Length of the straight approach from the pre-grasp to the grasp, metres.
    pub approach_distance: f64,
    /// Height above the table top that the hand must stay above, metres.
    pub table_clearance: f64,
}

impl Default for CollisionConfig {
    fn default() -> Self {
        CollisionConfig { approach_distance: crate::grasp::APPROACH_DISTANCE, table_clearance: 0.0 }
    }
}

/// The verdict of one check, split by cause.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct CollisionReport {
    /// The hand at the grasp pose hits the mesh.
    pub at_grasp: bool,
    /// The volume the hand sweeps from the pre-grasp to the grasp (both included) hits the
    /// mesh; implied by `at_grasp`.
    pub on_approach: bool,
    /// Part of the hand goes below the table top.
    pub below_table: bool,
}

impl CollisionReport {
    /// Whether the candidate collides at all.
    pub fn any(&self) -> bool {
        self.at_grasp || self.on_approach || self.below_table
    }
}

/// One hand part for parry: `tcp_from_part` and its shape.
pub type Part = (Isometry3<f32>, SharedShape);

/// The hand's parts as parry shapes in the TCP frame, at one opening, and the volume they
/// sweep over the approach.
#[derive(Clone)]
pub struct HandModel {
    /// (`tcp_from_part`, shape) per part.
    pub parts: Vec<Part>,
    /// The same parts lengthened backwards (towards TCP -z) by the approach distance: the
    /// volume swept from the pre-grasp to the grasp.
    pub swept: Vec<Part>,
    /// Corners of each part's bounding box, TCP frame (for the table test;
    /// [`HandGeometry::corners_tcp`]).
    pub corners: Vec<Point3<f64>>,
}

impl HandModel {
    /// The hand with the fingers open at `width` (metres between the pads), approached over
    /// `approach_distance` metres.
    pub fn new(hand: &HandGeometry, width: f64, approach_distance: f64) -> Self {
        let parts_tcp = hand.parts_tcp(width);
        let parts = Self::shapes(&parts_tcp);
        let lengthened: Vec<_> = parts_tcp
            .iter()
            .map(|(c, shape)| {
                let d = 0.5 * approach_distance;
                let c = c - Vector3::new(0.0, 0.0, d);
                let shape = match *shape {
                    PartShape::Box { half } => PartShape::Box { half: half + Vector3::new(0.0, 0.0, d) },
                    PartShape::Cylinder { radius, half_height } => PartShape::Cylinder { radius, half_height: half_height + d },
                };
                (c, shape)
            })
            .collect();
        let swept = Self::shapes(&lengthened);
        HandModel { parts, swept, corners: hand.corners_tcp(width) }
    }

    fn shapes(parts_tcp: &[(Vector3<f64>, PartShape)]) -> Vec<Part> {
        let mut parts = Vec::new();
        for &(c, shape) in parts_tcp {
            let t = Translation3::new(c.x as f32, c.y as f32, c.z as f32);
            let (iso, s) = match shape {
                PartShape::Box { half } => (Isometry3::from_parts(t, UnitQuaternion::identity()), SharedShape::new(Cuboid::new(half.cast::<f32>()))),
                // parry's cylinder axis is y; the hand's is z.
                PartShape::Cylinder { radius, half_height } => {
                    (Isometry3::from_parts(t, UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f32::consts::FRAC_PI_2)), SharedShape::new(Cylinder::new(half_height as f32, radius as f32)))
                }
            };
            parts.push((iso, s));
        }
        parts
    }
}

/// A scene shape (a mesh with its BVH, or a compound of exact object shapes), ready for many
/// checks.
pub struct SceneCollider {
    /// The scene (`None`: nothing to hit but the table).
    pub scene: Option<SharedShape>,
    /// Height of the table top, world frame, metres.
    pub table_height: f64,
    /// Settings.
    pub config: CollisionConfig,
}

/// A pose in parry's precision: the one f64 -> f32 conversion point.
pub(crate) fn to_parry(p: &Pose) -> Isometry3<f32> {
    p.cast::<f32>()
}

impl SceneCollider {
    /// A collider over a parry mesh (closed and `ORIENTED` for the containment test; an open
    /// mesh still gives correct triangle tests but no containment).
    pub fn new(mesh: Option<TriMesh>, table_height: f64, config: CollisionConfig) -> Self {
        Self::from_shape(mesh.map(SharedShape::new), table_height, config)
    }

    /// A collider over any parry shape (e.g. the compound of [`super::exact::ExactScene`]).
    pub fn from_shape(scene: Option<SharedShape>, table_height: f64, config: CollisionConfig) -> Self {
        SceneCollider { scene, table_height, config }
    }

    /// A collider over a reconstructed scene mesh; an empty mesh leaves only the table.
    pub fn from_scene_mesh(mesh: &SceneMesh, table_height: f64, config: CollisionConfig) -> Result<Self, MeshError> {
        let tri = match mesh.to_trimesh() {
            Ok(t) => Some(t),
            Err(MeshError::Empty) => None,
            Err(e) => return Err(e),
        };
        Ok(Self::new(tri, table_height, config))
    }

    /// Checks one candidate (pose, approach and table), every cause.
    pub fn check(&self, hand: &HandGeometry, grasp: &Grasp) -> CollisionReport {
        let model = HandModel::new(hand, grasp.width, self.config.approach_distance);
        CollisionReport { at_grasp: self.parts_collide(&model.parts, &grasp.pose), on_approach: self.parts_collide(&model.swept, &grasp.pose), below_table: self.below_table(&model, grasp) }
    }

    /// Whether a candidate collides (any cause); stops at the first that holds. The swept
    /// volume contains the grasp pose, so one test covers both.
    pub fn collides(&self, hand: &HandGeometry, grasp: &Grasp) -> bool {
        let model = HandModel::new(hand, grasp.width, self.config.approach_distance);
        self.below_table(&model, grasp) || self.parts_collide(&model.swept, &grasp.pose)
    }

    fn below_table(&self, model: &HandModel, grasp: &Grasp) -> bool {
        let floor = self.table_height + self.config.table_clearance;
        let pre = grasp.pregrasp(self.config.approach_distance);
        let below = |pose: &Pose| model.corners.iter().any(|c| (pose * c).z < floor);
        below(&grasp.pose) || below(&pre)
    }

    /// Whether the hand at `world_from_tcp` touches or lies inside the mesh.
    pub fn hand_collides_at(&self, model: &HandModel, world_from_tcp: &Pose) -> bool {
        self.parts_collide(&model.parts, world_from_tcp)
    }

    fn parts_collide(&self, parts: &[Part], world_from_tcp: &Pose) -> bool {
        let Some(scene) = &self.scene else { return false };
        let scene = scene.as_ref();
        let w = to_parry(world_from_tcp);
        let id = Isometry3::identity();
        // Fingers first (they come last in the list): they hit most often, and `any` stops there.
        parts.iter().rev().any(|(tcp_from_part, shape)| {
            let world_from_part = w * tcp_from_part;
            // Unsupported pairs count as collisions: better a lost candidate than a crash.
            query::intersection_test(&world_from_part, shape.as_ref(), &id, scene).unwrap_or(true) || scene.contains_point(&id, &Point3::from(world_from_part.translation.vector))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grasp::fit::grasp_rotation;
    use parry3d::query::PointQuery;
    use parry3d::shape::TriMeshFlags;

    /// A closed, outward-wound box mesh.
    fn box_mesh(centre: [f64; 3], half: [f64; 3]) -> TriMesh {
        let (v, i) = Cuboid::new(Vector3::new(half[0] as f32, half[1] as f32, half[2] as f32)).to_trimesh();
        let c = Vector3::new(centre[0] as f32, centre[1] as f32, centre[2] as f32);
        let v = v.into_iter().map(|p| p + c).collect();
        TriMesh::with_flags(v, i, TriMeshFlags::ORIENTED).unwrap()
    }

    fn top_grasp(tcp: [f64; 3], width: f64) -> Grasp {
        Grasp { pose: Pose::from_parts(Translation3::new(tcp[0], tcp[1], tcp[2]), grasp_rotation(&-Vector3::z(), 0.0)), width }
    }

    #[test]
    fn box_mesh_is_oriented_outward() {
        let m = box_mesh([0.0; 3], [0.1, 0.1, 0.1]);
        let id = Isometry3::identity();
        assert!(m.contains_point(&id, &Point3::origin()));
        assert!(!m.contains_point(&id, &Point3::new(0.2, 0.0, 0.0)));
    }

    #[test]
    fn hand_vs_a_block_clear_and_overlapping() {
        let hand = HandGeometry::default();
        // A 4 cm block on the table at (0.5, 0, 0..0.04).
        let c = SceneCollider::new(Some(box_mesh([0.5, 0.0, 0.02], [0.02; 3])), 0.0, CollisionConfig::default());
        let open = top_grasp([0.5, 0.0, 0.02], 0.07);
        assert_eq!(c.check(&hand, &open), CollisionReport::default(), "open hand around the block is clear");
        let narrow = top_grasp([0.5, 0.0, 0.02], 0.03);
        let r = c.check(&hand, &narrow);
        assert!(r.at_grasp && r.on_approach, "3 cm opening on a 4 cm block: the fingers land on it");
        // Roll 0 closes along world x: shifted 3 cm along it, one finger lands inside the block.
        assert!((open.closing_axis() - Vector3::x()).norm() < 1e-12);
        let beside = top_grasp([0.53, 0.0, 0.02], 0.07);
        assert!(c.check(&hand, &beside).at_grasp, "shifted along the closing axis, a finger is inside the block");
        // Shifted 3 cm across it, the open fingers straddle the block's side: still clear.
        assert!(!c.check(&hand, &top_grasp([0.5, 0.03, 0.02], 0.07)).at_grasp);
        let far = top_grasp([0.8, 0.0, 0.02], 0.02);
        assert!(!c.collides(&hand, &far));
    }

    #[test]
    fn a_hand_wholly_inside_a_closed_mesh_collides() {
        let hand = HandGeometry::default();
        let c = SceneCollider::new(Some(box_mesh([0.5, 0.0, 0.3], [0.3; 3])), -1.0, CollisionConfig::default());
        let g = top_grasp([0.5, 0.0, 0.3], 0.08);
        let model = HandModel::new(&hand, g.width, 0.1);
        // No part touches a triangle, yet every part is inside.
        let id = Isometry3::identity();
        let mesh = c.scene.as_ref().unwrap().as_ref();
        let w = to_parry(&g.pose);
        assert!(model.parts.iter().all(|(p, s)| !query::intersection_test(&(w * p), s.as_ref(), &id, mesh).unwrap()));
        assert!(model.swept.iter().all(|(p, s)| !query::intersection_test(&(w * p), s.as_ref(), &id, mesh).unwrap()));
        let r = c.check(&hand, &g);
        assert!(r.at_grasp && r.on_approach);
        assert!(c.collides(&hand, &g));
    }

    #[test]
    fn sweep_detects_an_obstacle_on_the_approach_path_only() {
        let hand = HandGeometry::default();
        // A 1 cm cube that the palm passes through between the pre-grasp and the grasp, but
        // which neither end pose touches (the gap between the fingers at the pre-grasp,
        // above the mount at the grasp).
        let c = SceneCollider::new(Some(box_mesh([0.5, 0.0, 0.145], [0.005; 3])), 0.0, CollisionConfig::default());
        let g = top_grasp([0.5, 0.0, 0.02], 0.07);
        let model = HandModel::new(&hand, g.width, 0.1);
        assert!(!c.hand_collides_at(&model, &g.pose));
        assert!(!c.hand_collides_at(&model, &g.pregrasp(0.1)));
        let r = c.check(&hand, &g);
        assert_eq!(r, CollisionReport { at_grasp: false, on_approach: true, below_table: false });
        assert!((0..=50).any(|k| c.hand_collides_at(&model, &g.pregrasp(0.1 * (1.0 - k as f64 / 50.0)))), "a pose on the way hits");
        assert!(c.collides(&hand, &g));
        // Moved aside, out of the swept volume: clear.
        let c2 = SceneCollider::new(Some(box_mesh([0.5, 0.2, 0.145], [0.005; 3])), 0.0, CollisionConfig::default());
        assert!(!c2.collides(&hand, &g));
    }

    #[test]
    fn table_plane() {
        let hand = HandGeometry::default();
        let c = SceneCollider::new(None, 0.0, CollisionConfig::default());
        assert!(!c.collides(&hand, &top_grasp([0.5, 0.0, 0.02], 0.05)));
        // Fingertips reach 9 mm beyond the TCP.
        assert!(c.check(&hand, &top_grasp([0.5, 0.0, 0.005], 0.05)).below_table);
        // Side grasp low over the table: the palm (0.1 m half-length along y) dips below.
        let side = Grasp { pose: Pose::from_parts(Translation3::new(0.5, 0.0, 0.03), grasp_rotation(&Vector3::x(), std::f64::consts::FRAC_PI_2)), width: 0.05 };
        let r = c.check(&hand, &side);
        assert!(r.below_table, "{r:?}");
    }

    #[test]
    fn hand_against_a_reconstructed_scene() {
        use crate::observation::Intrinsics;
        use crate::perception::mesh::SceneMesh;
        use crate::perception::synthetic::{look_at, render_spheres};
        use crate::perception::tsdf::{Tsdf, TsdfConfig};
        let hand = HandGeometry::default();
        let intr = Intrinsics { width: 640, height: 480, fx: 616.0, fy: 616.0, cx: 320.0, cy: 240.0 };
        let cam = look_at(Point3::new(1.05, 0.0, 0.62), Point3::new(0.5, 0.0, 0.0));
        let spheres = [(Point3::new(0.5, 0.0, 0.03), 0.03), (Point3::new(0.5, 0.12, 0.03), 0.03)];
        let (depth, _) = render_spheres(&intr, &cam, &spheres, Some(0.0));
        let tsdf = Tsdf::fuse(&intr, &cam, &depth, TsdfConfig::over_table(0.5, 0.0, 0.0));
        let c = SceneCollider::from_scene_mesh(&SceneMesh::from_tsdf(&tsdf), 0.0, CollisionConfig::default()).unwrap();
        let top = |x: f64, y: f64, z: f64, roll: f64, width: f64| Grasp { pose: Pose::from_parts(Translation3::new(x, y, z), grasp_rotation(&-Vector3::z(), roll)), width };
        let half_pi = std::f64::consts::FRAC_PI_2;
        // Open around the first sphere, closing along world y (fingers beside it, not behind).
        assert!(!c.collides(&hand, &top(0.5, 0.0, 0.03, half_pi, 0.075)));
        // Too narrow: the fingers land in the sphere.
        assert!(c.check(&hand, &top(0.5, 0.0, 0.03, half_pi, 0.03)).at_grasp);
        // Open wide between the two spheres along y: a finger lands in the second one.
        assert!(c.check(&hand, &top(0.5, 0.06, 0.03, half_pi, 0.08)).at_grasp);
        // Free space.
        assert!(!c.collides(&hand, &top(0.5, -0.12, 0.05, 0.0, 0.08)));
    }

    #[test]
    fn swept_volume_agrees_with_dense_pose_sampling() {
        use crate::grasp::{UniformSampler, UniformSamplerConfig};
        use crate::observation::Intrinsics;
        use crate::perception::mesh::SceneMesh;
        use crate::perception::synthetic::{look_at, render_spheres};
        use crate::perception::tsdf::{Tsdf, TsdfConfig};
        let hand = HandGeometry::default();
        let intr = Intrinsics { width: 320, height: 240, fx: 308.0, fy: 308.0, cx: 160.0, cy: 120.0 };
        let cam = look_at(Point3::new(1.05, 0.0, 0.62), Point3::new(0.5, 0.0, 0.0));
        let spheres = [(Point3::new(0.5, 0.0, 0.03), 0.03), (Point3::new(0.5, 0.08, 0.025), 0.025), (Point3::new(0.44, -0.05, 0.03), 0.03)];
        let (depth, mask) = render_spheres(&intr, &cam, &spheres, Some(0.0));
        let clouds = crate::perception::cloud::back_project(&intr, &cam, &depth, &mask);
        let tsdf = Tsdf::fuse(&intr, &cam, &depth, TsdfConfig::over_table(0.5, 0.0, 0.0));
        let c = SceneCollider::from_scene_mesh(&SceneMesh::from_tsdf(&tsdf), 0.0, CollisionConfig::default()).unwrap();
        let s = UniformSampler::new(UniformSamplerConfig { k: 200, ..Default::default() }, hand.clone());
        let (mut n, mut hits, mut only_swept) = (0, 0, 0);
        for g in s.sample_cloud(&clouds[0].points, Point3::new(1.05, 0.0, 0.62), 4) {
            let model = HandModel::new(&hand, g.width, 0.1);
            // Poses every 2 mm from the pre-grasp to the grasp.
            let sampled = (0..=50).any(|k| c.hand_collides_at(&model, &g.pregrasp(0.1 * (1.0 - k as f64 / 50.0))));
            let r = c.check(&hand, &g);
            assert!(!sampled || r.on_approach, "a sampled pose hits but the swept volume does not: {g:?}");
            assert!(!r.at_grasp || r.on_approach);
            assert_eq!(c.collides(&hand, &g), r.any());
            only_swept += (r.on_approach && !sampled) as usize;
            n += 1;
            hits += r.on_approach as usize;
        }
        assert!(hits > 0 && hits < n, "both verdicts occur ({hits}/{n})");
        // Hits between the 2 mm samples only: rare.
        assert!(only_swept * 50 <= n, "{only_swept} of {n}");
    }
}
