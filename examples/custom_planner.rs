//! A planner of your own, in Rust, run by the full `clutterbench` command line: register it,
//! then hand over to `clutterbench::cli::main`. Every command takes it by name, suites too:
//!
//!     cargo run --release --example custom_planner -- run --planner topmost --scenario block-normal --trials 2 --out out/topmost
//!     cargo run --release --example custom_planner -- suite my-suite.toml --out out/my-suite   # spec = "topmost"
//!
//! The heuristic: grasp the highest target first (it is the least likely to be buried), top
//! down over its cloud's centre, the TCP 2 cm below its top, fingers open fully, closing along
//! world y and then along world x.
use anyhow::Result;
use clutterbench::grasp::grasp_rotation;
use clutterbench::math::Pose;
use clutterbench::planner::{register, Candidate, PlanInput, Planner, PlannerEntry, PlannerSpec};
use nalgebra::{Translation3, Vector3};
use rand_chacha::ChaCha8Rng;

struct Topmost;

impl Planner for Topmost {
    fn name(&self) -> &str {
        "topmost"
    }

    fn plan(&self, input: PlanInput<'_>, _rng: &mut ChaCha8Rng) -> Result<Vec<Candidate>> {
        let obs = input.obs;
        let mut out = Vec::new();
        for &instance in &obs.target_instances {
            let Some(cloud) = obs.cloud(instance).filter(|c| !c.points.is_empty()) else { continue };
            let n = cloud.points.len() as f64;
            let centre = cloud.points.iter().fold(Vector3::zeros(), |s, p| s + p.coords) / n;
            let top = cloud.points.iter().map(|p| p.z).fold(f64::MIN, f64::max);
            let tcp = Translation3::new(centre.x, centre.y, (top - 0.02).max(obs.table_height + 0.015));
            for roll in [0.0, std::f64::consts::FRAC_PI_2] {
                let pose = Pose::from_parts(tcp, grasp_rotation(&Vector3::new(0.0, 0.0, -1.0), roll));
                out.push(Candidate { pose, width: 0.08, score: top, instance, sampler: "topmost", collides: None });
            }
        }
        // Highest first; the harness executes the first candidate the arm can reach.
        out.sort_by(|a, b| b.score.total_cmp(&a.score));
        Ok(out)
    }
}

fn build(spec: &PlannerSpec) -> Result<Box<dyn Planner>> {
    spec.only(&[])?;
    Ok(Box::new(Topmost))
}

fn main() -> Result<()> {
    register(PlannerEntry { name: "topmost", about: "example: the highest target first, top down over its centre", build })?;
    clutterbench::cli::main();
    Ok(())
}
