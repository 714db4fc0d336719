//! The `clutterbench` command: parse, run, print the error chain and set the exit code.
use clap::Parser;

fn main() {
    clutterbench::alloc::keep_freed_memory();
    let cli = clutterbench_cli::Cli::parse();
    if let Err(err) = clutterbench_cli::run(cli) {
        eprintln!("error: {err}");
        for cause in err.chain().skip(1) {
            eprintln!("  caused by: {cause}");
        }
        std::process::exit(1);
    }
}

#[path = "cli.rs"]
mod clutterbench_cli;
