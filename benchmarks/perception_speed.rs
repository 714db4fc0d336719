//! Perception micro-benchmark on synthetic 640x480 views of sphere piles (no simulator):
//! grasp-graph construction per candidate, TSDF fusion + surface nets + parry BVH for one
//! view, one hand collision test, the samplers and the clutteredness count; then, per scene
//! density, how often the reconstructed-mesh collision verdict agrees with the exact scene's
//! and which share of each sampler's candidates is collision-free in the exact scene.
//!
//! Run: `cargo bench --bench perception_speed` (RAYON_NUM_THREADS=1 for one core). Writes
//! results/bench/perception_speed.csv (timings) and results/bench/perception_quality.csv.
use clutterbench::grasp::{Grasp, HandGeometry, NormalSampler, NormalSamplerConfig, UniformSampler, UniformSamplerConfig};
use clutterbench::math::Pose;
use clutterbench::observation::{Intrinsics, Observation};
use clutterbench::perception::synthetic::{look_at, render_spheres};
use clutterbench::perception::{back_project, clutteredness, ClutterConfig, CollisionConfig, ExactScene, GraspGraphs, Primitive, SceneClouds, SceneCollider, SceneMesh, Tsdf, TsdfConfig};
use clutterbench::voxel::OccupancyGrid;
use clutterbench::voxel::GRID_VOXELS;
use clutterbench::voxel::{linear_index, voxel_centre, voxel_from_index};
use nalgebra::{Point3, Translation3, UnitQuaternion};
use rand::Rng;
use std::time::Instant;

/// Printed lines that also become rows of results/bench/perception_speed.csv.
#[derive(Default)]
struct Rows(Vec<String>);

impl Rows {
    /// Prints and records one timing: `value` in `unit` (ms or us).
    fn time(&mut self, step: &str, value: f64, unit: &str) {
        println!("{step:<56} {value:>9.2} {unit}");
        self.0.push(format!("{},{value:.3},{unit}", step.replace(',', ";")));
    }
}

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

/// Up to `n` non-overlapping spheres of 2-3.5 cm radius resting on the table over
/// 0.3 x 0.3 m around (0.5, 0), rejection sampled from `seed`.
fn pile(n: usize, seed: u64) -> Vec<(Point3<f64>, f64)> {
    let mut rng = clutterbench::rng::stream(seed);
    let mut spheres: Vec<(Point3<f64>, f64)> = Vec::new();
    for _ in 0..5000 {
        if spheres.len() == n {
            break;
        }
        let r = rng.gen_range(0.02..0.035);
        let c = Point3::new(0.5 + rng.gen_range(-0.15..0.15), rng.gen_range(-0.15..0.15), r);
        if spheres.iter().all(|(d, s)| (d - c).norm() > r + s + 0.003) {
            spheres.push((c, r));
        }
    }
    spheres
}

/// The observation of a pile from the workspace camera of `mjcf/camera.xml`.
fn observe(spheres: &[(Point3<f64>, f64)]) -> Observation {
    let intr = Intrinsics { width: 640, height: 480, fx: 616.0, fy: 616.0, cx: 320.0, cy: 240.0 };
    let cam = look_at(Point3::new(1.05, 0.0, 0.62), Point3::new(0.5, 0.0, 0.0));
    let (depth, mask) = render_spheres(&intr, &cam, spheres, Some(0.0));
    let clouds = back_project(&intr, &cam, &depth, &mask);
    Observation { intrinsics: intr, world_from_camera: cam, depth, instance_mask: mask, rgb: vec![0; 3 * 640 * 480], clouds, target_instances: vec![0, 1, 2], table_height: 0.0 }
}

/// The exact scene: the spheres as parry balls.
fn exact_collider(spheres: &[(Point3<f64>, f64)]) -> SceneCollider {
    let mut scene = ExactScene::new();
    for (c, r) in spheres {
        scene.push(Pose::from_parts(Translation3::from(c.coords), UnitQuaternion::identity()), Primitive::Sphere { radius: *r });
    }
    scene.collider(0.0, CollisionConfig::default()).unwrap()
}

/// The TSDF settings of the quality section; `OCCLUDED_DEPTH=<metres>` overrides how far
/// behind a seen surface occluded space counts as solid (`inf` for all of it).
fn tsdf_config() -> TsdfConfig {
    let mut cfg = TsdfConfig::over_table(0.5, 0.0, 0.0);
    if let Ok(v) = std::env::var("OCCLUDED_DEPTH") {
        cfg.occluded_depth = v.parse().expect("OCCLUDED_DEPTH must be a number of metres or inf");
    }
    cfg
}

