//! MJCF text assembly. The robot, table, lights and camera live in hand-written files under
//! `mjcf/`, each a complete `<mujoco>` document that MuJoCo loads on its own. A scene is one
//! self-contained document: the sections of those files concatenated, plus generated object
//! bodies whose meshes are inlined (`vertex`/`face` attributes), so `scene.xml` needs no other file.
use anyhow::{bail, Context, Result};
use geometry::math::{pos, quat_wxyz, Pose};
use geometry::objects::{CollisionShape, ObjectKind};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Sections copied from fragments, in the order MuJoCo's own saved files use.
const SECTIONS: [&str; 8] = ["default", "asset", "worldbody", "contact", "tendon", "equality", "actuator", "sensor"];

/// The folder holding the MJCF fragments shipped with the code (`mjcf/` of the checkout).
pub fn mjcf_dir() -> PathBuf {
    geometry::files::checkout_dir().join("mjcf")
}

/// Inner XML of each section of one MJCF fragment.
#[derive(Clone, Debug, Default)]
pub struct Fragment {
    /// (section name, inner text) pairs.
    pub sections: Vec<(String, String)>,
}

impl Fragment {
    /// Reads a fragment file (a complete `<mujoco>` document).
    pub fn load(path: &Path) -> Result<Fragment> {
        let text = std::fs::read_to_string(path).with_context(|| format!("reading MJCF fragment {}", path.display()))?;
        Self::parse(&text).with_context(|| format!("parsing MJCF fragment {}", path.display()))
    }

    /// Parses fragment text; only the sections in [`SECTIONS`] are kept.
    pub fn parse(text: &str) -> Result<Fragment> {
        let doc = roxmltree::Document::parse(text)?;
        let root = doc.root_element();
        if root.tag_name().name() != "mujoco" {
            bail!("root element is <{}>, expected <mujoco>", root.tag_name().name());
        }
        let mut sections = Vec::new();
        for child in root.children().filter(|n| n.is_element()) {
            let name = child.tag_name().name();
            if !SECTIONS.contains(&name) {
                continue;
            }
            let inner: String = child.children().filter(|n| n.is_element()).map(|n| &text[n.range()]).collect::<Vec<_>>().join("\n    ");
            sections.push((name.to_string(), inner));
        }
        Ok(Fragment { sections })
    }
}

/// Simulation options shared by every scene.
pub const OPTION: &str = r#"<option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="10" iterations="50" ls_iterations="20"/>"#;

/// Writes a number list with round-trip precision.
fn nums(values: &[f64]) -> String {
    values.iter().map(|v| format!("{v}")).collect::<Vec<_>>().join(" ")
}

/// The mesh asset name of collision part `k` of a kind.
fn mesh_name(kind: &ObjectKind, k: usize) -> String {
    format!("{}_{}_c{}", kind.set, kind.name, k)
}

/// Asset lines for every convex-mesh collision part of the given kinds (once per kind).
pub fn object_assets(kinds: &[&ObjectKind]) -> String {
    let mut out = String::new();
    for kind in kinds {
        for (k, part) in kind.collision.iter().enumerate() {
            if let CollisionShape::ConvexMesh(mesh) = &part.shape {
                let v: Vec<f64> = mesh.vertices.iter().flatten().copied().collect();
                let f: Vec<String> = mesh.faces.iter().flatten().map(|i| i.to_string()).collect();
                let _ = write!(out, "\n    <mesh name=\"{}\" vertex=\"{}\" face=\"{}\"/>", mesh_name(kind, k), nums(&v), f.join(" "));
            }
        }
    }
    out
}

/// The name of object instance `i`'s body.
pub fn object_body_name(i: usize) -> String {
    format!("obj{i}")
}

