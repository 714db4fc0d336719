//! Loads object kinds from URDF files (urdf-rs 0.10): one link, an `<inertial>`, one or more
//! `<visual>` (merged into one closed surface), a material, and `<collision>` parts (box,
//! cylinder, sphere, capsule or OBJ mesh; a non-convex mesh is split into convex parts,
//! [`super::decompose`], unless [`LoadOptions::exact_collision`]). Never panics on bad
//! input: every problem is an [`ObjectError`] naming the file.
//!
//! The friction of an object, first found of: the URDF's own `<contact><lateral_friction
//! value=".."/>` (PyBullet's extension, common in object URDFs from elsewhere); the material
//! name in a `materials.toml` beside the URDF or in its set folder (`steel = 0.4`, or
//! `steel = [0.4, 0.005, 0.0005]` as MuJoCo's sliding, torsional, rolling); the built-in
//! table ([`MATERIALS`](super::MATERIALS)); else [`DEFAULT_FRICTION`], with a warning
//! naming the material.
use super::decompose::convex_parts;
use super::error::ObjectError;
use super::kind::{CollisionPart, CollisionShape, ObjectKind};
use super::material::{known_materials, material, Material};
use super::mesh::TriMesh;
use super::obj::read_obj;
use super::shapes;
use crate::math::Pose;
use nalgebra::{Matrix3, Translation3, UnitQuaternion};
use std::path::{Path, PathBuf};

/// Segments used when a URDF primitive visual (cylinder, sphere, capsule) is meshed.
const PRIMITIVE_SEGMENTS: usize = 32;

/// The friction given to a material found nowhere (sliding, torsional, rolling): mid-range
/// dry sliding friction, and the built-in materials' torsional and rolling values.
pub const DEFAULT_FRICTION: [f64; 3] = [0.5, 0.005, 0.0005];

/// The colour of an object whose URDF gives none.
const DEFAULT_RGBA: [f64; 4] = [0.6, 0.6, 0.6, 1.0];

/// How URDFs are read.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LoadOptions {
    /// Refuse a non-convex collision mesh (the user splits it) instead of decomposing it.
    pub exact_collision: bool,
}

/// The object library's folder name, below the checkout (and `gen-objects`' default).
pub const LIBRARY_FOLDER: &str = "objects";

/// The committed object library folder (`objects/` of the checkout).
pub fn library_dir() -> PathBuf {
    crate::files::checkout_dir().join(LIBRARY_FOLDER)
}

fn pose_of(o: &urdf_rs::Pose) -> Pose {
    Pose::from_parts(Translation3::new(o.xyz[0], o.xyz[1], o.xyz[2]), UnitQuaternion::from_euler_angles(o.rpy[0], o.rpy[1], o.rpy[2]))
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

/// The convex parts of collision element `index` (one, or a decomposed mesh's several).
fn collision_parts(urdf: &Path, index: usize, c: &urdf_rs::Collision, options: &LoadOptions, notes: &mut Vec<String>) -> Result<Vec<CollisionPart>, ObjectError> {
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
            if m.volume() <= 0.0 {
                return Err(invalid(urdf, format!("collision {index}: mesh {} encloses no volume", full.display())));
            }
            if violation > 2e-5 + 1e-4 * diag {
                if options.exact_collision || !m.is_closed() {
                    return Err(ObjectError::NonConvex { path: urdf.to_path_buf(), mesh: full, violation_mm: violation * 1e3 });
                }
                let (parts, report) = convex_parts(&full, &m)?;
                notes.push(format!(
                    "{}: collision mesh {} is not convex ({:.1} mm): decomposed into {} convex parts, at most {:.1} mm outside the mesh, {:.0}% more volume (cached in {}; --exact-collision refuses instead)",
                    urdf.display(),
                    full.display(),
                    violation * 1e3,
                    report.parts,
                    report.max_outside_mm,
                    (report.parts_volume_m3 / report.mesh_volume_m3 - 1.0) * 100.0,
                    super::decompose::parts_dir(&full).display()
                ));
                return Ok(parts.into_iter().map(|p| CollisionPart { origin, shape: CollisionShape::ConvexMesh(p) }).collect());
            }
            CollisionShape::ConvexMesh(m)
        }
    };
    Ok(vec![CollisionPart { origin, shape }])
}

