//! Simulator speed per scenario, as ratios against a raw reference measured in the same run.
//!
//! For each scenario (3 seeds): wall time to build and settle the scene, raw `mj_step` rate of
//! the settled scene with the arm holding its ready pose (the reference), ray-cast render time,
//! and one scripted grasp execution whose wall time is divided by the raw cost of the same
//! number of steps (the harness's execution overhead). Writes results/bench/sim_speed.csv.
//! Run: `cargo bench --bench sim_speed` (or `make bench`).
use clutterbench::objects::{library_dir, load_set};
use clutterbench::sim::camera::{self, CameraConfig};
use clutterbench::sim::execute::{self, ExecConfig};
use clutterbench::sim::ik::ArmIk;
use clutterbench::sim::scenario::Scenario;
use clutterbench::sim::scene::{Scene, SettleConfig};
use nalgebra::{Isometry3, Translation3, Vector3};
use std::io::Write;
use std::time::Instant;

fn main() -> anyhow::Result<()> {
    let out_dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("results/bench");
    std::fs::create_dir_all(&out_dir)?;
    let mut csv = String::from("scenario,objects,seed,build_s,settle_s,settle_steps,settle_sim_s,raw_steps_per_s,render_ms_640x480,exec_steps,exec_s,exec_over_raw\n");
    println!("{:<13} {:>4} {:>8} {:>9} {:>8} {:>12} {:>10} {:>10}", "scenario", "objs", "build_s", "settle_s", "steps", "raw step/s", "render ms", "exec/raw");
    for scenario in Scenario::ALL {
        let kinds = load_set(&library_dir().join(scenario.object_set()))?;
        for seed in 0..3u64 {
            let scene = Scene::build(scenario, seed, kinds.clone(), &SettleConfig::default())?;
            // Reference: raw mj_step on the settled scene.
            let mut data = scene.settled_data();
            let n_raw = 2000;
            let t = Instant::now();
            for _ in 0..n_raw {
                data.step();
            }
            let raw_rate = n_raw as f64 / t.elapsed().as_secs_f64();
            let mut data = scene.settled_data();
            let t = Instant::now();
            let _ = camera::render(&mut data, &scene.layout, &CameraConfig::default(), &mut clutterbench::rng::stream(0))?;
            let render_ms = t.elapsed().as_secs_f64() * 1e3;
            // A top-down grasp on the first object (targets first) and yaw that IK reaches: the
            // execution cost is measured, not its success. None reachable is an error, not a NaN row.
            let cfg = ExecConfig::default();
            let mut ik = ArmIk::new()?;
            let others = (0..scene.instances.len()).filter(|i| !scene.target_instances.contains(i));
            let plan = scene.target_instances.iter().copied().chain(others).find_map(|i| {
                let p = scene.rest_poses[i].translation.vector;
                (0..4).find_map(|k| {
                    let yaw = k as f64 * std::f64::consts::FRAC_PI_4;
                    let x = Vector3::new(yaw.cos(), yaw.sin(), 0.0);
                    let g = Isometry3::from_parts(Translation3::from(p), clutterbench::math::rotation_from_z_x(-Vector3::z(), x));
                    execute::plan(&mut ik, &g, &cfg)
                })
            });
            let Some(plan) = plan else {
                anyhow::bail!("{} seed {seed}: no top-down grasp on any object is within IK's reach; no execution to time", scenario.name());
            };
            let rest: Vec<f64> = scene.rest_poses.iter().map(|p| p.translation.vector.z).collect();
            let mut data = scene.settled_data();
            let t = Instant::now();
            let e = execute::execute(&mut data, &scene.layout, &plan, 0.08, &rest, &scene.target_instances, &cfg);
            let (exec_steps, exec_s) = (e.steps, t.elapsed().as_secs_f64());
            let ratio = exec_s / (exec_steps as f64 / raw_rate);
            let s = &scene.stats;
            println!("{:<13} {:>4} {:>8.3} {:>9.3} {:>8} {:>12.0} {:>10.1} {:>10.2}", scenario.name(), scene.instances.len(), s.build_s, s.settle_s, s.steps, raw_rate, render_ms, ratio);
            csv += &format!(
                "{},{},{},{:.4},{:.4},{},{:.3},{:.0},{:.2},{},{:.4},{:.3}\n",
                scenario.name(),
                scene.instances.len(),
                seed,
                s.build_s,
                s.settle_s,
                s.steps,
                s.sim_time,
                raw_rate,
                render_ms,
                exec_steps,
                exec_s,
                ratio
            );
        }
    }
    let path = out_dir.join("sim_speed.csv");
    std::fs::File::create(&path)?.write_all(csv.as_bytes())?;
    println!("wrote {}", path.display());
    Ok(())
}
