//! Convex decomposition of a non-convex collision mesh: MuJoCo collides with the convex hull
//! of every mesh, so a user's L-bracket or mug given as one mesh would collide as a solid
//! lump. parry3d's VHACD splits it into convex parts, which are cached beside the mesh
//! (`<mesh file>.parts/`: `part_NNN.obj` and `decomposition.json`, keyed by a hash of the
//! mesh as loaded, scale included), with how far the parts differ from the mesh.
use super::error::ObjectError;
use super::hull::convex_hull;
use super::mesh::TriMesh;
use super::obj::{read_obj, write_obj};
use parry3d::math::Point;
use parry3d::query::PointQuery;
use parry3d::shape::{TriMesh as ParryMesh, TriMeshFlags};
use parry3d::transformation::vhacd::{VHACDParameters, VHACD};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

/// VHACD's voxel resolution along the mesh's longest side.
const RESOLUTION: u32 = 64;
/// Largest concavity (relative to the mesh's size) a part may keep.
const CONCAVITY: f32 = 0.0025;
/// At most this many parts (MuJoCo's collision cost grows with them).
const MAX_PARTS: u32 = 16;

/// What `decomposition.json` records: the parts' source and their error against the mesh.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DecompositionReport {
    /// sha256 of the mesh as loaded (vertices after scaling, faces): the cache key.
    pub mesh_key: String,
    /// "parry3d VHACD" and its settings.
    pub method: String,
    /// Convex parts written.
    pub parts: usize,
    /// Volume the mesh encloses, m^3.
    pub mesh_volume_m3: f64,
    /// Sum of the parts' volumes, m^3 (above the mesh's: the parts overlap or bulge).
    pub parts_volume_m3: f64,
    /// Largest distance of a part's vertex outside the mesh, mm: how far the collision
    /// shape stands proud of the surface.
    pub max_outside_mm: f64,
}

/// The folder holding the parts of `mesh_file`.
pub fn parts_dir(mesh_file: &Path) -> PathBuf {
    let name = mesh_file.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    mesh_file.with_file_name(format!("{name}.parts"))
}

/// The convex parts of `mesh` (loaded from `mesh_file`), from the cache beside the file when
/// it holds this mesh's, else decomposed and written there (a folder that cannot be written
/// only costs the cache). Returns the parts and the report.
pub fn convex_parts(mesh_file: &Path, mesh: &TriMesh) -> Result<(Vec<TriMesh>, DecompositionReport), ObjectError> {
    let key = mesh_key(mesh);
    let dir = parts_dir(mesh_file);
    if let Some(cached) = read_cache(&dir, &key) {
        return Ok(cached);
    }
    let (parts, report) = decompose(mesh_file, mesh, key)?;
    let _ = write_cache(&dir, &parts, &report);
    Ok((parts, report))
}

fn mesh_key(mesh: &TriMesh) -> String {
    let mut h = Sha256::new();
    for v in &mesh.vertices {
        for c in v {
            h.update(c.to_le_bytes());
        }
    }
    for f in &mesh.faces {
        for i in f {
            h.update(i.to_le_bytes());
        }
    }
    format!("{:x}", h.finalize())
}

/// The mesh's vertices as parry's (single-precision) points.
fn parry_points(mesh: &TriMesh) -> Vec<Point<f32>> {
    mesh.vertices.iter().map(|v| Point::new(v[0] as f32, v[1] as f32, v[2] as f32)).collect()
}

fn decompose(mesh_file: &Path, mesh: &TriMesh, mesh_key: String) -> Result<(Vec<TriMesh>, DecompositionReport), ObjectError> {
    let invalid = |message: String| ObjectError::Invalid { path: mesh_file.to_path_buf(), message };
    let points = parry_points(mesh);
    let params = VHACDParameters { resolution: RESOLUTION, concavity: CONCAVITY, max_convex_hulls: MAX_PARTS, ..VHACDParameters::default() };
    let vhacd = VHACD::decompose(&params, &points, &mesh.faces, false);
    let mut parts = Vec::new();
    for (vertices, _) in vhacd.compute_convex_hulls(params.convex_hull_downsampling) {
        let pts: Vec<[f64; 3]> = vertices.iter().map(|p| [p.x as f64, p.y as f64, p.z as f64]).collect();
        // Our own hull: a closed, outward, convex mesh that passes the loader's checks.
        if let Some(mut hull) = convex_hull(&pts) {
            hull.orient_outward();
            if hull.volume() > 0.0 {
                parts.push(hull);
            }
        }
    }
    if parts.is_empty() {
        return Err(invalid("convex decomposition (VHACD) found no parts: is the collision mesh closed?".into()));
    }
    let max_outside_mm = max_outside(mesh, &parts).map_err(|e| invalid(format!("measuring the convex parts against the mesh: {e}")))? * 1e3;
    let report = DecompositionReport {
        mesh_key,
        method: format!("parry3d VHACD (resolution {RESOLUTION}, concavity {CONCAVITY}, at most {MAX_PARTS} parts)"),
        parts: parts.len(),
        mesh_volume_m3: mesh.volume(),
        parts_volume_m3: parts.iter().map(TriMesh::volume).sum(),
        max_outside_mm,
    };
    Ok((parts, report))
}

