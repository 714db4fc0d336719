//! Finished runs: `table`, `report`, `compare`, `replay`.
use crate::harness::results::replay;
use crate::harness::results::report_page::ReportOptions;
use crate::harness::studies::slip;
use anyhow::{bail, Context, Result};
use clap::Args;
use std::path::PathBuf;

/// `table`.
#[derive(Args, Debug)]
pub struct TableArgs {
    /// Folder searched (recursively) for summary.csv files.
    #[arg(long)]
    runs: PathBuf,
    /// Output folder for NAME.csv, NAME.md, NAME.tex.
    #[arg(long)]
    out: PathBuf,
    /// File stem of the tables.
    #[arg(long, default_value = crate::harness::results::tables::DEFAULT_STEM)]
    name: String,
    /// Row order of planners (comma separated); others follow.
    #[arg(long, value_delimiter = ',')]
    order: Vec<String>,
    /// Put runs of one label whose run.json record different weights (sha256) in one
    /// table anyway; the table's notes say so. Refused without it.
    #[arg(long)]
    allow_mixed_weights: bool,
}

pub(super) fn table(a: TableArgs) -> Result<()> {
    use crate::harness::results::tables::{write_finished_tables, TableNames, TableOptions};
    for p in write_finished_tables(&a.runs, &a.out, &TableNames::stem(&a.name), &TableOptions { order: a.order, allow_mixed_weights: a.allow_mixed_weights })? {
        println!("wrote {}", p.display());
    }
    Ok(())
}

/// `report`.
#[derive(Args, Debug)]
pub struct ReportArgs {
    /// Folder searched (recursively) for run folders holding summary.csv.
    #[arg(long)]
    runs: PathBuf,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// Trials shown per cell (failures first).
    #[arg(long, default_value_t = ReportOptions::default().per_cell)]
    per_cell: usize,
    /// Width of the trial pictures in pixels (the height keeps the camera's aspect).
    #[arg(long, default_value_t = ReportOptions::default().image_width as u32, value_parser = clap::value_parser!(u32).range(16..=4096))]
    image_width: u32,
    /// Row order of planners (comma separated); others follow.
    #[arg(long, value_delimiter = ',')]
    order: Vec<String>,
    /// Worker threads building and rendering the scenes.
    #[arg(long, default_value_t = ReportOptions::default().jobs)]
    jobs: usize,
    /// Heading of the page.
    #[arg(long, default_value_t = ReportOptions::default().title)]
    title: String,
    /// Show runs of one label whose run.json record different weights (sha256) in one
    /// table anyway; the table's notes say so. Refused without it.
    #[arg(long)]
    allow_mixed_weights: bool,
}

pub(super) fn report(a: ReportArgs) -> Result<()> {
    let options = ReportOptions { per_cell: a.per_cell, image_width: a.image_width as usize, order: a.order, jobs: a.jobs, title: a.title, allow_mixed_weights: a.allow_mixed_weights };
    let s = crate::harness::results::report_page::write_finished_report(&a.runs, &a.out, &options)?;
    for n in &s.notes {
        eprintln!("not shown: {n}");
    }
    println!("{} cells, {} trial pictures from {} scenes; open {}", s.cells, s.pictures, s.scenes, s.index.display());
    Ok(())
}

/// `compare`.
#[derive(Args, Debug)]
pub struct CompareArgs {
    /// First run folder (holding trials.csv), or a folder of scenario run folders.
    a: PathBuf,
    /// Second run folder, or folder of scenario run folders.
    b: PathBuf,
}

