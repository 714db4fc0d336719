//! What a suite saves by settling each scene once ([`SceneCache`]): per scenario, the time to
//! build and settle a scene against the time to restore it for the next planner, measured in
//! the same run on the same scenes (trial seeds of base seed 2, never the published seed 1),
//! with the restored state checked equal to the settled one. Writes
//! results/bench/scene_cache_speed.csv. Run: `cargo bench --bench scene_cache_speed -- [SCENES]`.
use clutterbench::harness::running::scene_cache::SceneCache;
use clutterbench::harness::running::split::{Split, TrialSeeds};
use clutterbench::objects::{library_dir, load_set};
use clutterbench::sim::scenario::Scenario;
use clutterbench::sim::scene::SettleConfig;
use std::time::Instant;

fn main() -> anyhow::Result<()> {
    let scenes: u64 = std::env::args().nth(1).map(|a| a.parse()).transpose()?.unwrap_or(4);
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("results/bench/scene_cache_speed.csv");
    let mut csv = String::from("scenario,scenes,settle_ms,restore_ms,settle_over_restore\n");
    let settle = SettleConfig::default();
    for scenario in Scenario::ALL {
        let kinds = load_set(&library_dir().join(scenario.object_set()))?;
        let cache = SceneCache::default();
        let (mut settle_s, mut restore_s) = (0.0, 0.0);
        for i in 0..scenes {
            let seed = TrialSeeds { split: Split::Dev, seed: 2 }.trial(scenario, i);
            let t = Instant::now();
            let first = cache.scene(scenario, seed, &kinds, &settle)?;
            settle_s += t.elapsed().as_secs_f64();
            let t = Instant::now();
            let again = cache.scene(scenario, seed, &kinds, &settle)?;
            restore_s += t.elapsed().as_secs_f64();
            assert_eq!(
                (&first.settled_qpos, &first.settled_ctrl, &first.rest_poses, &first.target_instances),
                (&again.settled_qpos, &again.settled_ctrl, &again.rest_poses, &again.target_instances),
                "{scenario} seed {seed}: the restored scene differs"
            );
        }
        let n = scenes as f64;
        let row = format!("{},{scenes},{:.1},{:.1},{:.1}", scenario.name(), settle_s / n * 1e3, restore_s / n * 1e3, settle_s / restore_s);
        println!("{row}");
        csv += &(row + "\n");
    }
    std::fs::write(&out, csv)?;
    println!("wrote {}", out.display());
    Ok(())
}
