//! Triangle meshes: mass properties of closed meshes (signed tetrahedra), topology and
//! convexity checks, orientation repair and rigid transforms.
use crate::math::Pose;
use nalgebra::{Matrix3, Point3, Vector3};
use std::collections::{BTreeMap, HashMap, VecDeque};

/// An indexed triangle mesh in metres. Closed meshes have outward-facing,
/// counter-clockwise (seen from outside) triangles.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    /// Vertex positions.
    pub vertices: Vec<[f64; 3]>,
    /// Triangles as indices into `vertices`.
    pub faces: Vec<[u32; 3]>,
}

/// Volume, centroid and second moments of a closed mesh of unit density.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Enclosed volume, m^3 (negative when the faces point inwards).
    pub volume: f64,
    /// Centroid of the enclosed volume.
    pub centroid: [f64; 3],
    /// Inertia tensor per unit density about the centroid, as
    /// (ixx, iyy, izz, ixy, ixz, iyz); off-diagonals are tensor elements (ixy = -∫xy dV),
    /// the URDF and MuJoCo `fullinertia` convention.
    pub inertia: [f64; 6],
}

fn v3(p: [f64; 3]) -> Vector3<f64> {
    Vector3::new(p[0], p[1], p[2])
}

impl TriMesh {
    /// Builds a mesh from vertices and faces.
    pub fn new(vertices: Vec<[f64; 3]>, faces: Vec<[u32; 3]>) -> Self {
        TriMesh { vertices, faces }
    }

    /// Appends another mesh (as a separate component).
    pub fn append(&mut self, other: &TriMesh) {
        let base = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        self.faces.extend(other.faces.iter().map(|f| [f[0] + base, f[1] + base, f[2] + base]));
    }