/// The value of `<lateral_friction value=".."/>` inside the URDF's `<contact>`, if any.
fn urdf_friction(urdf: &Path, text: &str) -> Result<Option<f64>, ObjectError> {
    let Some(at) = text.find("<lateral_friction") else { return Ok(None) };
    let rest = &text[at..];
    let end = rest.find('>').unwrap_or(rest.len());
    let value = rest[..end].split("value=").nth(1).map(|v| v.trim_start_matches(['"', '\'']).split(['"', '\'']).next().unwrap_or(""));
    match value.and_then(|v| v.trim().parse::<f64>().ok()) {
        Some(f) if f.is_finite() && f >= 0.0 => Ok(Some(f)),
        _ => Err(invalid(urdf, format!("<lateral_friction>: expected value=\"<non-negative number>\", found {}", &rest[..end.min(80)]))),
    }
}

/// The friction of material `name` from a `materials.toml` beside the URDF or in its set
/// folder (the nearer first); an unreadable table is an error naming its line.
fn table_friction(urdf: &Path, name: &str) -> Result<Option<[f64; 3]>, ObjectError> {
    let near = urdf.parent().map(|d| d.join("materials.toml"));
    let set = urdf.parent().and_then(Path::parent).map(|d| d.join("materials.toml"));
    for file in [near, set].into_iter().flatten().filter(|f| f.is_file()) {
        let text = std::fs::read_to_string(&file).map_err(|source| ObjectError::Io { path: file.clone(), source })?;
        let table: toml::Table = toml::from_str(&text).map_err(|e| {
            let line = e.span().map(|s| text[..s.start].lines().count().max(1)).unwrap_or(1);
            ObjectError::Obj { path: file.clone(), line, message: format!("not a materials table (name = sliding friction, or name = [sliding, torsional, rolling]): {}", e.message()) }
        })?;
        let Some(v) = table.get(name) else { continue };
        let num = |x: &toml::Value| x.as_float().or_else(|| x.as_integer().map(|i| i as f64)).filter(|f| f.is_finite() && *f >= 0.0);
        let friction = match v {
            toml::Value::Array(a) if a.len() == 3 => a.iter().map(num).collect::<Option<Vec<f64>>>().map(|f| [f[0], f[1], f[2]]),
            other => num(other).map(|f| [f, DEFAULT_FRICTION[1], DEFAULT_FRICTION[2]]),
        };
        return match friction {
            Some(f) => Ok(Some(f)),
            None => Err(invalid(&file, format!("material '{name}': expected a non-negative number or [sliding, torsional, rolling], found {v}"))),
        };
    }
    Ok(None)
}

/// The object's material (see the module docs for where its friction comes from).
fn resolve_material(urdf: &Path, text: &str, name: Option<&str>, notes: &mut Vec<String>) -> Result<Material, ObjectError> {
    let label = name.unwrap_or("(none)").to_string();
    if let Some(f) = urdf_friction(urdf, text)? {
        return Ok(Material { name: label, friction: [f, DEFAULT_FRICTION[1], DEFAULT_FRICTION[2]] });
    }
    if let Some(name) = name {
        if let Some(f) = table_friction(urdf, name)? {
            return Ok(Material { name: label, friction: f });
        }
        if let Some(m) = material(name) {
            return Ok(m);
        }
    }
    let [s, t, r] = DEFAULT_FRICTION;
    let what = match name {
        Some(n) => format!("material '{n}' is not known (built in: {})", known_materials()),
        None => "no <material name=...> on the visual".to_string(),
    };
    notes.push(format!(
        "{}: {what}: friction {s} sliding, {t} torsional, {r} rolling used; set it with <contact><lateral_friction value=\"..\"/></contact> in the URDF or a materials.toml beside it",
        urdf.display()
    ));
    Ok(Material { name: label, friction: DEFAULT_FRICTION })
}

/// Rotates an inertia tensor given in the inertial frame into the link frame.
fn rotate_inertia(i: &urdf_rs::Inertia, rot: &UnitQuaternion<f64>) -> [f64; 6] {
    let m = Matrix3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz);
    let r = rot.to_rotation_matrix();
    let l = r.matrix() * m * r.matrix().transpose();
    [l[(0, 0)], l[(1, 1)], l[(2, 2)], l[(0, 1)], l[(0, 2)], l[(1, 2)]]
}

/// Loads one object kind from a URDF file with the default options.
pub fn load_kind(urdf_path: &Path) -> Result<ObjectKind, ObjectError> {
    load_kind_with(urdf_path, &LoadOptions::default())
}

