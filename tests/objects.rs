//! The committed object library: loads, is up to date with the generator, and keeps the
//! rules the simulator relies on (closed outward visuals, convex collision parts,
//! graspable widths, decomposed concave kinds), the household training set included.
mod common;
use clutterbench::objects::catalog::{KindSpec, KINDS};
use clutterbench::objects::generate::write_library;
use clutterbench::objects::household::HOUSEHOLD;
use clutterbench::objects::{library_dir, load_kind, load_set, CollisionShape, ObjectError, ObjectKind};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A fresh, created scratch folder (removed when dropped, also on a panic).
fn temp_dir(tag: &str) -> common::Scratch {
    let d = common::temp_dir(tag);
    std::fs::create_dir_all(&*d).unwrap();
    d
}

/// Every committed kind: the benchmark's blocks and novel objects, and the household set.
fn library() -> Vec<ObjectKind> {
    let mut all = load_set(&library_dir().join("blocks")).unwrap();
    all.extend(load_set(&library_dir().join("novel")).unwrap());
    all.extend(load_set(&library_dir().join("household")).unwrap());
    all
}

fn spec(name: &str) -> &'static KindSpec {
    KINDS.iter().chain(&HOUSEHOLD).find(|s| s.name == name).unwrap_or_else(|| panic!("{name}: not in the catalogue"))
}

/// Every file under `dir`, relative path -> bytes.
fn tree(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.insert(p.strip_prefix(dir).unwrap().to_path_buf(), std::fs::read(&p).unwrap());
            }
        }
    }
    out
}

#[test]
fn every_committed_urdf_loads_in_sorted_order() {
    let blocks = load_set(&library_dir().join("blocks")).unwrap();
    let novel = load_set(&library_dir().join("novel")).unwrap();
    assert_eq!(blocks.len(), 7);
    assert_eq!(novel.len(), 8);
    let names: Vec<_> = blocks.iter().chain(&novel).map(|k| k.name.as_str()).collect();
    let expected: Vec<_> = KINDS.iter().map(|k| k.name).collect();
    assert_eq!(names, expected);
    assert!(blocks.iter().all(|k| k.set == "blocks" && k.material.name == "wood"));
    assert!(novel.iter().all(|k| k.set == "novel"));
    let household = load_set(&library_dir().join("household")).unwrap();
    let names: Vec<_> = household.iter().map(|k| k.name.as_str()).collect();
    assert_eq!(names, HOUSEHOLD.iter().map(|k| k.name).collect::<Vec<_>>());
    assert!(household.iter().all(|k| k.set == "household"));
}

#[test]
fn visuals_are_closed_outward_and_centred() {
    for k in library() {
        assert!(k.visual.is_closed(), "{}: {} open edges", k.name, k.visual.open_edges());
        let mp = k.visual.mass_properties();
        assert!(mp.volume > 0.0, "{}", k.name);
        let (lo, hi) = k.visual.aabb();
        for a in 0..3 {
            assert!((lo[a] + hi[a]).abs() < 2e-6, "{}: link origin is not the bbox centre", k.name);
        }
        // The written inertial matches the visual mesh at the stated mass.
        let density = k.mass / mp.volume;
        for a in 0..3 {
            assert!((k.com[a] - mp.centroid[a]).abs() < 1e-8, "{} com", k.name);
            let i = density * mp.inertia[a];
            assert!((k.inertia[a] - i).abs() <= 1e-6 * i, "{} inertia {a}: {} vs {i}", k.name, k.inertia[a]);
        }
        assert!(k.mass > 0.0 && k.mass < 1.0, "{}", k.name);
    }
}