    /// Axis-aligned bounding box (min, max); zeros for an empty mesh.
    pub fn aabb(&self) -> ([f64; 3], [f64; 3]) {
        if self.vertices.is_empty() {
            return ([0.0; 3], [0.0; 3]);
        }
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for v in &self.vertices {
            for k in 0..3 {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        (lo, hi)
    }

    /// The mesh with every vertex mapped through `pose`.
    pub fn transformed(&self, pose: &Pose) -> TriMesh {
        let vertices = self
            .vertices
            .iter()
            .map(|p| {
                let q = pose * Point3::new(p[0], p[1], p[2]);
                [q.x, q.y, q.z]
            })
            .collect();
        TriMesh { vertices, faces: self.faces.clone() }
    }

    /// The mesh scaled per axis (a negative product of scales flips the winding back).
    pub fn scaled(&self, s: [f64; 3]) -> TriMesh {
        let vertices = self.vertices.iter().map(|p| [p[0] * s[0], p[1] * s[1], p[2] * s[2]]).collect();
        let mut m = TriMesh { vertices, faces: self.faces.clone() };
        if s[0] * s[1] * s[2] < 0.0 {
            m.flip();
        }
        m
    }

    /// The mesh translated by `d`.
    pub fn translated(&self, d: [f64; 3]) -> TriMesh {
        let vertices = self.vertices.iter().map(|p| [p[0] + d[0], p[1] + d[1], p[2] + d[2]]).collect();
        TriMesh { vertices, faces: self.faces.clone() }
    }

    /// Reverses the winding of every face.
    pub fn flip(&mut self) {
        for f in &mut self.faces {
            f.swap(1, 2);
        }
    }

    /// Rounds every coordinate to `decimals` decimal places (what an OBJ file will store),
    /// turning -0 into 0.
    pub fn round_to(&mut self, decimals: i32) {
        let s = 10f64.powi(decimals);
        for v in &mut self.vertices {
            for c in v.iter_mut() {
                let r = (*c * s).round() / s;
                *c = if r == 0.0 { 0.0 } else { r };
            }
        }
    }

    /// Removes faces that repeat a vertex index (degenerate fans at lathe poles).
    pub fn drop_degenerate_faces(&mut self) {
        self.faces.retain(|f| f[0] != f[1] && f[1] != f[2] && f[0] != f[2]);
    }

    /// Checks every face index is in range.
    pub fn indices_valid(&self) -> bool {
        let n = self.vertices.len() as u32;
        self.faces.iter().all(|f| f.iter().all(|&i| i < n))
    }

    /// Volume, centroid and inertia per unit density (signed tetrahedra from the origin;
    /// exact for closed, consistently oriented meshes).
    pub fn mass_properties(&self) -> MassProperties {
        // Covariance of the canonical tetrahedron (0, e1, e2, e3).
        let canon = Matrix3::new(2.0, 1.0, 1.0, 1.0, 2.0, 1.0, 1.0, 1.0, 2.0) / 120.0;
        let mut vol = 0.0;
        let mut first = Vector3::zeros();
        let mut cov = Matrix3::zeros();
        for f in &self.faces {
            let a = v3(self.vertices[f[0] as usize]);
            let b = v3(self.vertices[f[1] as usize]);
            let c = v3(self.vertices[f[2] as usize]);
            let m = Matrix3::from_columns(&[a, b, c]);
            let det = m.determinant();
            vol += det / 6.0;
            first += det / 24.0 * (a + b + c);
            cov += det * m * canon * m.transpose();
        }
        let centroid = if vol.abs() > 0.0 { first / vol } else { Vector3::zeros() };
        // Second moment about the centroid (parallel axis), then inertia = tr(C) I - C.
        let cov_c = cov - vol * centroid * centroid.transpose();
        let inertia = Matrix3::identity() * cov_c.trace() - cov_c;
        MassProperties { volume: vol, centroid: [centroid.x, centroid.y, centroid.z], inertia: [inertia[(0, 0)], inertia[(1, 1)], inertia[(2, 2)], inertia[(0, 1)], inertia[(0, 2)], inertia[(1, 2)]] }
    }

    /// Signed enclosed volume (positive when the faces point outwards).
    pub fn volume(&self) -> f64 {
        self.mass_properties().volume
    }

    /// Number of directed-edge defects: 0 means closed, two-manifold and consistently
    /// oriented (every directed edge once, its reverse exactly once).
    pub fn open_edges(&self) -> usize {
        let mut count: HashMap<(u32, u32), i32> = HashMap::new();
        for f in &self.faces {
            for k in 0..3 {
                *count.entry((f[k], f[(k + 1) % 3])).or_insert(0) += 1;
            }
        }
        let mut bad = 0;
        for (&(a, b), &n) in &count {
            let back = count.get(&(b, a)).copied().unwrap_or(0);
            if n != 1 || back != 1 {
                bad += 1;
            }
        }
        bad
    }

    /// True when the mesh is closed, manifold and consistently oriented.
    pub fn is_closed(&self) -> bool {
        !self.faces.is_empty() && self.indices_valid() && self.open_edges() == 0
    }

    /// Largest distance of any vertex outside any face plane (0 for a convex mesh; faces
    /// with near-zero area are ignored). Meaningful for outward-oriented meshes.
    pub fn convexity_violation(&self) -> f64 {
        let mut worst: f64 = 0.0;
        for f in &self.faces {
            let a = v3(self.vertices[f[0] as usize]);
            let b = v3(self.vertices[f[1] as usize]);
            let c = v3(self.vertices[f[2] as usize]);
            let n = (b - a).cross(&(c - a));
            let len = n.norm();
            if len < 1e-14 {
                continue;
            }
            let n = n / len;
            for p in &self.vertices {
                worst = worst.max(n.dot(&(v3(*p) - a)));
            }
        }
        worst
    }

    /// True when every vertex lies on the inner side of every face plane within `tol` metres.
    pub fn is_convex(&self, tol: f64) -> bool {
        self.indices_valid() && !self.faces.is_empty() && self.convexity_violation() <= tol
    }

    /// Makes the winding consistent across shared edges (breadth-first over each connected
    /// component), then flips components with negative volume so the mesh faces outwards.
    pub fn orient_outward(&mut self) {
        let mut edge_faces: BTreeMap<(u32, u32), Vec<usize>> = BTreeMap::new();
        for (i, f) in self.faces.iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (f[k], f[(k + 1) % 3]);
                edge_faces.entry((a.min(b), a.max(b))).or_default().push(i);
            }
        }
        let nf = self.faces.len();
        let mut seen = vec![false; nf];
        for start in 0..nf {
            if seen[start] {
                continue;
            }
            seen[start] = true;
            let mut component = vec![start];
            let mut queue = VecDeque::from([start]);
            while let Some(i) = queue.pop_front() {
                let f = self.faces[i];
                for k in 0..3 {
                    let (a, b) = (f[k], f[(k + 1) % 3]);
                    for &j in &edge_faces[&(a.min(b), a.max(b))] {
                        if seen[j] {
                            continue;
                        }
                        let g = self.faces[j];
                        let same_dir = (0..3).any(|m| g[m] == a && g[(m + 1) % 3] == b);
                        if same_dir {
                            self.faces[j].swap(1, 2);
                        }
                        seen[j] = true;
                        component.push(j);
                        queue.push_back(j);
                    }
                }
            }
            let part = TriMesh { vertices: self.vertices.clone(), faces: component.iter().map(|&i| self.faces[i]).collect() };
            if part.volume() < 0.0 {
                for &i in &component {
                    self.faces[i].swap(1, 2);
                }
            }
        }
    }