/// Loads one object kind from a URDF file (see the module docs for the rules).
pub fn load_kind_with(urdf_path: &Path, options: &LoadOptions) -> Result<ObjectKind, ObjectError> {
    let path = urdf_path;
    let mut notes = Vec::new();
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
                Some(n) if *n != m.name => return Err(invalid(path, format!("visuals use two materials ('{n}' and '{}'); one object has one material", m.name))),
                _ => mat_name = Some(m.name.clone()),
            }
            let color = m.color.clone().or_else(|| robot.materials.iter().find(|g| g.name == m.name).and_then(|g| g.color.clone()));
            if rgba.is_none() {
                rgba = color.map(|c| c.rgba.0);
            }
        }
    }
    let material = resolve_material(path, &text, mat_name.as_deref(), &mut notes)?;
    let rgba = rgba.unwrap_or(DEFAULT_RGBA);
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
    let mut collision = Vec::new();
    for (i, c) in link.collision.iter().enumerate() {
        collision.extend(collision_parts(path, i, c, options, &mut notes)?);
    }

    let stem = |p: &Path| p.file_stem().and_then(|s| s.to_str()).map(str::to_string);
    let name = stem(path).ok_or_else(|| invalid(path, "file name is not valid UTF-8"))?;
    let set = path.parent().and_then(|d| d.file_name()).and_then(|s| s.to_str()).unwrap_or("").to_string();
    Ok(ObjectKind { name, set, urdf_path: path.to_path_buf(), mass, com: io.xyz.0, inertia, material, rgba, visual, collision, targetable: true, warnings: notes })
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

/// Loads a set with the default options ([`load_set_with`]).
pub fn load_set(dir: &Path) -> Result<Vec<ObjectKind>, ObjectError> {
    load_set_with(dir, &LoadOptions::default())
}

/// The `*.urdf` files directly in `dir` and its subfolders, each list sorted by path.
fn urdfs_and_subfolders(dir: &Path) -> Result<(Vec<PathBuf>, Vec<PathBuf>), ObjectError> {
    let entries = std::fs::read_dir(dir).map_err(|source| ObjectError::Io { path: dir.to_path_buf(), source })?;
    let (mut files, mut subdirs) = (Vec::new(), Vec::new());
    for e in entries {
        let p = e.map_err(|source| ObjectError::Io { path: dir.to_path_buf(), source })?.path();
        if p.is_file() && p.extension().is_some_and(|x| x == "urdf") {
            files.push(p);
        } else if p.is_dir() {
            subdirs.push(p);
        }
    }
    files.sort();
    subdirs.sort();
    Ok((files, subdirs))
}

