//! Isosurface of a [`Tsdf`] (its zero level) as a triangle mesh, via `fast-surface-nets`
//! (naive surface nets: shared vertices, one quad per sign change). The field is padded with
//! one layer of +1 (free) on every side, so the mesh is closed; triangles are wound
//! counter-clockwise seen from outside (outward normals), as parry's `ORIENTED` flag expects.
use super::tsdf::Tsdf;
use fast_surface_nets::ndshape::{RuntimeShape, Shape};
use fast_surface_nets::{surface_nets, SurfaceNetsBuffer};
use nalgebra::{Point3, Vector3};
use parry3d::shape::{TriMesh, TriMeshFlags};

/// A triangle mesh in the world frame (f32, parry's precision).
#[derive(Clone, Debug, Default)]
pub struct SceneMesh {
    /// Vertex positions, metres.
    pub vertices: Vec<Point3<f32>>,
    /// Triangles (indices into `vertices`), counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

/// Why a mesh could not become a parry TriMesh.
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The TSDF held no surface (nothing seen inside the workspace box).
    #[error("the scene mesh is empty: no surface inside the TSDF box")]
    Empty,
    /// parry refused the mesh.
    #[error("parry rejected the scene mesh: {0:?}")]
    Parry(parry3d::shape::TriMeshBuilderError),
}

impl SceneMesh {
    /// Extracts the zero level of a TSDF.
    pub fn from_tsdf(tsdf: &Tsdf) -> Self {
        let [nx, ny, nz] = tsdf.dims;
        let (px, py, pz) = (nx as u32 + 2, ny as u32 + 2, nz as u32 + 2);
        let shape = RuntimeShape::<u32, 3>::new([px, py, pz]);
        let mut padded = vec![1.0f32; shape.usize()];
        for k in 0..nz {
            for j in 0..ny {
                let src = tsdf.index(0, j, k);
                let dst = shape.linearize([1, j as u32 + 1, k as u32 + 1]) as usize;
                padded[dst..dst + nx].copy_from_slice(&tsdf.values[src..src + nx]);
            }
        }
        let mut buf = SurfaceNetsBuffer::default();
        surface_nets(&padded, &shape, [0; 3], [px - 1, py - 1, pz - 1], &mut buf);
        // Padded sample (a, b, c) is voxel (a - 1, b - 1, c - 1), centred at lo + (i + 1/2) h.
        let h = tsdf.config.voxel;
        let lo = Vector3::from(tsdf.config.lo);
        let vertices: Vec<Point3<f32>> = buf
            .positions
            .iter()
            .map(|p| {
                let w = lo + Vector3::new(p[0] as f64 - 0.5, p[1] as f64 - 0.5, p[2] as f64 - 0.5) * h;
                Point3::new(w.x as f32, w.y as f32, w.z as f32)
            })
            .collect();
        let mut triangles: Vec<[u32; 3]> = buf.indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
        let mut mesh = SceneMesh { vertices, triangles: Vec::new() };
        // Enforce outward winding: a closed mesh with outward normals has positive volume.
        mesh.triangles = std::mem::take(&mut triangles);
        if mesh.signed_volume() < 0.0 {
            for t in &mut mesh.triangles {
                t.swap(1, 2);
            }
        }
        mesh
    }

    /// Signed enclosed volume (positive for a closed mesh wound outward), cubic metres.
    pub fn signed_volume(&self) -> f64 {
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| self.vertices[i as usize].coords.cast::<f64>());
                a.dot(&b.cross(&c)) / 6.0
            })
            .sum()
    }

    /// The mesh as a parry TriMesh with pseudo-normals (`ORIENTED`), so that
    /// `contains_point` tells inside from outside; its BVH is built here, once.
    pub fn to_trimesh(&self) -> Result<TriMesh, MeshError> {
        if self.triangles.is_empty() {
            return Err(MeshError::Empty);
        }
        TriMesh::with_flags(
            self.vertices.clone(),
            self.triangles.clone(),
            // Surface nets already shares vertices: no merging pass needed.
            TriMeshFlags::ORIENTED,
        )
        .map_err(MeshError::Parry)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::observation::Intrinsics;
    use crate::perception::synthetic::{look_at, render_spheres};
    use crate::perception::tsdf::TsdfConfig;
    use parry3d::query::PointQuery;

    #[test]
    fn sphere_mesh_has_the_right_radius_within_a_voxel() {
        let (c, r) = (Point3::new(0.5, 0.02, 0.06), 0.05);
        let cam = look_at(Point3::new(0.9, 0.05, 0.55), Point3::new(0.5, 0.0, 0.0));
        let intr = Intrinsics { width: 640, height: 480, fx: 616.0, fy: 616.0, cx: 320.0, cy: 240.0 };
        let (depth, _) = render_spheres(&intr, &cam, &[(c, r)], Some(0.0));
        let cfg = TsdfConfig { occluded_depth: f64::INFINITY, ..TsdfConfig::over_table(0.5, 0.0, 0.0) };
        let tsdf = Tsdf::fuse(&intr, &cam, &depth, cfg);
        let mesh = SceneMesh::from_tsdf(&tsdf);
        assert!(!mesh.triangles.is_empty());
        assert!(mesh.signed_volume() > 0.0);
        // Vertices on the seen cap (facing the camera, away from the silhouette and shadow).
        let eye = cam.translation.vector;
        let to_eye = (Point3::from(eye) - c).normalize();
        let mut n = 0;
        for v in &mesh.vertices {
            let p = v.cast::<f64>();
            let d = p - c;
            if d.norm() < 2.0 * r && d.normalize().dot(&to_eye) > 0.5 {
                let err = (d.norm() - r).abs();
                assert!(err <= cfg.voxel, "vertex {p} off the sphere by {err}");
                n += 1;
            }
        }
        assert!(n > 500, "only {n} cap vertices");
        // Closed and oriented: the centre is inside, a point above is not.
        let tri = mesh.to_trimesh().unwrap();
        let id = parry3d::math::Isometry::identity();
        assert!(tri.contains_point(&id, &Point3::new(0.5, 0.02, 0.06)));
        assert!(!tri.contains_point(&id, &Point3::new(0.5, 0.02, 0.2)));
    }

    #[test]
    fn scattered_dropouts_leave_the_mesh_intact() {
        let (c, r) = (Point3::new(0.5, 0.0, 0.04), 0.04);
        let cam = look_at(Point3::new(1.05, 0.0, 0.62), Point3::new(0.5, 0.0, 0.0));
        let intr = Intrinsics { width: 640, height: 480, fx: 616.0, fy: 616.0, cx: 320.0, cy: 240.0 };
        let (mut depth, _) = render_spheres(&intr, &cam, &[(c, r)], Some(0.0));
        let cfg = TsdfConfig::over_table(0.5, 0.0, 0.0);
        let clean = SceneMesh::from_tsdf(&Tsdf::fuse(&intr, &cam, &depth, cfg)).signed_volume();
        // Drop every 7th pixel (no two neighbours in a row are both dropped).
        for (k, d) in depth.iter_mut().enumerate() {
            if k % 7 == 0 {
                *d = 0.0;
            }
        }
        let holed = SceneMesh::from_tsdf(&Tsdf::fuse(&intr, &cam, &depth, cfg));
        let v = holed.signed_volume();
        assert!((v - clean).abs() < 0.02 * clean, "volume {v} vs {clean}");
        let tri = holed.to_trimesh().unwrap();
        assert!(tri.contains_point(&parry3d::math::Isometry::identity(), &Point3::new(0.5, 0.0, 0.04)));
    }
}
