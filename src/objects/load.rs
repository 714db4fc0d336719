//! Loads object kinds from URDF files (urdf-rs 0.10): one link, an `<inertial>`, one or more
//! `<visual>` (merged into one closed surface), a material from the friction table, and
//! convex `<collision>` parts (box, cylinder, sphere, capsule or OBJ mesh). Never panics on
//! bad input: every problem is an [`ObjectError`] naming the file.
use super::error::ObjectError;
use super::kind::{CollisionPart, CollisionShape, ObjectKind};
use super::material::{known_materials, material};
use super::mesh::TriMesh;
use super::obj::read_obj;
use super::shapes;
use crate::math::Pose;
use nalgebra::{Matrix3, Translation3, UnitQuaternion};
use std::path::{Path, PathBuf};

/// Segments used when a URDF primitive visual (cylinder, sphere, capsule) is meshed.
const PRIMITIVE_SEGMENTS: usize = 32;

/// The committed object library folder (`objects/` at the crate root).
pub fn library_dir() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/objects"))
}

fn pose_of(o: &urdf_rs::Pose) -> Pose {
    Pose::from_parts(
        Translation3::new(o.xyz[0], o.xyz[1], o.xyz[2]),
        UnitQuaternion::from_euler_angles(o.rpy[0], o.rpy[1], o.rpy[2]),
    )
}

fn invalid(path: &Path, message: impl Into<String>) -> ObjectError {
    ObjectError::Invalid { path: path.to_path_buf(), message: message.into() }
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Resolves a URDF mesh file name relative to the URDF's folder; only local OBJ files.
fn mesh_path(urdf: &Path, filename: &str) -> Result<PathBuf, ObjectError> {
    if filename.starts_with("package://") {
        return Err(invalid(urdf, format!("mesh '{filename}': package:// paths are not supported; use a path relative to the URDF file")));
    }
    let name = filename.strip_prefix("file://").unwrap_or(filename);
    let p = Path::new(name);
    let full = if p.is_absolute() { p.to_path_buf() } else { urdf.parent().unwrap_or(Path::new(".")).join(p) };
    let is_obj = full.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("obj"));
    if !is_obj {
        return Err(invalid(urdf, format!("mesh '{filename}': only Wavefront .obj meshes are supported")));
    }
    if !full.is_file() {
        return Err(ObjectError::MissingMesh { path: urdf.to_path_buf(), mesh: full });
    }
    Ok(full)
}

fn load_mesh(urdf: &Path, filename: &str, scale: Option<urdf_rs::Vec3>) -> Result<(TriMesh, PathBuf), ObjectError> {
    let full = mesh_path(urdf, filename)?;
    let mut m = read_obj(&full)?;
    if let Some(s) = scale {
        if !finite(&s.0) || s.0.contains(&0.0) {
            return Err(invalid(urdf, format!("mesh '{filename}': bad scale {:?}", s.0)));
        }
        m = m.scaled(s.0);
    }
    Ok((m, full))
}

fn positive(urdf: &Path, what: &str, vals: &[f64]) -> Result<(), ObjectError> {
    if vals.iter().all(|&x| x.is_finite() && x > 0.0) {
        Ok(())
    } else {
        Err(invalid(urdf, format!("{what}: dimensions must be positive, found {vals:?}")))
    }
}

/// A closed mesh of a URDF geometry (primitives are meshed), in the element's frame.
fn geometry_mesh(urdf: &Path, g: &urdf_rs::Geometry) -> Result<TriMesh, ObjectError> {
    Ok(match g {
        urdf_rs::Geometry::Box { size } => {
            positive(urdf, "visual box", &size.0)?;
            shapes::cuboid(size.0)
        }
        urdf_rs::Geometry::Cylinder { radius, length } => {
            positive(urdf, "visual cylinder", &[*radius, *length])?;
            shapes::cylinder(*radius, *length, PRIMITIVE_SEGMENTS)
        }
        urdf_rs::Geometry::Sphere { radius } => {
            positive(urdf, "visual sphere", &[*radius])?;
            shapes::ellipsoid([*radius; 3], PRIMITIVE_SEGMENTS, PRIMITIVE_SEGMENTS / 2)
        }
        urdf_rs::Geometry::Capsule { radius, length } => {
            positive(urdf, "visual capsule", &[*radius, *length])?;
            shapes::capsule(*radius, *length, PRIMITIVE_SEGMENTS)
        }
        urdf_rs::Geometry::Mesh { filename, scale } => load_mesh(urdf, filename, *scale)?.0,
    })
}