fn reconstructed_collider(obs: &Observation) -> SceneCollider {
    let tsdf = Tsdf::from_observation(obs, tsdf_config());
    SceneCollider::from_scene_mesh(&SceneMesh::from_tsdf(&tsdf), 0.0, CollisionConfig::default()).unwrap()
}

fn timings(rows: &mut Rows) {
    let spheres = pile(24, 7);
    let obs = observe(&spheres);
    let intr = obs.intrinsics;
    let (t_bp, _) = median(5, || back_project(&intr, &obs.world_from_camera, &obs.depth, &obs.instance_mask));
    let n_points: usize = obs.clouds.iter().map(|c| c.points.len()).sum();
    println!("timing scene: {} visible spheres, {} points, 640x480; rayon threads: {}", obs.clouds.len(), n_points, rayon::current_num_threads());
    println!("{:<56} {:>12}", "step", "median");
    rows.time("back-project depth + mask to clouds", t_bp * 1e3, "ms");

    let hand = HandGeometry::default();
    let sc = SceneClouds::from_observation(&obs);
    let targets: Vec<usize> = obs.target_instances.iter().copied().filter(|t| sc.get(*t).is_some()).collect();
    let uniform = UniformSampler::new(UniformSamplerConfig::default(), hand.clone());
    let (t_us, cands) = median(5, || targets.iter().flat_map(|&t| uniform.sample(&obs, t, 1 + t as u64).grasps.into_iter().map(move |g| (g, t))).collect::<Vec<_>>());
    rows.time("uniform sampler, per candidate", t_us / cands.len() as f64 * 1e6, "us");
    let grid = OccupancyGrid::object_centred(sc.get(targets[0]).unwrap().points).unwrap();
    let normal = NormalSampler::new(NormalSamplerConfig::default(), hand.clone());
    let (t_ns, ns) = median(5, || normal.sample(&grid, targets[0], 3));
    rows.time("normal sampler (partial grid), per candidate", t_ns / ns.grasps.len().max(1) as f64 * 1e6, "us");

    let (t_sc, _) = median(9, || SceneClouds::from_observation(&obs).objects.len());
    rows.time("scene cloud bounds (once per scene)", t_sc * 1e3, "ms");
    let (t_g, batch) = median(5, || GraspGraphs::build(&sc, &cands));
    rows.time(&format!("grasp graph, per candidate ({} cands, {:.1} nodes avg)", cands.len(), batch.num_nodes() as f64 / batch.len() as f64), t_g / cands.len() as f64 * 1e6, "us");

    let cfg = TsdfConfig::over_table(0.5, 0.0, 0.0);
    let d = cfg.dims();
    let (t_tsdf, tsdf) = median(5, || Tsdf::from_observation(&obs, cfg));
    let (t_mesh, mesh) = median(5, || SceneMesh::from_tsdf(&tsdf));
    let (t_bvh, tri) = median(5, || mesh.to_trimesh().unwrap());
    rows.time(&format!("TSDF fusion ({}x{}x{} voxels, 3 mm)", d[0], d[1], d[2]), t_tsdf * 1e3, "ms");
    rows.time(&format!("surface nets ({} triangles)", mesh.triangles.len()), t_mesh * 1e3, "ms");
    rows.time("parry TriMesh + BVH + pseudo-normals", t_bvh * 1e3, "ms");
    rows.time("TSDF + mesh + TriMesh, one view", (t_tsdf + t_mesh + t_bvh) * 1e3, "ms");

    let collider = SceneCollider::new(Some(tri), 0.0, CollisionConfig::default());
    let (t_c, hits) = median(5, || cands.iter().filter(|(g, _)| collider.collides(&hand, g)).count());
    rows.time(&format!("collision test `collides`, per candidate ({hits}/{} hit)", cands.len()), t_c / cands.len() as f64 * 1e6, "us");
    let (t_check, _) = median(5, || cands.iter().map(|(g, _)| collider.check(&hand, g)).collect::<Vec<_>>());
    rows.time("collision report `check` (every cause), per candidate", t_check / cands.len() as f64 * 1e6, "us");
    let (t_cl, _) = median(9, || clutteredness(&sc, &targets, 0.0, &ClutterConfig::default()));
    rows.time(&format!("clutteredness of {} targets", targets.len()), t_cl * 1e3, "ms");
}

/// The true complete shape of sphere `i` in the object-centred grid of its partial cloud:
/// what a perfect shape-completion network would output.
fn complete_grid(partial: &OccupancyGrid, centre: Point3<f64>, r: f64) -> OccupancyGrid {
    let mut g = OccupancyGrid::empty(partial.world_from_grid);
    for i in 0..GRID_VOXELS {
        let v = voxel_from_index(i);
        if (partial.world_from_grid * voxel_centre(v) - centre).norm() <= r {
            g.cells[linear_index(v)] = 1;
        }
    }
    g
}

