//! Command-line interface: clap derive types and dispatch. No logic lives here.
use clap::{Parser, Subcommand};

/// Benchmark harness for target-driven 6-DoF grasping in dense clutter (MuJoCo).
#[derive(Parser, Debug)]
#[command(name = "clutterbench", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// List the six scenarios with their object counts.
    Scenarios,
    /// Generate the object library (URDF + OBJ files) from the built-in catalogue.
    GenObjects {
        /// Output folder.
        #[arg(long, default_value = "objects")]
        out: std::path::PathBuf,
    },
}

pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Scenarios => {
            println!("(scenarios not yet built)");
            Ok(())
        }
        Command::GenObjects { out } => {
            let kinds = clutterbench::objects::generate::write_library(&out)?;
            println!("wrote {} object kinds under {}", kinds.len(), out.display());
            Ok(())
        }
    }
}