    /// Merges vertices closer than `tol` (grid hashing, first occurrence wins) and drops the
    /// faces that become degenerate.
    pub fn weld(&mut self, tol: f64) {
        let mut map: HashMap<[i64; 3], u32> = HashMap::new();
        let mut new_vertices = Vec::new();
        let mut remap = Vec::with_capacity(self.vertices.len());
        for v in &self.vertices {
            let key = [(v[0] / tol).round() as i64, (v[1] / tol).round() as i64, (v[2] / tol).round() as i64];
            let idx = *map.entry(key).or_insert_with(|| {
                new_vertices.push(*v);
                (new_vertices.len() - 1) as u32
            });
            remap.push(idx);
        }
        self.vertices = new_vertices;
        for f in &mut self.faces {
            *f = [remap[f[0] as usize], remap[f[1] as usize], remap[f[2] as usize]];
        }
        self.drop_degenerate_faces();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::shapes;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(1e-30)
    }

    #[test]
    fn box_mass_properties_match_analytic() {
        let (a, b, c) = (0.06, 0.03, 0.02);
        let m = shapes::cuboid([a, b, c]).translated([0.1, -0.2, 0.3]);
        assert!(m.is_closed());
        let mp = m.mass_properties();
        let v = a * b * c;
        assert!(close(mp.volume, v, 1e-12));
        for (x, y) in mp.centroid.iter().zip([0.1, -0.2, 0.3]) {
            assert!((x - y).abs() < 1e-12);
        }
        assert!(close(mp.inertia[0], v * (b * b + c * c) / 12.0, 1e-9));
        assert!(close(mp.inertia[1], v * (a * a + c * c) / 12.0, 1e-9));
        assert!(close(mp.inertia[2], v * (a * a + b * b) / 12.0, 1e-9));
        for k in 3..6 {
            assert!(mp.inertia[k].abs() < 1e-15);
        }
    }

    #[test]
    fn cylinder_mass_properties_converge_to_analytic() {
        let (r, h) = (0.033, 0.101);
        let m = shapes::cylinder(r, h, 256);
        assert!(m.is_closed());
        let mp = m.mass_properties();
        let v = std::f64::consts::PI * r * r * h;
        assert!(close(mp.volume, v, 1e-3));
        assert!(close(mp.inertia[0], v * (3.0 * r * r + h * h) / 12.0, 1e-3));
        assert!(close(mp.inertia[1], v * (3.0 * r * r + h * h) / 12.0, 1e-3));
        assert!(close(mp.inertia[2], v * r * r / 2.0, 2e-3));
        // Exact for the inscribed polygon: area n/2 r^2 sin(2pi/n).
        let n = 256.0;
        let poly = 0.5 * n * r * r * (2.0 * std::f64::consts::PI / n).sin() * h;
        assert!(close(mp.volume, poly, 1e-12));
    }

    #[test]
    fn rotated_box_has_products_of_inertia_with_tensor_sign() {
        // A thin rod along (1,1,0): ixy = -∫xy dV must be negative.
        let rod = shapes::cuboid([0.1, 0.01, 0.01]);
        let pose = Pose::from_parts(nalgebra::Translation3::identity(), nalgebra::UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_4));
        let mp = rod.transformed(&pose).mass_properties();
        assert!(mp.inertia[3] < 0.0);
    }

    #[test]
    fn orient_outward_repairs_flipped_faces() {
        let mut m = shapes::cuboid([0.02, 0.03, 0.04]);
        m.faces[3].swap(1, 2);
        m.faces[7].swap(0, 1);
        m.flip();
        assert!(!m.is_closed() || m.volume() < 0.0);
        m.orient_outward();
        assert!(m.is_closed());
        assert!(m.volume() > 0.0);
    }

    #[test]
    fn open_mesh_is_detected() {
        let mut m = shapes::cuboid([0.02, 0.03, 0.04]);
        m.faces.pop();
        assert!(!m.is_closed());
    }

    #[test]
    fn convexity_check_separates_box_and_arch_profile() {
        assert!(shapes::cuboid([0.02, 0.03, 0.04]).is_convex(1e-12));
        let l = shapes::prism(&[[0.0, 0.0], [0.02, 0.0], [0.02, 0.01], [0.01, 0.01], [0.01, 0.02], [0.0, 0.02]], 0.01);
        assert!(l.is_closed());
        assert!(!l.is_convex(1e-6));
    }
}