/// The kinds of the set folder `dir`: every `*.urdf` in it, and the URDF in each subfolder
/// (one kind a subfolder, its meshes beside it; a subfolder with none is skipped, one with
/// several is an error). Sorted by kind name (not directory order); every kind's `set` is
/// the folder's name.
pub fn load_set_with(dir: &Path, options: &LoadOptions) -> Result<Vec<ObjectKind>, ObjectError> {
    let (mut files, subdirs) = urdfs_and_subfolders(dir)?;
    for sub in subdirs {
        match urdfs_and_subfolders(&sub)?.0.as_slice() {
            [] => {}
            [one] => files.push(one.clone()),
            many => {
                let names: Vec<String> = many.iter().filter_map(|p| p.file_name()).map(|n| n.to_string_lossy().into_owned()).collect();
                return Err(invalid(&sub, format!("holds {} URDF files ({}); a subfolder holds one kind, one URDF", many.len(), names.join(", "))));
            }
        }
    }
    if files.is_empty() {
        return Err(invalid(dir, "no *.urdf files in this folder or its subfolders (one URDF, or one subfolder holding a URDF, per kind)"));
    }
    let set = dir.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let mut kinds = files.iter().map(|p| load_kind_with(p, options)).collect::<Result<Vec<_>, _>>()?;
    kinds.sort_by(|a, b| a.name.cmp(&b.name));
    if let Some(w) = kinds.windows(2).find(|w| w[0].name == w[1].name) {
        return Err(invalid(&w[1].urdf_path, format!("two kinds are named '{}' ({} and {}); kind names come from the URDF file names", w[0].name, w[0].urdf_path.display(), w[1].urdf_path.display())));
    }
    for k in &mut kinds {
        k.set = set.clone();
    }
    Ok(kinds)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A created scratch folder and its guard (removed when dropped, also on a panic).
    fn temp_dir(tag: &str) -> (tempfile::TempDir, PathBuf) {
        let root = tempfile::tempdir().unwrap();
        let d = root.path().join(tag);
        std::fs::create_dir_all(&d).unwrap();
        (root, d)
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
        let (_d_scratch, d) = temp_dir("prim");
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
    fn an_unknown_material_gets_the_default_friction_with_a_warning_naming_it() {
        let (_d_scratch, d) = temp_dir("mat");
        let p = d.join("b.urdf");
        std::fs::write(&p, PRIMITIVE.replace("MAT", "granite")).unwrap();
        let k = load_kind(&p).unwrap();
        assert_eq!(k.material.friction, DEFAULT_FRICTION);
        let w = k.warnings.join("\n");
        assert!(w.contains("b.urdf") && w.contains("granite") && w.contains("wood, cardboard, metal, plastic") && w.contains("0.5 sliding"), "{w}");
        assert!(load_kind(&d.join("b.urdf")).is_ok());
        // A built-in name gives no warning.
        std::fs::write(&p, PRIMITIVE.replace("MAT", "wood")).unwrap();
        assert!(load_kind(&p).unwrap().warnings.is_empty());
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn friction_comes_from_the_urdf_then_materials_toml_then_the_table() {
        let (_d_scratch, d) = temp_dir("friction");
        let sub = d.join("kind");
        std::fs::create_dir_all(&sub).unwrap();
        let p = sub.join("b.urdf");
        std::fs::write(&p, PRIMITIVE.replace("MAT", "steel")).unwrap();
        std::fs::write(d.join("materials.toml"), "steel = 0.3\nwood = [0.9, 0.01, 0.001]\n").unwrap();
        let k = load_kind(&p).unwrap();
        assert_eq!(k.material.friction, [0.3, DEFAULT_FRICTION[1], DEFAULT_FRICTION[2]]);
        assert!(k.warnings.is_empty(), "{:?}", k.warnings);
        // The nearer table wins, and it may name a built-in material.
        std::fs::write(sub.join("materials.toml"), "steel = [0.25, 0.002, 0.0001]\n").unwrap();
        assert_eq!(load_kind(&p).unwrap().material.friction, [0.25, 0.002, 0.0001]);
        std::fs::write(&p, PRIMITIVE.replace("MAT", "wood")).unwrap();
        assert_eq!(load_kind(&p).unwrap().material.friction, [0.9, 0.01, 0.001]);
        // The URDF's own contact friction comes first.
        let with_contact = PRIMITIVE.replace("MAT", "steel").replace("</link>", "<contact><lateral_friction value=\"0.8\"/></contact></link>");
        std::fs::write(&p, with_contact).unwrap();
        assert_eq!(load_kind(&p).unwrap().material.friction[0], 0.8);
        // A broken table names its file and line.
        std::fs::write(&p, PRIMITIVE.replace("MAT", "steel")).unwrap();
        std::fs::write(sub.join("materials.toml"), "steel = 0.3\nsteel =\n").unwrap();
        let e = load_kind(&p).unwrap_err().to_string();
        assert!(e.contains("materials.toml:2"), "{e}");
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_set_takes_one_kind_per_subfolder_and_names_a_crowded_one() {
        let (_d_scratch, d) = temp_dir("set");
        std::fs::write(d.join("a.urdf"), PRIMITIVE.replace("MAT", "wood")).unwrap();
        std::fs::create_dir_all(d.join("b_kind")).unwrap();
        std::fs::write(d.join("b_kind/b.urdf"), PRIMITIVE.replace("MAT", "wood")).unwrap();
        std::fs::create_dir_all(d.join("empty")).unwrap();
        let kinds = load_set(&d).unwrap();
        let names: Vec<&str> = kinds.iter().map(|k| k.name.as_str()).collect();
        assert_eq!(names, ["a", "b"]);
        assert!(kinds.iter().all(|k| k.set == d.file_name().unwrap().to_str().unwrap() && k.targetable));
        std::fs::write(d.join("b_kind/c.urdf"), PRIMITIVE.replace("MAT", "wood")).unwrap();
        let e = load_set(&d).unwrap_err().to_string();
        assert!(e.contains("b_kind") && e.contains("b.urdf, c.urdf"), "{e}");
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn garbage_and_missing_inertial_are_errors() {
        let (_d_scratch, d) = temp_dir("bad");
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
