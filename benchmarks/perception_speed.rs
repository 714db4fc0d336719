//! Perception micro-benchmark on a synthetic 640x480 view of a dense pile (no simulator):
//! grasp-graph construction per candidate, TSDF fusion + surface nets + parry BVH for one
//! view, one hand collision test, the samplers and the clutteredness count.
//!
//! Run: `cargo run --release --example perception_speed` (RAYON_NUM_THREADS=1 for one core).
use clutterbench::grasp::{HandGeometry, NormalSampler, NormalSamplerConfig, UniformSampler, UniformSamplerConfig};
use clutterbench::observation::{Intrinsics, Observation};
use clutterbench::perception::tsdf::{look_at, render_spheres};
use clutterbench::perception::{
    back_project, clutteredness, ClutterConfig, CollisionConfig, GraphBatch, OccupancyGrid, SceneClouds, SceneCollider,
    SceneMesh, Tsdf, TsdfConfig,
};
use nalgebra::Point3;
use rand::Rng;
use std::time::Instant;

/// Median wall time of `reps` runs of `f`, seconds.
fn median<T>(reps: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut times = Vec::with_capacity(reps);
    let mut last = None;
    for _ in 0..reps {
        let t = Instant::now();
        last = Some(std::hint::black_box(f()));
        times.push(t.elapsed().as_secs_f64());
    }
    times.sort_by(|a, b| a.partial_cmp(b).unwrap());
    (times[reps / 2], last.unwrap())
}

