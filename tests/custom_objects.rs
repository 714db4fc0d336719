//! A user's own objects through the command line, as a newcomer would bring them: an
//! L-shaped steel bracket (URDF + one non-convex OBJ, in its own subfolder, a material the
//! tool does not know) and a block whose material is Blender's "Material.001". The custom
//! scenarios drop them; the bracket's mesh is decomposed and the scene settles; the target
//! kind is fixed; exact collision refuses the mesh; the paper's scenarios are untouched.
mod common;
use clutterbench::objects::{obj::write_obj, shapes};
use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_clutterbench"))
}

/// A fresh, created scratch folder (removed when dropped, also on a panic).
fn temp_dir(tag: &str) -> common::Scratch {
    let d = common::temp_dir(tag);
    std::fs::create_dir_all(&*d).unwrap();
    d
}

fn ok(out: std::process::Output) -> (String, String) {
    let (o, e) = (String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned());
    assert!(out.status.success(), "failed:\n{o}\n{e}");
    (o, e)
}

fn err(out: std::process::Output) -> String {
    assert!(!out.status.success(), "should have failed:\n{}", String::from_utf8_lossy(&out.stdout));
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The user's set: bracket/ (URDF + meshes/bracket.obj) and block.urdf beside it.
fn user_set(root: &Path) -> PathBuf {
    let set = root.join("my_objects");
    std::fs::create_dir_all(set.join("bracket/meshes")).unwrap();
    // An L profile (6 x 6 cm, 1.5 cm thick legs) extruded 3 cm: one closed, non-convex mesh.
    let profile = [[0.0, 0.0], [0.06, 0.0], [0.06, 0.015], [0.015, 0.015], [0.015, 0.06], [0.0, 0.06]];
    let mesh = shapes::profile_to_xz(&shapes::prism(&profile, 0.03)).translated([-0.02, 0.0, -0.02]);
    write_obj(&set.join("bracket/meshes/bracket.obj"), &mesh, "an L bracket").unwrap();
    std::fs::write(
        set.join("bracket/bracket.urdf"),
        r#"<?xml version="1.0"?>
<robot name="bracket"><link name="bracket">
  <inertial><origin xyz="0 0 0"/><mass value="0.12"/><inertia ixx="4e-5" ixy="0" ixz="0" iyy="6e-5" iyz="0" izz="4e-5"/></inertial>
  <visual><geometry><mesh filename="meshes/bracket.obj"/></geometry><material name="steel"><color rgba="0.6 0.6 0.65 1"/></material></visual>
  <collision><geometry><mesh filename="meshes/bracket.obj"/></geometry></collision>
</link></robot>"#,
    )
    .unwrap();
    std::fs::write(
        set.join("block.urdf"),
        r#"<?xml version="1.0"?>
<robot name="block"><link name="block">
  <inertial><origin xyz="0 0 0"/><mass value="0.05"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  <visual><geometry><box size="0.04 0.04 0.04"/></geometry><material name="Material.001"><color rgba="0.2 0.5 0.9 1"/></material></visual>
  <collision><geometry><box size="0.04 0.04 0.04"/></geometry></collision>
</link></robot>"#,
    )
    .unwrap();
    set
}

const SMALL: [&str; 4] = ["--width", "160", "--height", "120"];

#[test]
fn a_users_bracket_is_decomposed_settles_and_is_the_target() {
    let dir = temp_dir("bracket");
    let set = user_set(&dir);
    let objects = set.to_str().unwrap();

    // Exact collision refuses the mesh, naming it and the way out.
    let e = err(bin().args(["scene", "--scenario", "custom-normal", "--seed", "3", "--objects", objects, "--exact-collision", "--out"]).arg(dir.join("x")).args(SMALL).output().unwrap());
    assert!(e.contains("bracket.obj") && e.contains("not convex") && e.contains("--exact-collision"), "{e}");

    // By default: decomposed (the parts and their error cached beside the mesh), the unknown
    // materials warned about once each, and the scene settles.
    let (_, stderr) = ok(bin().args(["scene", "--scenario", "custom-normal", "--seed", "3", "--objects", objects, "--out"]).arg(dir.join("scene")).args(SMALL).output().unwrap());
    assert!(stderr.contains("'steel'") && stderr.contains("'Material.001'") && stderr.contains("0.5 sliding"), "{stderr}");
    assert!(stderr.contains("decomposed into"), "{stderr}");
    let report: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(set.join("bracket/meshes/bracket.obj.parts/decomposition.json")).unwrap()).unwrap();
    assert!(report["parts"].as_u64().unwrap() >= 2, "{report}");
    assert!(report["max_outside_mm"].as_f64().unwrap() < 3.0, "{report}");
    let scene: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.join("scene/scene.json")).unwrap()).unwrap();
    let text = scene.to_string();
    assert!(text.contains("\"at_rest\":true"), "the scene settles: {text}");

    // The bracket is every trial's target; run.json records it as part of the run's identity.
    let run = dir.join("run");
    let args = |extra: &[&str]| {
        let mut c = bin();
        c.args(["run", "--planner", "random", "--scenario", "custom-normal", "--seed", "3", "--objects", objects]).args(extra).args(SMALL).arg("--out").arg(&run);
        c
    };
    ok(args(&["--target-kind", "bracket", "--trials", "2"]).output().unwrap());
    let manifest: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(run.join("run.json")).unwrap()).unwrap();
    assert_eq!(manifest["target_kind"], "bracket");
    assert_eq!(manifest["scenario"], "custom-normal");
    let rows = std::fs::read_to_string(run.join("trials.csv")).unwrap();
    assert_eq!(rows.lines().count(), 3, "{rows}");
    assert!(!rows.contains("sim_error") && !rows.contains("planner_error"), "{rows}");
    // Another target is another run: refused, even forced.
    let e = err(args(&["--target-kind", "block", "--trials", "3", "--force-resume"]).output().unwrap());
    assert!(e.contains("target_kind"), "{e}");
    // An unknown kind lists the set's kinds.
    let e = err(bin().args(["scene", "--scenario", "custom-normal", "--seed", "3", "--objects", objects, "--target-kind", "widget", "--out"]).arg(dir.join("y")).args(SMALL).output().unwrap());
    assert!(e.contains("widget") && e.contains("block, bracket"), "{e}");

    // A custom scenario without --objects, and the paper's scenario given the user's set,
    // say what to do.
    let e = err(bin().args(["scene", "--scenario", "custom-dense", "--seed", "3", "--out"]).arg(dir.join("z")).output().unwrap());
    assert!(e.contains("--objects DIR"), "{e}");
    let e = err(bin().args(["scene", "--scenario", "block-normal", "--seed", "3", "--objects", objects, "--out"]).arg(dir.join("z")).output().unwrap());
    assert!(e.contains("custom-normal"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
