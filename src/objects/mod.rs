//! The object library: generated meshes, URDF files, and their loader.
//! (Stand-in for the types until the generator lands; the generator branch replaces this.)
use crate::math::Pose;
use std::path::PathBuf;

/// A closed triangle mesh, counter-clockwise outward faces, metres.
#[derive(Clone, Debug, Default)]
pub struct TriMesh {
    /// Vertex positions.
    pub vertices: Vec<[f64; 3]>,
    /// Triangles as vertex indices.
    pub faces: Vec<[u32; 3]>,
}

/// One convex collision primitive.
#[derive(Clone, Debug)]
pub enum CollisionShape {
    /// A box with the given half extents.
    Box {
        /// Half extents along the part's x, y, z.
        half_extents: [f64; 3],
    },
    /// A cylinder along the part's z.
    Cylinder {
        /// Radius.
        radius: f64,
        /// Full length.
        length: f64,
    },
    /// A sphere.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// A convex mesh.
    ConvexMesh(TriMesh),
}

/// A convex collision part placed in the link frame.
#[derive(Clone, Debug)]
pub struct CollisionPart {
    /// Pose of the part in the link frame.
    pub origin: Pose,
    /// The shape.
    pub shape: CollisionShape,
}

/// A surface material with its friction.
#[derive(Clone, Debug)]
pub struct Material {
    /// Material name.
    pub name: String,
    /// Sliding, torsional, rolling friction.
    pub friction: [f64; 3],
}

/// One object kind.
#[derive(Clone, Debug)]
pub struct ObjectKind {
    /// Name.
    pub name: String,
    /// Set.
    pub set: String,
    /// URDF path.
    pub urdf_path: PathBuf,
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass, link frame.
    pub com: [f64; 3],
    /// Inertia about the COM: ixx, iyy, izz, ixy, ixz, iyz.
    pub inertia: [f64; 6],
    /// Material.
    pub material: Material,
    /// Colour.
    pub rgba: [f64; 4],
    /// Visual mesh.
    pub visual: TriMesh,
    /// Convex collision parts.
    pub collision: Vec<CollisionPart>,
}

impl ObjectKind {
    /// Radius of a sphere about the link origin that holds the whole visual mesh.
    pub fn bounding_radius(&self) -> f64 {
        self.visual.vertices.iter().map(|v| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()).fold(0.0, f64::max)
    }
}
