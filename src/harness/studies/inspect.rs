//! `clutterbench inspect`: one scene's candidates from every sampler with their collision
//! flags, as a CSV and as pictures a person can check (candidates over the RGB image, one
//! candidate's hand outline, its grasp-frame voxel grids as slices).
use crate::grasp::{Grasp, HandGeometry};
use crate::imaging;
use crate::math::{pos, quat_wxyz};
use crate::perception::overlay;
use crate::perception::{GraspGraphs, SceneClouds};
use crate::planner::sampling::{sample_all, SamplerKind, Sources};
use crate::rng;
use crate::sim::camera::CameraConfig;
use crate::sim::hand_probe::HandProbe;
use crate::sim::scene::Scene;
use anyhow::{Context, Result};
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// `inspect`'s default candidates per target instance and sampler.
pub const DEFAULT_CANDIDATES: u64 = 20;

/// Writes the inspection folder for one scene; returns the number of candidates.
pub fn inspect(scene: &Scene, cam: &CameraConfig, k: usize, dir: &Path) -> Result<usize> {
    crate::sim::export::write_scene_dir(scene, cam, dir)?;
    let mut data = scene.settled_data();
    let (frame, obs) = scene.observe(&mut data, cam)?;
    let candidates = sample_all(&SamplerKind::GEOMETRIC, &obs, Sources::scene(scene), k, rng::derive(scene.seed, "inspect"))?;
    let hand = HandGeometry::default();
    let t = Instant::now();
    // The same reconstruction and checker the object-centric planners use.
    let recon = crate::planner::scene_collider(&obs)?;
    let reconstruct_ms = t.elapsed().as_secs_f64() * 1e3;
    let t = Instant::now();
    let free = candidates.iter().filter(|(_, _, g)| !recon.collides(&hand, g)).count();
    let collide_us = t.elapsed().as_secs_f64() * 1e6 / candidates.len().max(1) as f64;
    let clouds = SceneClouds::from_observation(&obs);
    let t = Instant::now();
    let pairs: Vec<(Grasp, usize)> = candidates.iter().map(|(_, i, g)| (*g, *i)).collect();
    let all_graphs = GraspGraphs::build(&clouds, &pairs);
    let graph_us = t.elapsed().as_secs_f64() * 1e6 / candidates.len().max(1) as f64;
    eprintln!(
        "timing: TSDF + surface nets + parry mesh {reconstruct_ms:.1} ms; collision test {collide_us:.0} us/candidate ({free} of {} free); \
         grasp graph {graph_us:.0} us/candidate ({:.1} nodes on average)",
        candidates.len(),
        all_graphs.num_nodes() as f64 / all_graphs.len().max(1) as f64
    );
    drop(all_graphs);
    let probe = HandProbe::new(scene)?;
    let mut csv = String::from("sampler,instance,index,x,y,z,qw,qx,qy,qz,width,recon_at_grasp,recon_on_approach,below_table,mujoco_at_grasp\n");
    let mut img = frame.rgb.clone();
    let (w, h) = (frame.intrinsics.width, frame.intrinsics.height);
    let camera_from_world = frame.world_from_camera.inverse();
    let project = |p: nalgebra::Point3<f64>| frame.intrinsics.project(camera_from_world.transform_point(&p).coords.into());
    for (index, (sampler, inst, g)) in candidates.iter().enumerate() {
        let r = recon.check(&hand, g);
        let mj = probe.check(&g.pose, g.width);
        let (p, q) = (pos(&g.pose), quat_wxyz(&g.pose));
        let _ = writeln!(
            csv,
            "{},{inst},{index},{:.5},{:.5},{:.5},{:.5},{:.5},{:.5},{:.5},{:.4},{},{},{},{}",
            sampler.name(),
            p[0],
            p[1],
            p[2],
            q[0],
            q[1],
            q[2],
            q[3],
            g.width,
            r.at_grasp as u8,
            r.on_approach as u8,
            r.below_table as u8,
            mj.objects as u8
        );
        // The uniform and partial-grid candidates as approach lines (5 cm back from the TCP) and
        // closing axes; green = free for the reconstructed-mesh check, red = collides.
        if !sampler.privileged() {
            let colour = if r.any() { [230, 40, 40] } else { [40, 230, 60] };
            let tcp = g.position();
            let pre = nalgebra::Point3::from(g.pregrasp(0.05).translation.vector);
            let half = g.closing_axis() * (g.width / 2.0);
            if let (Some(a), Some(b)) = (project(pre), project(tcp)) {
                overlay::draw_segments(&mut img, w, h, &[(a, b)], colour);
            }
            if let (Some(a), Some(b)) = (project(tcp - half), project(tcp + half)) {
                overlay::draw_segments(&mut img, w, h, &[(a, b)], colour.map(|c| c / 2));
            }
        }
    }
    std::fs::write(dir.join("candidates.csv"), csv).with_context(|| format!("writing {}", dir.join("candidates.csv").display()))?;
    imaging::write_rgb(&dir.join("candidates.png"), w, h, &img)?;
    // The first uniform candidate: its hand outline in its own picture, and its grasp graph's
    // grids as slices (target red).
    if let Some((_, inst, g)) = candidates.iter().find(|c| c.0 == SamplerKind::Uniform) {
        let mut one = frame.rgb.clone();
        overlay::draw_segments(&mut one, w, h, &overlay::hand_outline(&frame.intrinsics, &frame.world_from_camera, &hand, g), [255, 255, 0]);
        imaging::write_rgb(&dir.join("candidate0_hand.png"), w, h, &one)?;
        let batch = GraspGraphs::build(&clouds, &[(*g, *inst)]);
        let (gw, gh, slices) = overlay::graph_slices(&batch.graph(0), 4);
        imaging::write_rgb(&dir.join("grid_slices.png"), gw, gh, &slices)?;
    }
    Ok(candidates.len())
}
