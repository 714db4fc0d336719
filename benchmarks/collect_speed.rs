//! Collection speed: labelled grasps per second over the training density mix, with the
//! shortcuts (MuJoCo sleeping, stop once no target is between the pads) against full arm
//! execution, measured in the same run on the same arrangements, and where the worker time
//! goes (collection phases and MuJoCo's own stage timers), and per execution phase what MuJoCo
//! simulated (steps, microseconds a step, awake trees and dofs, islands, constraints,
//! contacts). Writes results/bench/collect_speed.csv and collect_profile.csv. Run: `cargo bench --bench collect_speed [-- ARRANGEMENTS JOBS]`.
use clutterbench::dataset::arrangement::World;
use clutterbench::dataset::collect::{self, CollectRequest};
use clutterbench::dataset::CollectConfig;
use clutterbench::objects::{library_dir, load_set};
use clutterbench::shard::Shard;
use clutterbench::sim::scenario::Scenario;
use clutterbench::sim::step_profile;

fn main() -> anyhow::Result<()> {
    let args: Vec<usize> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    let arrangements = args.first().copied().unwrap_or(8);
    let jobs = args.get(1).copied().unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let blocks = load_set(&library_dir().join(Scenario::BlockNormal.object_set()))?;
    let world = World { camera: Default::default(), settle: Default::default(), exec: Default::default() };
    let tmp = std::env::temp_dir().join(format!("cb_collect_speed_{}", std::process::id()));
    let mut csv = String::from("variant,arrangements,jobs,grasps,positives,wall_s,grasps_per_s,phase,worker_s,share\n");
    let mut profile_csv = String::new();
    let mut rates = Vec::new();
    for (variant, shortcut, sleep) in [("shortcuts", true, true), ("sleep_only", false, true), ("full", false, false)] {
        let config = CollectConfig { arrangements, shortcut, sleep, ..Default::default() };
        let out = tmp.join(variant);
        let _ = std::fs::remove_dir_all(&out);
        step_profile::enable();
        let s = collect::run(&CollectRequest { config, shard: Shard::ALL, out, jobs, blocks: &blocks, world: world.clone(), on_collected: None, completion: None })?;
        let profile = step_profile::take();
        for (k, line) in profile.csv().lines().enumerate() {
            if k == 0 && profile_csv.is_empty() {
                profile_csv.push_str(&format!("variant,executions,{line}\n"));
            } else if k > 0 {
                profile_csv.push_str(&format!("{variant},{},{line}\n", profile.executions));
            }
        }
        let rate = s.new_candidates as f64 / s.seconds;
        rates.push((variant, rate));
        println!("{variant}: {} grasps in {:.1} s = {rate:.2} grasps/s on {jobs} workers, {} positive", s.new_candidates, s.seconds, s.positives);
        for line in s.times.csv().lines().skip(1) {
            csv.push_str(&format!("{variant},{arrangements},{jobs},{},{},{:.1},{rate:.3},{line}\n", s.new_candidates, s.positives, s.seconds));
        }
    }
    let full = rates.iter().find(|r| r.0 == "full").map_or(f64::NAN, |r| r.1);
    for (v, r) in &rates {
        println!("{v}: {:.2}x the full execution's rate", r / full);
    }
    let _ = std::fs::remove_dir_all(&tmp);
    let path = root.join("results/bench/collect_speed.csv");
    std::fs::write(&path, csv)?;
    println!("wrote {}", path.display());
    let path = root.join("results/bench/collect_profile.csv");
    std::fs::write(&path, profile_csv)?;
    println!("wrote {}", path.display());
    Ok(())
}
