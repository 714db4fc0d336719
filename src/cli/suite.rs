//! Suites: `suite` (every planner on every scenario of a suite file) and `merge` (its shards
//! joined).
use super::args::ObjectArgs;
use crate::harness::suites::suite_run;
use crate::shard::Shard;
use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

/// `suite`.
#[derive(Args, Debug)]
pub struct SuiteArgs {
    /// The suite file (TOML; see benchmarks/suites/).
    file: PathBuf,
    /// Suite folder (rerunning resumes).
    #[arg(long)]
    out: PathBuf,
    /// Worker threads (trials of one pair in parallel). Never changes an outcome.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    /// Run only the K-th of N disjoint slices of every pair's trials (K from 1: trial i
    /// goes to shard i mod N + 1); join the shard folders with `merge`. No tables.
    #[arg(long, value_name = "K/N")]
    shard: Option<String>,
    /// Resume past a changed suite file or run.json (recorded in run.json).
    #[arg(long)]
    force_resume: bool,
    #[command(flatten)]
    objects: ObjectArgs,
}

pub(super) fn suite(a: SuiteArgs) -> Result<()> {
    let suite = crate::harness::suites::suite::Suite::load(&a.file)?;
    let shard = a.shard.as_deref().map(Shard::parse_one_based).transpose()?.unwrap_or(Shard::ALL);
    let rows = suite_run::run(&suite_run::SuiteRequest { suite: &suite, out: a.out.clone(), jobs: a.jobs, shard, force_resume: a.force_resume, objects: a.objects.source() })?;
    print_summaries(&rows);
    if shard.count > 1 {
        println!("shard {} of {} in {}; join the shards with `clutterbench merge`", shard.one_based(), a.file.display(), a.out.display());
    } else {
        println!("tables: {}", ["table.md", "table.tex", "summary.csv"].map(|f| a.out.join(f).display().to_string()).join(", "));
    }
    Ok(())
}

/// `merge`.
#[derive(Args, Debug)]
pub struct MergeArgs {
    /// The shard folders (`suite --shard K/N --out DIR`), every K once.
    #[arg(required = true)]
    shards: Vec<PathBuf>,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
}

pub(super) fn merge(a: MergeArgs) -> Result<()> {
    let rows = crate::harness::suites::merge::merge(&a.shards, &a.out)?;
    print_summaries(&rows);
    println!("merged {} shards into {}; tables: {}", a.shards.len(), a.out.display(), a.out.join("table.md").display());
    Ok(())
}

/// One line per (planner, scenario) summary.
fn print_summaries(rows: &[crate::report::SummaryRow]) {
    for s in rows {
        println!("{} on {}: {}/{} successes = {:.1}% (95% Wilson CI {:.1}-{:.1})", s.planner, s.scenario, s.successes, s.trials, s.success_pct, s.ci95_low, s.ci95_high);
    }
}
