//! A free-floating Franka hand placed into a scene's ground truth, for asking MuJoCo's own
//! collision detection whether a grasp pose intersects anything. The hand's geoms are those
//! of mjcf/panda.xml's `panda_hand` body (moved onto a mocap body at the TCP); the objects sit
//! at their rest poses. Used to check the planners' parry collision model.
use super::mjcf::{self, Fragment};
use super::scene::Scene;
use anyhow::{anyhow, Context, Result};
use geometry::math::{quat_wxyz, Pose};
use mujoco_rs::prelude::*;

/// MuJoCo's verdict for one hand pose.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ProbeVerdict {
    /// A hand geom penetrates an object geom.
    pub objects: bool,
    /// A hand geom penetrates the table.
    pub table: bool,
    /// Deepest hand-object penetration, metres (0 when none).
    pub depth: f64,
}

/// The probe model and its data.
pub struct HandProbe {
    model: Box<MjModel>,
    finger_qpos: [usize; 2],
    hand_geoms: Vec<bool>,
    object_geoms: Vec<bool>,
    table_geom: usize,
}

/// The inner XML of `panda_hand` (its geoms, site and finger bodies) from mjcf/panda.xml.
fn hand_inner_xml() -> Result<String> {
    let path = mjcf::mjcf_dir().join("panda.xml");
    let text = std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
    let doc = roxmltree::Document::parse(&text)?;
    let hand = doc.descendants().find(|n| n.has_tag_name("body") && n.attribute("name") == Some("panda_hand")).ok_or_else(|| anyhow!("{} has no body named panda_hand", path.display()))?;
    Ok(hand.children().filter(|n| n.is_element() && !n.has_tag_name("inertial")).map(|n| &text[n.range()]).collect::<Vec<_>>().join("\n"))
}

impl HandProbe {
    /// Builds the probe for a settled scene.
    pub fn new(scene: &Scene) -> Result<HandProbe> {
        let dir = mjcf::mjcf_dir();
        let panda = Fragment::load(&dir.join("panda.xml"))?;
        let defaults: Vec<(String, String)> = panda.sections.into_iter().filter(|(n, _)| n == "default").collect();
        let table = Fragment::load(&dir.join("table.xml"))?;
        let frags = [Fragment { sections: defaults }, table];
        // The TCP frame is the hand frame moved 0.1034 m along its z.
        let hand = format!("\n    <body name=\"probe\" mocap=\"true\">\n      <body name=\"probe_hand\" childclass=\"panda\" pos=\"0 0 -0.1034\">\n{}\n      </body>\n    </body>", hand_inner_xml()?);
        let mut bodies = hand;
        for inst in &scene.instances {
            // The objects keep their free joints (MuJoCo skips contacts between two bodies that
            // are both fixed to the world, which a mocap hand is); the probe never steps, so
            // they stay at their rest poses.
            bodies.push_str(&mjcf::object_body(inst.id, &scene.kinds[inst.kind], &scene.rest_poses[inst.id]));
        }
        let kinds: Vec<_> = scene.kinds.iter().collect();
        let xml = mjcf::assemble("hand_probe", &frags, &mjcf::object_assets(&kinds), &bodies, "");
        let model = MjModel::from_xml_string(&xml).map_err(|e| anyhow!("MuJoCo rejected the probe model: {e}"))?;
        let fl = model.name_to_id(MjtObjBase::mjOBJ_JOINT, "finger_left").ok_or_else(|| anyhow!("probe lacks finger_left"))?;
        let fr = model.name_to_id(MjtObjBase::mjOBJ_JOINT, "finger_right").ok_or_else(|| anyhow!("probe lacks finger_right"))?;
        let finger_qpos = [model.jnt_qposadr()[fl] as usize, model.jnt_qposadr()[fr] as usize];
        let probe_body = model.name_to_id(MjtObjBase::mjOBJ_BODY, "probe").expect("probe body");
        let names: Vec<String> = (0..model.ffi().ngeom as usize).map(|g| model.id_to_name(MjtObjBase::mjOBJ_GEOM, g).unwrap_or("").to_string()).collect();
        let hand_geoms = model.geom_bodyid().iter().map(|&b| super::world::descends_from(model.body_parentid(), b as usize, probe_body)).collect();
        let object_geoms = names.iter().map(|n| n.starts_with("obj")).collect();
        let table_geom = model.name_to_id(MjtObjBase::mjOBJ_GEOM, "table").ok_or_else(|| anyhow!("probe lacks the table"))?;
        Ok(HandProbe { model: Box::new(model), finger_qpos, hand_geoms, object_geoms, table_geom })
    }

    /// Places the hand with its TCP at `world_from_tcp`, fingers open to `width`, and runs
    /// MuJoCo's collision detection. A contact counts when its distance is negative.
    pub fn check(&self, world_from_tcp: &Pose, width: f64) -> ProbeVerdict {
        let mut data = MjData::new(self.model.as_ref());
        let p = world_from_tcp.translation.vector;
        data.mocap_pos_mut()[0] = [p.x, p.y, p.z];
        data.mocap_quat_mut()[0] = quat_wxyz(world_from_tcp);
        let q = (width / 2.0).clamp(0.0, super::world::FINGER_MAX);
        data.qpos_mut()[self.finger_qpos[0]] = q;
        data.qpos_mut()[self.finger_qpos[1]] = q;
        data.forward();
        let mut v = ProbeVerdict::default();
        for c in data.contact() {
            if c.dist >= 0.0 {
                continue;
            }
            let (a, b) = (c.geom1 as usize, c.geom2 as usize);
            for (h, o) in [(a, b), (b, a)] {
                if self.hand_geoms[h] && self.object_geoms[o] {
                    v.objects = true;
                    v.depth = v.depth.max(-c.dist);
                }
                if self.hand_geoms[h] && o == self.table_geom {
                    v.table = true;
                }
            }
        }
        v
    }
}
