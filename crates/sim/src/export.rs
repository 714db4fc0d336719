//! Writes one scene to a folder: scene.xml (a complete model that MuJoCo's own tools load,
//! objects at rest), rgb.png, depth.png (16-bit mm), mask.png (16-bit, instance id + 1),
//! mask_vis.png (false colour), and scene.json (objects, target, camera).
use super::camera::{self, CameraConfig, Frame};
use super::scene::{Scene, SettleStats};
use anyhow::{Context, Result};
use geometry::imaging;
use geometry::math::{pos, quat_wxyz};
use geometry::observation::Intrinsics;
use geometry::workspace::TABLE_HEIGHT;
use serde::Serialize;
use std::path::Path;

/// A pose as position + MuJoCo-order quaternion.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct PoseRecord {
    /// Position, metres.
    pub pos: [f64; 3],
    /// Orientation (w, x, y, z).
    pub quat_wxyz: [f64; 4],
}

impl PoseRecord {
    /// From a pose.
    pub fn new(p: &geometry::math::Pose) -> Self {
        PoseRecord { pos: pos(p), quat_wxyz: quat_wxyz(p) }
    }
}

/// One object in scene.json.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct ObjectRecord {
    /// Instance id (body `obj{id}` in scene.xml; mask value id + 1).
    pub instance: usize,
    /// Kind name.
    pub kind: String,
    /// Object set folder.
    pub set: String,
    /// URDF file, relative to the object library when inside it.
    pub urdf: String,
    /// Rest pose in the world.
    pub pose: PoseRecord,
    /// True for instances of the target kind.
    pub is_target: bool,
}

/// The camera in scene.json.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct CameraRecord {
    /// Pinhole intrinsics (pixels).
    pub intrinsics: Intrinsics,
    /// World pose of the camera frame (OpenCV convention: +z forward, +x right, +y down).
    pub world_from_camera: PoseRecord,
    /// Depth encoding of depth.png.
    pub depth_png: String,
    /// Mask encoding of mask.png.
    pub mask_png: String,
}

/// The whole scene.json.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct SceneRecord {
    /// Scenario name.
    pub scenario: String,
    /// Scene seed.
    pub seed: u64,
    /// Table top height, metres.
    pub table_height: f64,
    /// Target kind name.
    pub target_kind: String,
    /// Target instance ids.
    pub target_instances: Vec<usize>,
    /// Every object.
    pub objects: Vec<ObjectRecord>,
    /// The camera.
    pub camera: CameraRecord,
    /// Settling statistics (wall-clock fields are zeroed: they differ run to run).
    pub settle: SettleStats,
}

/// The description of a rendered scene.
pub fn record(scene: &Scene, frame: &Frame) -> SceneRecord {
    let lib = geometry::objects::library_dir();
    let objects = scene
        .instances
        .iter()
        .map(|inst| {
            let kind = &scene.kinds[inst.kind];
            let urdf = kind.urdf_path.strip_prefix(&lib).unwrap_or(&kind.urdf_path).display().to_string();
            ObjectRecord {
                instance: inst.id,
                kind: kind.name.clone(),
                set: kind.set.clone(),
                urdf,
                pose: PoseRecord::new(&scene.rest_poses[inst.id]),
                is_target: scene.target_instances.contains(&inst.id),
            }
        })
        .collect();
    let settle = SettleStats { build_s: 0.0, settle_s: 0.0, ..scene.stats.clone() };
    SceneRecord {
        scenario: scene.population.label.clone(),
        seed: scene.seed,
        table_height: TABLE_HEIGHT,
        target_kind: scene.target_kind_name().to_string(),
        target_instances: scene.target_instances.clone(),
        objects,
        camera: CameraRecord {
            intrinsics: frame.intrinsics,
            world_from_camera: PoseRecord::new(&frame.world_from_camera),
            depth_png: "uint16 millimetres of z-depth, 0 = no return".into(),
            mask_png: "uint16 instance id + 1, 0 = table, robot or background".into(),
        },
        settle,
    }
}

/// Renders the settled scene and writes every file into `dir` (created if needed).
pub fn write_scene_dir(scene: &Scene, cfg: &CameraConfig, dir: &Path) -> Result<SceneRecord> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating output folder {}", dir.display()))?;
    let mut data = scene.settled_data();
    let mut noise_rng = geometry::rng::stream(geometry::rng::derive(scene.seed, "camera-noise"));
    let frame = camera::render(&mut data, &scene.layout, cfg, &mut noise_rng)?;
    let (w, h) = (cfg.width, cfg.height);
    std::fs::write(dir.join("scene.xml"), scene.to_xml()).with_context(|| format!("writing {}", dir.join("scene.xml").display()))?;
    imaging::write_rgb(&dir.join("rgb.png"), w, h, &frame.rgb)?;
    imaging::write_depth_mm(&dir.join("depth.png"), w, h, &frame.depth)?;
    imaging::write_mask(&dir.join("mask.png"), w, h, &frame.instance_mask)?;
    imaging::write_rgb(&dir.join("mask_vis.png"), w, h, &imaging::mask_colours(&frame.instance_mask))?;
    let rec = record(scene, &frame);
    let json = serde_json::to_string_pretty(&rec)?;
    std::fs::write(dir.join("scene.json"), json + "\n").with_context(|| format!("writing {}", dir.join("scene.json").display()))?;
    Ok(rec)
}
