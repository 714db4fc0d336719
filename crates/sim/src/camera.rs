//! The single-view depth camera, by ray casting (`mj_multiRay`; no OpenGL, no display):
//! z-depth, geom ids (hence perfect instance masks), a Lambert-shaded RGB image from geom
//! colours for people to look at, an optional depth-noise model ([`super::depth_noise`]), and
//! back-projection.
use super::depth_noise::DepthNoise;
use super::world::Layout;
use anyhow::{anyhow, Result};
use geometry::math::{pose_from_pos_mat, Pose};
use geometry::observation::intrinsics_from_fovy;
use geometry::observation::{Intrinsics, Observation, NO_INSTANCE};
use mujoco_rs::prelude::*;
use mujoco_rs::wrappers::mj_model::traits::ModelType;
use nalgebra::{Matrix3, Vector3};
use rand::Rng;
use serde::{Deserialize, Serialize};

/// Camera settings.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct CameraConfig {
    /// Image width, pixels.
    pub width: usize,
    /// Image height, pixels.
    pub height: usize,
    /// Optional depth noise (none, d415 or giga).
    pub noise: Option<DepthNoise>,
    /// Farthest depth returned, metres.
    pub max_depth: f64,
}

impl Default for CameraConfig {
    fn default() -> Self {
        CameraConfig { width: 640, height: 480, noise: None, max_depth: 3.0 }
    }
}

/// One rendered view.
#[derive(Clone, Debug)]
pub struct Frame {
    /// Intrinsics.
    pub intrinsics: Intrinsics,
    /// World pose of the OpenCV camera frame.
    pub world_from_camera: Pose,
    /// z-depth per pixel, metres, 0 = no return.
    pub depth: Vec<f32>,
    /// Instance id per pixel ([`NO_INSTANCE`] for table, robot, background).
    pub instance_mask: Vec<i32>,
    /// Geom id per pixel, -1 for none.
    pub geom: Vec<i32>,
    /// Shaded colour image, RGB8 row-major.
    pub rgb: Vec<u8>,
}

/// The camera's OpenCV-frame pose and intrinsics in the current state (`forward` done).
pub fn camera_pose<M: ModelType>(data: &MjData<M>, layout: &Layout, cfg: &CameraConfig) -> Result<(Pose, Intrinsics)> {
    let cam = layout.camera.ok_or_else(|| anyhow!("the model has no camera named 'depth_cam'"))?;
    let model = data.model();
    let fovy = model.cam_fovy()[cam];
    // MuJoCo's camera frame has +y up and looks along -z; OpenCV's has +y down, looks along +z.
    let mj = pose_from_pos_mat(data.cam_xpos()[cam], data.cam_xmat()[cam]);
    let flip = nalgebra::UnitQuaternion::from_rotation_matrix(&nalgebra::Rotation3::from_matrix_unchecked(Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0))));
    let world_from_camera = Pose::from_parts(mj.translation, mj.rotation * flip);
    Ok((world_from_camera, intrinsics_from_fovy(fovy, cfg.width, cfg.height)))
}

/// Renders depth, masks and colour. `rng` drives the noise model (unused without noise).
pub fn render<M: ModelType, R: Rng>(data: &mut MjData<M>, layout: &Layout, cfg: &CameraConfig, rng: &mut R) -> Result<Frame> {
    let (world_from_camera, k) = camera_pose(data, layout, cfg)?;
    Ok(render_view(data, layout, &world_from_camera, &k, cfg, rng))
}

/// Renders like [`render`] from any OpenCV-frame camera pose with intrinsics `k` (e.g. a side
/// view for replays); `cfg` gives the range and the noise model, not the resolution.
pub fn render_view<M: ModelType, R: Rng>(data: &mut MjData<M>, layout: &Layout, world_from_camera: &Pose, k: &Intrinsics, cfg: &CameraConfig, rng: &mut R) -> Frame {
    let (world_from_camera, k) = (*world_from_camera, *k);
    let rot = world_from_camera.rotation.to_rotation_matrix();
    let n = k.width * k.height;
    let mut dirs = Vec::with_capacity(n);
    for v in 0..k.height {
        for u in 0..k.width {
            let r = k.ray(u, v);
            let d = rot * Vector3::new(r[0], r[1], r[2]);
            dirs.push([d.x, d.y, d.z]);
        }
    }
    let origin = world_from_camera.translation.vector;
    let mut normals = vec![[0.0; 3]; n];
    // Groups 0 (objects, table) and 1 (robot) are seen; 2+ (markers) are not.
    let groups: [u8; 6] = [1, 1, 0, 0, 0, 0];
    let (geoms, dist) = data.multi_ray(&[origin.x, origin.y, origin.z], &dirs, Some(&groups), true, None, cfg.max_depth * 2.0, Some(&mut normals));
    let mut depth = vec![0f32; n];
    let mut geom = vec![-1i32; n];
    let mut instance_mask = vec![NO_INSTANCE; n];
    let mut rgb = vec![0u8; 3 * n];
    let model = data.model();
    let geom_rgba = model.geom_rgba();
    let geom_matid = model.geom_matid();
    let mat_rgba = model.mat_rgba();
    // A light from above and slightly behind the camera.
    let light = Vector3::new(0.3, -0.2, 1.0).normalize();
    for i in 0..n {
        // The ray vector has unit z in the camera frame, so its parameter is the z-depth.
        let Some(g) = geoms[i] else {
            rgb[3 * i..3 * i + 3].copy_from_slice(&[40, 42, 48]);
            continue;
        };
        let z = dist[i];
        if !(z > 0.0) || z > cfg.max_depth {
            continue;
        }
        depth[i] = z as f32;
        geom[i] = g as i32;
        instance_mask[i] = layout.geom_instance[g];
        let base = if geom_matid[g] >= 0 { mat_rgba[geom_matid[g] as usize] } else { geom_rgba[g] };
        let nrm = Vector3::from(normals[i]);
        let shade = 0.35 + 0.65 * nrm.dot(&light).abs();
        for c in 0..3 {
            rgb[3 * i + c] = (255.0 * (base[c] as f64 * shade).clamp(0.0, 1.0)) as u8;
        }
    }
    if let Some(noise) = cfg.noise {
        noise.apply(&mut depth, k.width, k.height, rng);
    }
    Frame { intrinsics: k, world_from_camera, depth, instance_mask, geom, rgb }
}

/// The planner's view of a frame.
pub fn observation(frame: &Frame, target_instances: &[usize], table_height: f64) -> Observation {
    Observation {
        intrinsics: frame.intrinsics,
        world_from_camera: frame.world_from_camera,
        depth: frame.depth.clone(),
        instance_mask: frame.instance_mask.clone(),
        rgb: frame.rgb.clone(),
        clouds: geometry::perception::back_project(&frame.intrinsics, &frame.world_from_camera, &frame.depth, &frame.instance_mask),
        target_instances: target_instances.to_vec(),
        table_height,
    }
}