#[test]
fn collision_parts_are_convex_and_cover_the_visual_bbox() {
    for k in library() {
        assert!(!k.collision.is_empty());
        for (i, p) in k.collision.iter().enumerate() {
            if let CollisionShape::ConvexMesh(m) = &p.shape {
                let v = m.convexity_violation();
                assert!(v < 2e-6, "{} part {i}: vertex {v} m outside a face plane", k.name);
                assert!(m.volume() > 0.0, "{} part {i}", k.name);
            }
        }
        // Collision and visual agree on the overall extent within 1.5 mm.
        let (vlo, vhi) = k.visual.aabb();
        let (lo, hi) = k.aabb();
        for a in 0..3 {
            assert!((vlo[a] - lo[a]).abs() < 1.5e-3 && (vhi[a] - hi[a]).abs() < 1.5e-3, "{} axis {a}", k.name);
        }
        let far = k.visual.vertices.iter().map(|v| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()).fold(0.0, f64::max);
        let corner = (0..3).map(|a| lo[a].abs().max(hi[a].abs()).powi(2)).sum::<f64>().sqrt();
        assert!(k.bounding_radius() >= far && k.bounding_radius() <= corner + 1e-9, "{}", k.name);
    }
}

#[test]
fn concave_kinds_have_several_parts() {
    for k in library() {
        if ["arch", "mug", "banana", "bottle", "slim_bottle", "bowl", "small_bowl", "large_mug", "cup"].contains(&k.name.as_str()) {
            assert!(k.collision.len() > 1, "{}", k.name);
        }
    }
}

#[test]
fn every_kind_has_a_graspable_width_under_80mm() {
    for k in library() {
        let spec = spec(&k.name);
        let e = k.extents();
        let min_extent = e.iter().copied().fold(f64::INFINITY, f64::min);
        if ["mug", "large_mug", "cup", "bowl", "small_bowl"].contains(&k.name.as_str()) {
            // Graspable across the handle or the rim wall, not the body (documented).
            assert!(spec.grasp_width < 0.08);
        } else {
            assert!(min_extent < 0.08, "{}: {e:?}", k.name);
            assert!((min_extent - spec.grasp_width).abs() < 1e-3, "{}: documented {} vs bbox {min_extent}", k.name, spec.grasp_width);
        }
    }
}