fn collision_part(urdf: &Path, index: usize, c: &urdf_rs::Collision) -> Result<CollisionPart, ObjectError> {
    if !finite(&c.origin.xyz.0) || !finite(&c.origin.rpy.0) {
        return Err(invalid(urdf, format!("collision {index}: non-finite origin")));
    }
    let origin = pose_of(&c.origin);
    let what = format!("collision {index}");
    let shape = match &c.geometry {
        urdf_rs::Geometry::Box { size } => {
            positive(urdf, &what, &size.0)?;
            CollisionShape::Box { half_extents: size.0.map(|x| x / 2.0) }
        }
        urdf_rs::Geometry::Cylinder { radius, length } => {
            positive(urdf, &what, &[*radius, *length])?;
            CollisionShape::Cylinder { radius: *radius, length: *length }
        }
        urdf_rs::Geometry::Sphere { radius } => {
            positive(urdf, &what, &[*radius])?;
            CollisionShape::Sphere { radius: *radius }
        }
        // No capsule shape in the collision model: a convex mesh stands in.
        urdf_rs::Geometry::Capsule { radius, length } => {
            positive(urdf, &what, &[*radius, *length])?;
            CollisionShape::ConvexMesh(shapes::capsule(*radius, *length, 16))
        }
        urdf_rs::Geometry::Mesh { filename, scale } => {
            let (mut m, full) = load_mesh(urdf, filename, *scale)?;
            m.orient_outward();
            let (lo, hi) = m.aabb();
            let diag = ((hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2) + (hi[2] - lo[2]).powi(2)).sqrt();
            let violation = m.convexity_violation();
            if violation > 2e-5 + 1e-4 * diag {
                return Err(ObjectError::NonConvex { path: urdf.to_path_buf(), mesh: full, violation_mm: violation * 1e3 });
            }
            if m.volume() <= 0.0 {
                return Err(invalid(urdf, format!("collision {index}: mesh {} encloses no volume", full.display())));
            }
            CollisionShape::ConvexMesh(m)
        }
    };
    Ok(CollisionPart { origin, shape })
}

/// Rotates an inertia tensor given in the inertial frame into the link frame.
fn rotate_inertia(i: &urdf_rs::Inertia, rot: &UnitQuaternion<f64>) -> [f64; 6] {
    let m = Matrix3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz);
    let r = rot.to_rotation_matrix();
    let l = r.matrix() * m * r.matrix().transpose();
    [l[(0, 0)], l[(1, 1)], l[(2, 2)], l[(0, 1)], l[(0, 2)], l[(1, 2)]]
}

