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
    /// Write a random G2N2, graph batches and our outputs for benchmarks/torch_parity.py.
    NnParityDump {
        /// Output folder.
        #[arg(long)]
        out: std::path::PathBuf,
        /// Seed of the weights and graphs.
        #[arg(long, default_value_t = 0)]
        seed: u64,
    },
}

pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Scenarios => {
            println!("(scenarios not yet built)");
            Ok(())
        }
        Command::NnParityDump { out, seed } => clutterbench::nn::parity::dump(&out, seed),
    }
}