/// Largest distance of a part vertex outside the (closed, outward) mesh, metres.
fn max_outside(mesh: &TriMesh, parts: &[TriMesh]) -> Result<f64, String> {
    let solid = ParryMesh::with_flags(parry_points(mesh), mesh.faces.clone(), TriMeshFlags::ORIENTED).map_err(|e| e.to_string())?;
    let id = nalgebra::Isometry3::identity();
    let mut worst = 0.0f64;
    for v in parts.iter().flat_map(|p| &p.vertices) {
        let p = Point::new(v[0] as f32, v[1] as f32, v[2] as f32);
        let proj = solid.project_point(&id, &p, true);
        if !proj.is_inside {
            worst = worst.max((proj.point - p).norm() as f64);
        }
    }
    Ok(worst)
}

fn read_cache(dir: &Path, key: &str) -> Option<(Vec<TriMesh>, DecompositionReport)> {
    let report: DecompositionReport = serde_json::from_str(&std::fs::read_to_string(dir.join("decomposition.json")).ok()?).ok()?;
    if report.mesh_key != key {
        return None;
    }
    let parts: Option<Vec<TriMesh>> = (0..report.parts).map(|i| read_obj(&dir.join(format!("part_{i:03}.obj"))).ok()).collect();
    Some((parts?, report))
}

fn write_cache(dir: &Path, parts: &[TriMesh], report: &DecompositionReport) -> Result<(), ObjectError> {
    let io = |source| ObjectError::Io { path: dir.to_path_buf(), source };
    std::fs::create_dir_all(dir).map_err(io)?;
    for (i, p) in parts.iter().enumerate() {
        write_obj(&dir.join(format!("part_{i:03}.obj")), p, &format!("convex part {i} of {} ({})", parts.len(), report.method))?;
    }
    // The report last: a cache is only read once it is whole.
    let json = serde_json::to_string_pretty(report).expect("a report serialises");
    crate::files::write_atomic(&dir.join("decomposition.json"), (json + "\n").as_bytes()).map_err(|source| ObjectError::Io { path: dir.join("decomposition.json"), source })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::objects::shapes;

    /// An L of two boxes (6 x 2 x 2 cm and 2 x 2 x 4 cm) welded into one closed mesh.
    pub(crate) fn l_bracket() -> TriMesh {
        // Extruded L profile in x-z, 2 cm deep along y.
        let profile = [[0.0, 0.0], [0.06, 0.0], [0.06, 0.02], [0.02, 0.02], [0.02, 0.06], [0.0, 0.06]];
        shapes::profile_to_xz(&shapes::prism(&profile, 0.02))
    }

    #[test]
    fn an_l_bracket_is_split_into_convex_parts_close_to_it_and_cached() {
        let mesh = l_bracket();
        assert!(mesh.is_closed() && mesh.convexity_violation() > 1e-3, "the test mesh is closed and not convex");
        let dir_scratch = tempfile::tempdir().unwrap();
        let dir = dir_scratch.path().join("clutterbench-vhacd");
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("bracket.obj");
        let (parts, report) = convex_parts(&file, &mesh).unwrap();
        assert!(parts.len() >= 2, "{report:?}");
        for p in &parts {
            assert!(p.is_closed() && p.is_convex(1e-6), "every part is a closed convex mesh");
        }
        // The parts cover the L without its hull's empty corner (4 x 4 cm of it).
        let hull = convex_hull(&mesh.vertices).unwrap();
        assert!(report.parts_volume_m3 < hull.volume() - 0.5 * (0.5 * 0.04 * 0.04 * 0.02), "{report:?}");
        assert!(report.parts_volume_m3 > 0.9 * report.mesh_volume_m3, "{report:?}");
        assert!(report.max_outside_mm < 3.0, "{report:?}");
        // Cached: read back as written; another mesh misses the cache.
        assert!(parts_dir(&file).join("decomposition.json").exists());
        let (again, r2) = convex_parts(&file, &mesh).unwrap();
        assert_eq!((again.len(), &r2), (parts.len(), &report));
        assert!(read_cache(&parts_dir(&file), &mesh_key(&mesh.scaled([2.0, 1.0, 1.0]))).is_none());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