fn main() {
    // A dense pile stand-in: up to 24 non-overlapping spheres of 2-3.5 cm radius resting on
    // the table over 0.3 x 0.3 m (rejection sampled, fixed seed).
    let mut rng = clutterbench::rng::stream(7);
    let mut spheres: Vec<(Point3<f64>, f64)> = Vec::new();
    for _ in 0..5000 {
        if spheres.len() == 24 {
            break;
        }
        let r = rng.gen_range(0.02..0.035);
        let c = Point3::new(0.5 + rng.gen_range(-0.15..0.15), rng.gen_range(-0.15..0.15), r);
        if spheres.iter().all(|(d, s)| (d - c).norm() > r + s + 0.003) {
            spheres.push((c, r));
        }
    }
    let intr = Intrinsics { width: 640, height: 480, fx: 616.0, fy: 616.0, cx: 320.0, cy: 240.0 };
    let cam = look_at(Point3::new(1.05, 0.0, 0.62), Point3::new(0.5, 0.0, 0.0));
    let (depth, mask) = render_spheres(&intr, &cam, &spheres, Some(0.0));
    let (t_bp, clouds) = median(5, || back_project(&intr, &cam, &depth, &mask));
    let obs = Observation {
        intrinsics: intr,
        world_from_camera: cam,
        depth: depth.clone(),
        instance_mask: mask.clone(),
        clouds,
        target_instances: vec![0, 1, 2],
        table_height: 0.0,
    };
    let n_points: usize = obs.clouds.iter().map(|c| c.points.len()).sum();
    println!("scene: {} visible instances, {} points, 640x480", obs.clouds.len(), n_points);
    println!("rayon threads: {}", rayon::current_num_threads());
    println!("{:<52} {:>12}", "step", "time");
    println!("{:<52} {:>9.2} ms", "back-project depth + mask to clouds", t_bp * 1e3);

    let hand = HandGeometry::default();
    let sc = SceneClouds::from_observation(&obs);
    let targets: Vec<usize> = obs.target_instances.iter().copied().filter(|t| sc.get(*t).is_some()).collect();
    let uniform = UniformSampler::new(UniformSamplerConfig::default(), hand.clone());
    let (t_us, cands) = median(5, || {
        targets
            .iter()
            .flat_map(|&t| uniform.sample(&obs, t, 1 + t as u64).grasps.into_iter().map(move |g| (g, t)))
            .collect::<Vec<_>>()
    });
    println!("{:<52} {:>9.1} us", "uniform sampler, per candidate", t_us / cands.len() as f64 * 1e6);

    let grid = OccupancyGrid::object_centred(sc.get(targets[0]).unwrap().points).unwrap();
    let normal = NormalSampler::new(NormalSamplerConfig::default(), hand.clone());
    let (t_ns, ns) = median(5, || normal.sample(&grid, targets[0], 3));
    println!("{:<52} {:>9.1} us", "normal sampler (partial grid), per candidate", t_ns / ns.grasps.len().max(1) as f64 * 1e6);

    let (t_sc, _) = median(9, || SceneClouds::from_observation(&obs).objects.len());
    println!("{:<52} {:>9.2} ms", "scene cloud bounds (once per scene)", t_sc * 1e3);
    let (t_g, batch) = median(5, || GraphBatch::build(&sc, &cands));
    println!(
        "{:<52} {:>9.1} us",
        format!("grasp graph, per candidate ({} cands, {:.1} nodes avg)", cands.len(), batch.num_nodes() as f64 / batch.len() as f64),
        t_g / cands.len() as f64 * 1e6
    );

    let cfg = TsdfConfig::over_table(0.5, 0.0, 0.0);
    let d = cfg.dims();
    let (t_tsdf, tsdf) = median(5, || Tsdf::from_observation(&obs, cfg));
    let (t_mesh, mesh) = median(5, || SceneMesh::from_tsdf(&tsdf));
    let (t_bvh, tri) = median(5, || mesh.to_trimesh().unwrap());
    println!("{:<52} {:>9.2} ms", format!("TSDF fusion ({}x{}x{} voxels, 3 mm)", d[0], d[1], d[2]), t_tsdf * 1e3);
    println!("{:<52} {:>9.2} ms", format!("surface nets ({} triangles)", mesh.triangles.len()), t_mesh * 1e3);
    println!("{:<52} {:>9.2} ms", "parry TriMesh + BVH + pseudo-normals", t_bvh * 1e3);
    println!("{:<52} {:>9.2} ms", "TSDF + mesh + TriMesh, one view", (t_tsdf + t_mesh + t_bvh) * 1e3);

    let collider = SceneCollider::new(Some(tri), 0.0, CollisionConfig::default());
    let exact;
    let (t_c, hits) = median(5, || cands.iter().filter(|(g, _)| collider.collides(&hand, g)).count());
    println!(
        "{:<52} {:>9.1} us",
        format!("collision test, per candidate ({}/{} collide)", hits, cands.len()),
        t_c / cands.len() as f64 * 1e6
    );
    {
        let (t_check, reports) = median(5, || cands.iter().map(|(g, _)| collider.check(&hand, g)).collect::<Vec<_>>());
        let count = |f: fn(&clutterbench::perception::CollisionReport) -> bool| reports.iter().filter(|r| f(r)).count();
        println!(
            "{:<52} {:>9.1} us",
            format!(
                "  full report (at grasp {}, approach {}, table {})",
                count(|r| r.at_grasp),
                count(|r| r.on_approach),
                count(|r| r.below_table)
            ),
            t_check / cands.len() as f64 * 1e6
        );
        // Agreement with the exact scene (sphere meshes at their true poses): the stand-in for
        // the MuJoCo agreement figure, which needs the simulator.
        let (mut v, mut idx) = (Vec::new(), Vec::new());
        for (c, r) in &spheres {
            let (bv, bi) = parry3d::shape::Ball::new(*r as f32).to_trimesh(40, 20);
            let o = v.len() as u32;
            v.extend(bv.into_iter().map(|p| p + c.coords.cast::<f32>()));
            idx.extend(bi.into_iter().map(|t| [t[0] + o, t[1] + o, t[2] + o]));
        }
        let truth = parry3d::shape::TriMesh::with_flags(v, idx, parry3d::shape::TriMeshFlags::ORIENTED).unwrap();
        exact = SceneCollider::new(Some(truth), 0.0, CollisionConfig::default());
        let verdicts: Vec<(bool, bool)> = cands.iter().map(|(g, _)| (exact.collides(&hand, g), collider.collides(&hand, g))).collect();
        let agree = verdicts.iter().filter(|(a, b)| a == b).count();
        let missed = verdicts.iter().filter(|(a, b)| *a && !*b).count();
        let extra = verdicts.iter().filter(|(a, b)| !*a && *b).count();
        println!(
            "  reconstructed vs exact scene: agree {agree}/{} ({:.1}%), missed collisions {missed}, spurious {extra}",
            cands.len(),
            100.0 * agree as f64 / cands.len() as f64
        );
    }
    {
        // Sample quality without the simulator: share of collision-free candidates (exact scene).
        let mut free_u = 0;
        let mut free_n = 0;
        let mut n_n = 0;
        for &t in &targets {
            free_u += uniform.sample(&obs, t, 1 + t as u64).grasps.iter().filter(|g| !exact.collides(&hand, g)).count();
            let grid = OccupancyGrid::object_centred(sc.get(t).unwrap().points).unwrap();
            let gs = normal.sample(&grid, t, 3 + t as u64).grasps;
            n_n += gs.len();
            free_n += gs.iter().filter(|g| !exact.collides(&hand, g)).count();
        }
        println!("  collision-free vs exact scene: uniform {free_u}/{}, normal-constrained (partial grid) {free_n}/{n_n}", cands.len());
    }
    let (t_cl, _) = median(9, || clutteredness(&sc, &targets, 0.0, &ClutterConfig::default()));
    println!("{:<52} {:>9.2} ms", format!("clutteredness of {} targets", targets.len()), t_cl * 1e3);
}