/// One free-floating object body at `world_from_object`.
pub fn object_body(i: usize, kind: &ObjectKind, world_from_object: &Pose) -> String {
    let mut out = String::new();
    let q = quat_wxyz(world_from_object);
    let _ = write!(
        out,
        "\n    <body name=\"{}\" pos=\"{}\" quat=\"{}\">\n      <freejoint name=\"obj{i}_free\"/>\n      <inertial pos=\"{}\" mass=\"{}\" fullinertia=\"{}\"/>",
        object_body_name(i),
        nums(&pos(world_from_object)),
        nums(&q),
        nums(&kind.com),
        kind.mass,
        nums(&kind.inertia)
    );
    let f = kind.material.friction;
    let rgba = nums(&kind.rgba);
    for (k, part) in kind.collision.iter().enumerate() {
        let (ty, size, mesh) = match &part.shape {
            CollisionShape::Box { half_extents } => ("box", nums(half_extents), None),
            CollisionShape::Cylinder { radius, length } => ("cylinder", nums(&[*radius, length / 2.0]), None),
            CollisionShape::Sphere { radius } => ("sphere", nums(&[*radius]), None),
            CollisionShape::ConvexMesh(_) => ("mesh", String::new(), Some(mesh_name(kind, k))),
        };
        let size_attr = if size.is_empty() { String::new() } else { format!(" size=\"{size}\"") };
        let mesh_attr = mesh.map(|m| format!(" mesh=\"{m}\"")).unwrap_or_default();
        let _ = write!(
            out,
            "\n      <geom name=\"obj{i}_g{k}\" type=\"{ty}\"{size_attr}{mesh_attr} pos=\"{}\" quat=\"{}\" friction=\"{}\" rgba=\"{rgba}\" contype=\"1\" conaffinity=\"3\" density=\"0\" group=\"0\"/>",
            nums(&pos(&part.origin)),
            nums(&quat_wxyz(&part.origin)),
            nums(&f)
        );
    }
    out.push_str("\n    </body>");
    out
}

/// Assembles a complete scene document from fragments and generated text.
pub fn assemble(model_name: &str, fragments: &[Fragment], extra_assets: &str, extra_bodies: &str, keyframe: &str) -> String {
    let mut out = String::new();
    let _ = write!(
        out,
        "<mujoco model=\"{model_name}\">\n  <compiler angle=\"radian\" autolimits=\"true\"/>\n  {OPTION}\n  <size memory=\"64M\"/>\n  <visual>\n    <global offwidth=\"1280\" offheight=\"960\"/>\n  </visual>"
    );
    for section in SECTIONS {
        let mut body = String::new();
        for frag in fragments {
            for (name, inner) in &frag.sections {
                if name == section && !inner.is_empty() {
                    body.push_str("\n    ");
                    body.push_str(inner);
                }
            }
        }
        if section == "asset" {
            body.push_str(extra_assets);
        }
        if section == "worldbody" {
            body.push_str(extra_bodies);
        }
        if !body.is_empty() {
            let _ = write!(out, "\n  <{section}>{body}\n  </{section}>");
        }
    }
    if !keyframe.is_empty() {
        let _ = write!(out, "\n  <keyframe>\n    {keyframe}\n  </keyframe>");
    }
    out.push_str("\n</mujoco>\n");
    out
}

/// A keyframe element with the given state.
pub fn keyframe(name: &str, qpos: &[f64], ctrl: &[f64]) -> String {
    format!("<key name=\"{name}\" qpos=\"{}\" ctrl=\"{}\"/>", nums(qpos), nums(ctrl))
}

/// The fixed fragments of every scene: robot, table, lights, camera.
pub fn standard_fragments() -> Result<Vec<Fragment>> {
    let dir = mjcf_dir();
    ["panda.xml", "table.xml", "lights.xml", "camera.xml"].iter().map(|f| Fragment::load(&dir.join(f))).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fragment_keeps_sections_and_drops_others() {
        let f = Fragment::parse(r#"<mujoco><compiler angle="radian"/><worldbody><geom size="1"/><body/></worldbody><keyframe><key/></keyframe></mujoco>"#).unwrap();
        assert_eq!(f.sections.len(), 1);
        assert_eq!(f.sections[0].0, "worldbody");
        assert!(f.sections[0].1.contains("<geom size=\"1\"/>"));
    }

    #[test]
    fn non_mujoco_root_is_an_error() {
        assert!(Fragment::parse("<robot/>").is_err());
    }

    #[test]
    fn numbers_round_trip() {
        let x = 0.1f64 + 0.2;
        assert_eq!(nums(&[x]).parse::<f64>().unwrap(), x);
    }
}