fn quality(n: usize, seeds: std::ops::Range<u64>, csv: &mut Vec<String>) {
    let hand = HandGeometry::default();
    let uniform = UniformSampler::new(UniformSamplerConfig::default(), hand.clone());
    let normal = NormalSampler::new(NormalSamplerConfig { table_height: Some(0.0), ..Default::default() }, hand.clone());
    let (mut agree, mut total, mut missed, mut spurious) = (0, 0, 0, 0);
    let (mut agree_up, mut total_up) = (0, 0);
    let (mut free_u, mut n_u, mut free_p, mut n_p, mut free_c, mut n_c) = (0, 0, 0, 0, 0, 0);
    for seed in seeds.clone() {
        let spheres = pile(n, seed);
        let obs = observe(&spheres);
        let exact = exact_collider(&spheres);
        let rec = reconstructed_collider(&obs);
        let sc = SceneClouds::from_observation(&obs);
        for t in obs.target_instances.iter().copied().filter(|t| sc.get(*t).is_some()) {
            let us = uniform.sample(&obs, t, seed * 100 + t as u64).grasps;
            let partial = OccupancyGrid::object_centred(sc.get(t).unwrap().points).unwrap();
            let ps = normal.sample(&partial, t, seed * 100 + t as u64).grasps;
            let (c, r) = spheres[t];
            let cs = normal.sample(&complete_grid(&partial, c, r), t, seed * 100 + t as u64).grasps;
            let mut tally = |gs: &[Grasp], free: &mut usize, n: &mut usize| {
                for g in gs {
                    let (e, m) = (exact.check(&hand, g), rec.check(&hand, g));
                    total += 1;
                    agree += (e.any() == m.any()) as usize;
                    missed += (e.any() && !m.any()) as usize;
                    spurious += (!e.any() && m.any()) as usize;
                    if !e.below_table {
                        total_up += 1;
                        agree_up += (e.any() == m.any()) as usize;
                    }
                    *free += !e.any() as usize;
                    *n += 1;
                }
            };
            tally(&us, &mut free_u, &mut n_u);
            tally(&ps, &mut free_p, &mut n_p);
            tally(&cs, &mut free_c, &mut n_c);
        }
    }
    let pct = |a: usize, b: usize| 100.0 * a as f64 / b.max(1) as f64;
    println!(
        "{n:>2} spheres, scenes {seeds:?}: reconstructed vs exact verdicts agree {:.1}% of {total} ({:.1}% of {total_up} above the table); missed {missed}, spurious {spurious}",
        pct(agree, total),
        pct(agree_up, total_up)
    );
    println!(
        "   collision-free in the exact scene: uniform {:.1}% ({free_u}/{n_u}); normal-constrained, table filter on: partial grid {:.1}% ({free_p}/{n_p}), complete grid {:.1}% ({free_c}/{n_c})",
        pct(free_u, n_u),
        pct(free_p, n_p),
        pct(free_c, n_c)
    );
    csv.push(format!(
        "{n},{},{},{total},{:.2},{:.2},{missed},{spurious},{:.2},{:.2},{:.2}",
        seeds.start,
        seeds.end - 1,
        pct(agree, total),
        pct(agree_up, total_up),
        pct(free_u, n_u),
        pct(free_p, n_p),
        pct(free_c, n_c)
    ));
}

fn main() -> std::io::Result<()> {
    let mut rows = Rows::default();
    timings(&mut rows);
    println!();
    let occluded = tsdf_config().occluded_depth;
    println!("quality (occluded space solid for {occluded} m behind seen surfaces):");
    let mut quality_rows = Vec::new();
    for n in [8, 16, 24] {
        quality(n, 1..4, &mut quality_rows);
    }
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("results/bench");
    std::fs::create_dir_all(&out)?;
    let threads = rayon::current_num_threads();
    let mut csv = String::from("step,value,unit,rayon_threads\n");
    for r in &rows.0 {
        csv += &format!("{r},{threads}\n");
    }
    std::fs::write(out.join("perception_speed.csv"), csv)?;
    let mut q =
        String::from("spheres,first_seed,last_seed,candidates,agree_pct,agree_above_table_pct,missed,spurious,free_uniform_pct,free_normal_partial_pct,free_normal_complete_pct,occluded_depth_m\n");
    for r in &quality_rows {
        q += &format!("{r},{occluded}\n");
    }
    std::fs::write(out.join("perception_quality.csv"), q)?;
    println!("wrote results/bench/perception_speed.csv and perception_quality.csv");
    Ok(())
}
