//! Per-attempt cost of grasp execution with one reused MjData (`Rehearsal`, restored by
//! `mj_resetData`) against a freshly allocated MjData per attempt, measured in the same run on
//! the same plans; plus the cost of the restore and of the allocation alone. Writes
//! results/bench/rehearsal_speed.csv. Run: `cargo bench --bench rehearsal_speed`.
use clutterbench::objects::{library_dir, load_set};
use clutterbench::planner::sampling::{sample_all, SamplerKind, Sources};
use clutterbench::sim::camera::{self, CameraConfig};
use clutterbench::sim::execute::{self, ExecConfig};
use clutterbench::sim::rehearsal::Rehearsal;
use clutterbench::sim::scenario::Scenario;
use clutterbench::sim::scene::{Scene, SettleConfig};
use clutterbench::workspace::TABLE_HEIGHT;
use std::time::Instant;

fn main() -> anyhow::Result<()> {
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("results/bench/rehearsal_speed.csv");
    let mut csv = String::from("scenario,seed,attempts,steps_per_attempt,reused_ms,fresh_ms,fresh_over_reused,restore_us,allocate_us\n");
    for scenario in [Scenario::BlockNormal, Scenario::BlockDense, Scenario::NovelDense] {
        let kinds = load_set(&library_dir().join(scenario.object_set()))?;
        let seed = 1;
        let scene = Scene::build(scenario, seed, kinds, &SettleConfig::default())?;
        let exec = ExecConfig::default();
        let mut rehearsal = Rehearsal::new(&scene, exec)?;
        let frame = camera::render(rehearsal.data_mut(), &scene.layout, &CameraConfig::default(), &mut clutterbench::rng::stream(0))?;
        let obs = camera::observation(&frame, &scene.target_instances, TABLE_HEIGHT);
        let plans: Vec<_> = sample_all(&[SamplerKind::Uniform], &obs, Sources::NONE, 20, 7)?.into_iter().filter_map(|(_, _, g)| rehearsal.plan(&g.pose).map(|p| (p, g.width))).take(12).collect();
        let rest: Vec<f64> = scene.rest_poses.iter().map(|p| p.translation.vector.z).collect();
        let (mut reused, mut fresh, mut steps) = (0.0, 0.0, 0usize);
        for (plan, width) in &plans {
            let t = Instant::now();
            let a = rehearsal.execute(plan, *width);
            reused += t.elapsed().as_secs_f64();
            let t = Instant::now();
            let mut data = scene.settled_data();
            let b = execute::execute(&mut data, &scene.layout, plan, *width, &rest, &scene.target_instances, &exec);
            fresh += t.elapsed().as_secs_f64();
            assert_eq!(a.outcome, b.outcome, "reuse changed an outcome");
            steps += a.steps;
        }
        let n = plans.len().max(1) as f64;
        let reps = 50;
        let t = Instant::now();
        for _ in 0..reps {
            rehearsal.restore();
        }
        let restore_us = t.elapsed().as_secs_f64() * 1e6 / reps as f64;
        let t = Instant::now();
        for _ in 0..reps {
            drop(scene.settled_data());
        }
        let allocate_us = t.elapsed().as_secs_f64() * 1e6 / reps as f64;
        let line =
            format!("{},{seed},{},{:.0},{:.2},{:.2},{:.3},{:.0},{:.0}", scenario.name(), plans.len(), steps as f64 / n, reused * 1e3 / n, fresh * 1e3 / n, fresh / reused, restore_us, allocate_us);
        println!("{line}");
        csv.push_str(&line);
        csv.push('\n');
    }
    std::fs::write(&out, csv)?;
    println!("wrote {}", out.display());
    Ok(())
}