/// Loads one object kind from a URDF file (see the module docs for the rules).
pub fn load_kind(urdf_path: &Path) -> Result<ObjectKind, ObjectError> {
    let path = urdf_path;
    let text = std::fs::read_to_string(path).map_err(|source| ObjectError::Io { path: path.to_path_buf(), source })?;
    let robot = urdf_rs::read_from_string(&text).map_err(|e| ObjectError::Urdf { path: path.to_path_buf(), message: e.to_string() })?;
    let link = match robot.links.as_slice() {
        [l] => l,
        ls => return Err(invalid(path, format!("expected exactly one <link>, found {}", ls.len()))),
    };
    // Inertial (urdf-rs fills a missing one with zeros).
    let inertial = &link.inertial;
    let mass = inertial.mass.value;
    if !text.contains("<inertial") {
        return Err(invalid(path, "no <inertial> element (mass, origin at the COM, inertia)"));
    }
    if !(mass.is_finite() && mass > 0.0) {
        return Err(invalid(path, format!("mass must be positive, found {mass}")));
    }
    let io = &inertial.origin;
    if !finite(&io.xyz.0) || !finite(&io.rpy.0) {
        return Err(invalid(path, "inertial origin is not finite"));
    }
    let inertia = rotate_inertia(&inertial.inertia, &UnitQuaternion::from_euler_angles(io.rpy[0], io.rpy[1], io.rpy[2]));
    if !finite(&inertia) || inertia[..3].iter().any(|&x| x <= 0.0) {
        return Err(invalid(path, format!("inertia must be finite with positive ixx, iyy, izz, found {inertia:?}")));
    }

    // Visuals: merged into one surface; one material for the whole object.
    if link.visual.is_empty() {
        return Err(invalid(path, "no <visual> element"));
    }
    let mut visual = TriMesh::default();
    let mut mat_name: Option<String> = None;
    let mut rgba = None;
    for (i, v) in link.visual.iter().enumerate() {
        if !finite(&v.origin.xyz.0) || !finite(&v.origin.rpy.0) {
            return Err(invalid(path, format!("visual {i}: non-finite origin")));
        }
        visual.append(&geometry_mesh(path, &v.geometry)?.transformed(&pose_of(&v.origin)));
        if let Some(m) = &v.material {
            match &mat_name {
                Some(n) if *n != m.name => {
                    return Err(invalid(path, format!("visuals use two materials ('{n}' and '{}'); one object has one material", m.name)))
                }
                _ => mat_name = Some(m.name.clone()),
            }
            let color = m.color.clone().or_else(|| robot.materials.iter().find(|g| g.name == m.name).and_then(|g| g.color.clone()));
            if rgba.is_none() {
                rgba = color.map(|c| c.rgba.0);
            }
        }
    }
    let name_found = mat_name.ok_or_else(|| invalid(path, format!("no <material name=...> on the visual (one of: {})", known_materials())))?;
    let material = material(&name_found).ok_or_else(|| ObjectError::UnknownMaterial {
        path: path.to_path_buf(),
        name: name_found.clone(),
        known: known_materials(),
    })?;
    let rgba = rgba.ok_or_else(|| invalid(path, format!("material '{name_found}' has no <color rgba=...>")))?;
    if !finite(&rgba) {
        return Err(invalid(path, "colour is not finite"));
    }
    visual.orient_outward();
    if !visual.is_closed() {
        return Err(invalid(path, format!("visual mesh is not a closed surface ({} open or non-manifold edges)", visual.open_edges())));
    }

    if link.collision.is_empty() {
        return Err(invalid(path, "no <collision> element"));
    }
    let collision = link
        .collision
        .iter()
        .enumerate()
        .map(|(i, c)| collision_part(path, i, c))
        .collect::<Result<Vec<_>, _>>()?;

    let stem = |p: &Path| p.file_stem().and_then(|s| s.to_str()).map(str::to_string);
    let name = stem(path).ok_or_else(|| invalid(path, "file name is not valid UTF-8"))?;
    let set = path
        .parent()
        .and_then(|d| d.file_name())
        .and_then(|s| s.to_str())
        .unwrap_or("")
        .to_string();
    Ok(ObjectKind {
        name,
        set,
        urdf_path: path.to_path_buf(),
        mass,
        com: io.xyz.0,
        inertia,
        material,
        rgba,
        visual,
        collision,
    })
}