#[test]
fn generator_is_deterministic_and_committed_files_are_current() {
    let (a, b) = (temp_dir("gen-a"), temp_dir("gen-b"));
    write_library(&a).unwrap();
    write_library(&b).unwrap();
    let (ta, tb) = (tree(&a), tree(&b));
    assert_eq!(ta, tb);
    let committed = tree(&library_dir());
    for (p, bytes) in &ta {
        assert!(committed.get(p) == Some(bytes), "objects/{} is stale: run `clutterbench gen-objects`", p.display());
    }
    for p in committed.keys() {
        assert!(ta.contains_key(p), "objects/{} is not generated by the catalogue (left over?)", p.display());
    }
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

fn copy_kind(src_set: &str, name: &str, dst: &Path) -> PathBuf {
    let src = library_dir().join(src_set);
    std::fs::create_dir_all(dst.join("meshes")).unwrap();
    for e in std::fs::read_dir(src.join("meshes")).unwrap() {
        let p = e.unwrap().path();
        let f = p.file_name().unwrap().to_str().unwrap().to_string();
        if f.starts_with(name) {
            std::fs::copy(&p, dst.join("meshes").join(&f)).unwrap();
        }
    }
    let urdf = dst.join(format!("{name}.urdf"));
    std::fs::copy(src.join(format!("{name}.urdf")), &urdf).unwrap();
    urdf
}

#[test]
fn missing_mesh_is_an_error_naming_both_files() {
    let d = temp_dir("missing");
    let urdf = copy_kind("blocks", "arch", &d);
    std::fs::remove_file(d.join("meshes/arch_collision_3.obj")).unwrap();
    let e = load_kind(&urdf).unwrap_err();
    assert!(matches!(e, ObjectError::MissingMesh { .. }));
    let msg = e.to_string();
    assert!(msg.contains("arch.urdf") && msg.contains("arch_collision_3.obj"), "{msg}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn unknown_material_gets_the_default_friction_and_a_warning_listing_known_ones() {
    let d = temp_dir("material");
    let urdf = copy_kind("novel", "mug", &d);
    let text = std::fs::read_to_string(&urdf).unwrap().replace("name=\"plastic\"", "name=\"porcelain\"");
    std::fs::write(&urdf, text).unwrap();
    let k = load_kind(&urdf).unwrap();
    assert_eq!(k.material.friction, clutterbench::objects::DEFAULT_FRICTION);
    let msg = k.warnings.join("\n");
    assert!(msg.contains("mug.urdf") && msg.contains("porcelain") && msg.contains("wood, cardboard, metal, plastic"), "{msg}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn non_convex_collision_mesh_and_bad_obj_line_are_errors() {
    let d = temp_dir("nonconvex");
    let urdf = copy_kind("blocks", "arch", &d);
    // Use the concave visual mesh as a collision mesh: refused when exact parts are asked
    // for, decomposed (with a note) by default.
    std::fs::copy(d.join("meshes/arch.obj"), d.join("meshes/arch_collision_2.obj")).unwrap();
    let e = clutterbench::objects::load_kind_with(&urdf, &clutterbench::objects::LoadOptions { exact_collision: true }).unwrap_err();
    assert!(matches!(e, ObjectError::NonConvex { .. }), "{e}");
    let k = load_kind(&urdf).unwrap();
    assert!(k.collision.len() > 4 && k.warnings.iter().any(|w| w.contains("arch_collision_2.obj") && w.contains("convex parts")), "{:?}", k.warnings);
    assert!(d.join("meshes/arch_collision_2.obj.parts/decomposition.json").exists());
    std::fs::write(d.join("meshes/arch_collision_2.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").unwrap();
    let msg = load_kind(&urdf).unwrap_err().to_string();
    assert!(msg.contains("arch_collision_2.obj:4:"), "{msg}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn open_visual_mesh_is_an_error() {
    let d = temp_dir("open");
    let urdf = copy_kind("blocks", "cube", &d);
    let obj = d.join("meshes/cube.obj");
    let text = std::fs::read_to_string(&obj).unwrap();
    let cut: Vec<&str> = text.lines().collect();
    std::fs::write(&obj, cut[..cut.len() - 1].join("\n")).unwrap();
    let msg = load_kind(&urdf).unwrap_err().to_string();
    assert!(msg.contains("cube.urdf") && msg.contains("not a closed surface"), "{msg}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn user_folder_with_own_primitive_object_loads_sorted() {
    let d = temp_dir("user");
    copy_kind("blocks", "cube", &d);
    std::fs::write(
        d.join("a_ball.urdf"),
        r#"<?xml version="1.0"?>
<robot name="ball"><link name="ball">
  <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="2e-5" ixy="0" ixz="0" iyy="2e-5" iyz="0" izz="2e-5"/></inertial>
  <visual><geometry><sphere radius="0.03"/></geometry><material name="rubber_duck_yellow"><color rgba="1 1 0 1"/></material></visual>
  <collision><geometry><sphere radius="0.03"/></geometry></collision>
  <collision><origin xyz="0 0 0.01" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.01" length="0.08"/></geometry></collision>
</link></robot>"#,
    )
    .unwrap();
    // Unknown material first (the default friction, a warning)...
    assert!(load_set(&d).unwrap()[0].warnings.iter().any(|w| w.contains("rubber_duck_yellow")));
    // ...then a known one, defined at robot level.
    let text = std::fs::read_to_string(d.join("a_ball.urdf"))
        .unwrap()
        .replace("<material name=\"rubber_duck_yellow\"><color rgba=\"1 1 0 1\"/></material>", "<material name=\"plastic\"/>")
        .replace("<robot name=\"ball\">", "<robot name=\"ball\"><material name=\"plastic\"><color rgba=\"1 1 0 1\"/></material>");
    std::fs::write(d.join("a_ball.urdf"), text).unwrap();
    let set = load_set(&d).unwrap();
    assert_eq!(set.iter().map(|k| k.name.as_str()).collect::<Vec<_>>(), ["a_ball", "cube"]);
    assert_eq!(set[0].rgba, [1.0, 1.0, 0.0, 1.0]);
    assert!(matches!(set[0].collision[0].shape, CollisionShape::Sphere { .. }));
    // rpy turns the cylinder axis onto y.
    let (lo, hi) = set[0].collision[1].aabb();
    assert!((hi[1] - lo[1] - 0.08).abs() < 1e-9 && (hi[2] + lo[2] - 0.02).abs() < 1e-9);
    assert!((set[0].extents()[1] - 0.08).abs() < 1e-9);
    let _ = std::fs::remove_dir_all(&d);
}
