//! Command-line interface: clap derive types and dispatch. No logic lives here beyond
//! turning arguments into library calls.
use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use clutterbench::sim::camera::{CameraConfig, DepthNoise};
use clutterbench::sim::scenario::Scenario;
use clutterbench::sim::scene::{Scene, SettleConfig};
use std::path::PathBuf;

/// Benchmark harness for target-driven 6-DoF grasping in dense clutter (MuJoCo).
#[derive(Parser, Debug)]
#[command(name = "clutterbench", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// Where objects come from.
#[derive(Args, Debug, Clone)]
pub struct ObjectArgs {
    /// Object library root holding blocks/ and novel/ folders of URDF files.
    #[arg(long, value_name = "DIR")]
    pub objects: Option<PathBuf>,
}

impl ObjectArgs {
    fn root(&self) -> PathBuf {
        self.objects.clone().unwrap_or_else(clutterbench::objects::library_dir)
    }

    fn load(&self, scenario: Scenario) -> Result<Vec<clutterbench::objects::ObjectKind>> {
        let dir = self.root().join(scenario.object_set());
        Ok(clutterbench::objects::load_set(&dir).with_context(|| format!("loading the '{}' object set (--objects)", scenario.object_set()))?)
    }
}

/// Camera flags.
#[derive(Args, Debug, Clone)]
pub struct CameraArgs {
    /// Image width in pixels.
    #[arg(long, default_value_t = 640, value_parser = clap::value_parser!(u32).range(16..=4096))]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 480, value_parser = clap::value_parser!(u32).range(16..=4096))]
    pub height: u32,
    /// Add depth noise (Gaussian growing with z^2, plus dropout at depth edges).
    #[arg(long)]
    pub noise: bool,
}

impl CameraArgs {
    fn config(&self) -> CameraConfig {
        CameraConfig {
            width: self.width as usize,
            height: self.height as usize,
            noise: self.noise.then(DepthNoise::default),
            ..CameraConfig::default()
        }
    }
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// List the six scenarios with their object counts.
    Scenarios(ObjectArgs),
    /// Build, settle and render one scene; write scene.xml, rgb.png, depth.png, mask.png, scene.json.
    Scene {
        /// Scenario name (see `clutterbench scenarios`).
        #[arg(long)]
        scenario: Scenario,
        /// Scene seed.
        #[arg(long)]
        seed: u64,
        /// Output folder (created if missing).
        #[arg(long)]
        out: PathBuf,
        #[command(flatten)]
        objects: ObjectArgs,
        #[command(flatten)]
        camera: CameraArgs,
    },
}

pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Scenarios(objects) => {
            println!("{:<14} {:<7} {:>7} {:>8}", "scenario", "set", "copies", "objects");
            for s in Scenario::ALL {
                let n = objects.load(s)?.len();
                println!("{:<14} {:<7} {:>7} {:>8}", s.name(), s.object_set(), s.copies(), n * s.copies());
            }
            Ok(())
        }
        Command::Scene { scenario, seed, out, objects, camera } => {
            let kinds = objects.load(scenario)?;
            let scene = Scene::build(scenario, seed, kinds, &SettleConfig::default())?;
            let rec = clutterbench::sim::export::write_scene_dir(&scene, &camera.config(), &out)?;
            eprintln!(
                "{}: {} objects, target '{}' ({} instances), settled in {:.2} s simulated ({} re-drops), build {:.3} s + settle {:.3} s wall; wrote {}",
                scenario,
                rec.objects.len(),
                rec.target_kind,
                rec.target_instances.len(),
                scene.stats.sim_time,
                scene.stats.redrops,
                scene.stats.build_s,
                scene.stats.settle_s,
                out.display()
            );
            Ok(())
        }
    }
}