/// The files a kind is made from: its URDF and every mesh the URDF names (visual and
/// collision), each once, URDF first. What a run's provenance fingerprints.
pub fn source_files(urdf_path: &Path) -> Result<Vec<PathBuf>, ObjectError> {
    let text = std::fs::read_to_string(urdf_path).map_err(|source| ObjectError::Io { path: urdf_path.to_path_buf(), source })?;
    let robot = urdf_rs::read_from_string(&text).map_err(|e| ObjectError::Urdf { path: urdf_path.to_path_buf(), message: e.to_string() })?;
    let mut files = vec![urdf_path.to_path_buf()];
    for link in &robot.links {
        let geometries = link.visual.iter().map(|v| &v.geometry).chain(link.collision.iter().map(|c| &c.geometry));
        for g in geometries {
            if let urdf_rs::Geometry::Mesh { filename, .. } = g {
                let full = mesh_path(urdf_path, filename)?;
                if !files.contains(&full) {
                    files.push(full);
                }
            }
        }
    }
    Ok(files)
}

/// Loads every `*.urdf` in `dir`, sorted by file name (not directory order).
pub fn load_set(dir: &Path) -> Result<Vec<ObjectKind>, ObjectError> {
    let entries = std::fs::read_dir(dir).map_err(|source| ObjectError::Io { path: dir.to_path_buf(), source })?;
    let mut files = Vec::new();
    for e in entries {
        let p = e.map_err(|source| ObjectError::Io { path: dir.to_path_buf(), source })?.path();
        if p.is_file() && p.extension().is_some_and(|x| x == "urdf") {
            files.push(p);
        }
    }
    files.sort_by(|a, b| a.file_name().cmp(&b.file_name()));
    if files.is_empty() {
        return Err(invalid(dir, "no *.urdf files in this folder"));
    }
    files.iter().map(|p| load_kind(p)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp_dir(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("clutterbench-load-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    const PRIMITIVE: &str = r#"<robot name="b"><link name="b">
        <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.1"/>
          <inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
        <visual><geometry><box size="0.04 0.04 0.04"/></geometry>
          <material name="MAT"><color rgba="1 0 0 1"/></material></visual>
        <collision><origin xyz="0 0 0.01" rpy="0 0 0"/><geometry><cylinder radius="0.02" length="0.04"/></geometry></collision>
        </link></robot>"#;

    #[test]
    fn primitive_urdf_loads() {
        let d = temp_dir("prim");
        let p = d.join("b.urdf");
        std::fs::write(&p, PRIMITIVE.replace("MAT", "wood")).unwrap();
        let k = load_kind(&p).unwrap();
        assert_eq!(k.name, "b");
        assert_eq!(k.material.name, "wood");
        assert!(k.visual.is_closed());
        assert!(matches!(k.collision[0].shape, CollisionShape::Cylinder { .. }));
        assert!((k.extents()[2] - 0.05).abs() < 1e-12);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn unknown_material_lists_known_ones() {
        let d = temp_dir("mat");
        let p = d.join("b.urdf");
        std::fs::write(&p, PRIMITIVE.replace("MAT", "granite")).unwrap();
        let e = load_kind(&p).unwrap_err().to_string();
        assert!(e.contains("b.urdf") && e.contains("granite") && e.contains("wood, cardboard, metal, plastic"), "{e}");
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn garbage_and_missing_inertial_are_errors() {
        let d = temp_dir("bad");
        let p = d.join("x.urdf");
        std::fs::write(&p, "<robot><link name=").unwrap();
        assert!(matches!(load_kind(&p), Err(ObjectError::Urdf { .. })));
        let no_inertial = PRIMITIVE.replace("MAT", "wood");
        let start = no_inertial.find("<inertial>").unwrap();
        let end = no_inertial.find("</inertial>").unwrap() + "</inertial>".len();
        std::fs::write(&p, format!("{}{}", &no_inertial[..start], &no_inertial[end..])).unwrap();
        let e = load_kind(&p).unwrap_err().to_string();
        assert!(e.contains("x.urdf") && e.contains("inertial"), "{e}");
        assert!(load_set(&d.join("nope")).is_err());
        let _ = std::fs::remove_dir_all(&d);
    }
}