pub(super) fn compare(args: CompareArgs) -> Result<()> {
    let (a, b) = (&args.a, &args.b);
    let all = crate::harness::results::compare::compare_planner_dirs(a, b).with_context(|| format!("comparing {} with {}", a.display(), b.display()))?;
    let p = |p: f64| if p >= 1e-4 { format!("{p:.4}") } else { format!("{p:.2e}") };
    for (c, holm) in &all {
        println!(
            "{}: {} vs {} on {} paired trials: {} vs {} successes; only {} {}, only {} {}, both {}, neither {}; exact McNemar p = {}, Holm-adjusted over {} scenario{} = {}",
            c.scenario,
            c.planner_a,
            c.planner_b,
            c.paired,
            c.both + c.only_a,
            c.both + c.only_b,
            c.planner_a,
            c.only_a,
            c.planner_b,
            c.only_b,
            c.both,
            c.neither,
            p(c.p_value),
            all.len(),
            if all.len() == 1 { "" } else { "s" },
            p(*holm)
        );
    }
    Ok(())
}

/// `slip-study`.
#[derive(Args, Debug)]
pub struct SlipStudyArgs {
    /// Run folders (each holding run.json and trials.csv).
    #[arg(required = true)]
    runs: Vec<PathBuf>,
    /// Only trials with these recorded outcomes, comma-separated (e.g. slipped,success)
    /// [default: every trial that executed a grasp].
    #[arg(long, default_value = "")]
    outcomes: String,
    /// At most this many selected trials per run folder, in trial order.
    #[arg(long)]
    max_per_run: Option<usize>,
    /// Worker threads.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// Also execute each grasp moved these distances along its approach, mm, comma-separated
    /// (positive: deeper into the hand; e.g. 10,20): does a slipped grasp hold deeper?
    #[arg(long, default_value = "")]
    deeper: String,
    /// Also execute each grasp moved along the pads' width until the target's settled centre
    /// of mass lies in the plane the fingers close in: does an off-centre grasp hold centred?
    #[arg(long)]
    centred: bool,
}

pub(super) fn slip_study(a: SlipStudyArgs) -> Result<()> {
    let outcomes = slip::parse_outcomes(&a.outcomes)?;
    let mut moves: Vec<slip::Move> = slip::parse_depths(&a.deeper)?.into_iter().map(slip::Move::Deeper).collect();
    if a.centred {
        moves.push(slip::Move::Centred);
    }
    let rows = slip::run(&slip::SlipRequest { runs: a.runs, outcomes, max_per_run: a.max_per_run, jobs: a.jobs, out: a.out.clone(), moves })?;
    println!("{} executions measured; wrote {} and {}", rows.len(), a.out.join("grip.csv").display(), a.out.join("summary.md").display());
    Ok(())
}

/// `replay`.
#[derive(Args, Debug)]
pub struct ReplayArgs {
    /// Run folder (holding run.json and trials.csv).
    run: PathBuf,
    /// Trial index.
    #[arg(long)]
    trial: u64,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    /// A frame every N simulation steps (20 steps of 2 ms: 25 frames per simulated second).
    #[arg(long, default_value_t = replay::DEFAULT_EVERY, value_parser = clap::value_parser!(u64).range(1..=100000))]
    every: u64,
    /// Frame width in pixels [default: the run's camera width]; the height keeps the aspect.
    #[arg(long, value_parser = clap::value_parser!(u32).range(16..=4096))]
    width: Option<u32>,
}

pub(super) fn replay(a: ReplayArgs) -> Result<()> {
    let r = replay::replay(&replay::ReplayRequest { run_dir: a.run.clone(), trial: a.trial, out: a.out.clone(), every: a.every as usize, width: a.width.map(|w| w as usize) })?;
    let videos = if r.videos.is_empty() { String::new() } else { format!(", {}", r.videos.join(", ")) };
    println!(
        "{} on {} trial {}: recorded {}, replayed {}; {} frames per view{videos}; wrote {}",
        r.planner,
        r.scenario,
        r.trial,
        r.recorded.outcome,
        r.replayed.outcome,
        r.frames,
        a.out.join("replay.json").display()
    );
    if !r.reproduced {
        bail!("the replay of trial {} of {} differs from its record (see {}): was the run made by other code?", a.trial, a.run.display(), a.out.join("replay.json").display());
    }
    Ok(())
}
