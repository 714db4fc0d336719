//! The external-planner protocol's cost per trial: a 640x480 block-normal observation sent
//! to a Python planner that replies at once with no candidates (scripts/python-env.sh's
//! venv), against the in-process random planner on the same observation, in the same run.
//! Also the message size and the time to build it. Writes results/bench/protocol_overhead.txt.
//! Run: `cargo bench --bench protocol_overhead [-- TRIALS]`.
use clutterbench::objects::{library_dir, load_set};
use clutterbench::planner::{self, protocol, PlanConfig, PlanInput, PlanTimes, TrialInfo};
use clutterbench::sim::camera::CameraConfig;
use clutterbench::sim::rehearsal::Rehearsal;
use clutterbench::sim::scenario::Scenario;
use clutterbench::sim::scene::{Scene, SettleConfig};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() -> anyhow::Result<()> {
    let trials: usize = std::env::args().skip(1).find_map(|a| a.parse().ok()).unwrap_or(30);
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let py = std::process::Command::new(root.join("scripts/python-env.sh")).current_dir(root).output()?;
    anyhow::ensure!(py.status.success(), "scripts/python-env.sh failed: {}", String::from_utf8_lossy(&py.stderr));
    let python = String::from_utf8(py.stdout)?.lines().last().unwrap_or("python3").trim().to_string();

    let scenario = Scenario::BlockNormal;
    let kinds = load_set(&library_dir().join(scenario.object_set()))?;
    let scene = Scene::build(scenario, 2, kinds, &SettleConfig::default())?;
    let mut rehearsal = Rehearsal::new(&scene, Default::default())?;
    let camera = CameraConfig::default();
    let (_, obs) = scene.observe(rehearsal.data_mut(), &camera)?;
    let info = TrialInfo { scenario: scenario.name(), index: 0, seed: 2 };

    let t = Instant::now();
    let bytes = protocol::plan_message(&obs, &info, 100);
    let build_ms = t.elapsed().as_secs_f64() * 1e3;

    let script = std::env::temp_dir().join(format!("clutterbench-echo-{}.py", std::process::id()));
    std::fs::write(&script, "import clutterbench_client as c\nc.serve(lambda obs: [], name='echo')\n")?;
    let external = planner::by_name(&format!("external:cmd=\"{python} {}\"", script.display()))?;
    let random = planner::by_name("random")?;
    let time = |p: &dyn planner::Planner| -> anyhow::Result<Vec<f64>> {
        (0..trials)
            .map(|k| {
                let mut times = PlanTimes::default();
                let t = Instant::now();
                p.plan(
                    PlanInput { obs: &obs, config: PlanConfig::default(), privileged: None, times: &mut times, trial: TrialInfo { index: k as u64, ..info }, memo: None },
                    &mut clutterbench::rng::stream(k as u64),
                )?;
                Ok(t.elapsed().as_secs_f64() * 1e3)
            })
            .collect()
    };
    time(external.as_ref())?; // warm-up: the first reply starts the process's imports
    let ext = median(time(external.as_ref())?);
    let rnd = median(time(random.as_ref())?);
    let text = format!(
        "# protocol_overhead: {}x{} block-normal observation (seed 2), {} instances seen, {trials} trials, median\n\
         message: {:.2} MB, built in {build_ms:.2} ms\n\
         external planner replying at once (Python + numpy): {ext:.2} ms a trial\n\
         in-process random planner on the same observation: {rnd:.2} ms a trial\n\
         protocol overhead: {:.2} ms a trial ({:.2}x the random planner's whole plan)\n",
        obs.intrinsics.width,
        obs.intrinsics.height,
        obs.clouds.len(),
        bytes.len() as f64 / 1e6,
        ext,
        ext / rnd
    );
    print!("{text}");
    std::fs::write(root.join("results/bench/protocol_overhead.txt"), text)?;
    Ok(())
}
