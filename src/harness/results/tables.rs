//! Gathers the summary.csv of many run folders into one result table, and writes every table
//! of a set of runs ([`write_tables`]: the `table` command's, a suite's and a merge's). Every
//! table checks its runs' provenance first ([`super::origins`]): one label, one weights.
use super::cells;
use super::find_summaries;
use super::origins::{self, RunOrigin};
use crate::report::table::{ResultTable, SummaryRow};
use crate::sim::scenario::Scenario;
use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};

/// Reads summary rows from files.
pub fn read_summaries(paths: &[PathBuf]) -> Result<Vec<SummaryRow>> {
    let mut rows = Vec::new();
    for p in paths {
        let mut rdr = csv::Reader::from_path(p).with_context(|| format!("opening {}", p.display()))?;
        for (k, r) in rdr.deserialize::<SummaryRow>().enumerate() {
            rows.push(r.with_context(|| format!("{}: line {} is not a summary row", p.display(), k + 2))?);
        }
    }
    Ok(rows)
}

/// A table with scenarios in the paper's order and planners in `planner_order` (names not
/// listed follow in first-appearance order).
pub fn table(rows: Vec<SummaryRow>, planner_order: &[String]) -> Result<ResultTable> {
    if rows.is_empty() {
        bail!("no summary.csv rows found (--runs)");
    }
    let mut planners: Vec<String> = planner_order.iter().filter(|p| rows.iter().any(|r| &r.planner == *p)).cloned().collect();
    for r in &rows {
        if !planners.contains(&r.planner) {
            planners.push(r.planner.clone());
        }
    }
    let mut scenarios: Vec<String> = Scenario::EVERY.iter().map(|s| s.name().to_string()).filter(|s| rows.iter().any(|r| &r.scenario == s)).collect();
    for r in &rows {
        if !scenarios.contains(&r.scenario) {
            scenarios.push(r.scenario.clone());
        }
    }
    Ok(ResultTable::with_order(planners, scenarios, rows)?)
}

/// How a table of runs is made.
#[derive(Clone, Debug, Default)]
pub struct TableOptions {
    /// Planner row order; planners not listed follow.
    pub order: Vec<String>,
    /// Accept runs of one label whose run.json record different weights (noted in the
    /// captions) instead of refusing them.
    pub allow_mixed_weights: bool,
}

/// [`table`] of the summary files `files`, its caption stating the assumptions of their runs
/// (the run.json beside each: masks, depth noise, camera, trials, split), with the runs'
/// provenance in file order. Refuses runs of one label with different weights unless
/// `options` allow it (then the captions note it).
pub fn table_of_runs(files: &[PathBuf], options: &TableOptions) -> Result<(ResultTable, Vec<RunOrigin>)> {
    let (mut rows, mut origins) = (Vec::new(), Vec::new());
    for f in files {
        let dir = f.parent().unwrap_or(Path::new("."));
        for r in read_summaries(std::slice::from_ref(f))? {
            origins.push(RunOrigin::read(dir, &r.planner, &r.scenario)?);
            rows.push(r);
        }
    }
    let notes = origins::check_weights(&origins, options.allow_mixed_weights)?;
    let trials: Vec<u64> = rows.iter().map(|r| r.trials).collect();
    let dirs: Vec<PathBuf> = files.iter().filter_map(|f| f.parent().map(Path::to_path_buf)).collect();
    let protocol = super::assumptions::describe(&dirs, &trials)?;
    let table = notes.into_iter().fold(table(rows, &options.order)?.with_protocol(protocol), ResultTable::with_note);
    Ok((table, origins))
}

/// The file stem of `table`'s tables by default (results.csv, results.md, results.tex).
pub const DEFAULT_STEM: &str = "results";

/// File names of the tables [`write_tables`] writes into one folder.
pub struct TableNames {
    /// Stem of the success tables (STEM.md, STEM.tex) and of the details (STEM-cells.csv,
    /// STEM-details.md).
    pub stem: String,
    /// File name of the success table as CSV: STEM.csv for `table`, summary.csv in a suite
    /// folder.
    pub csv: String,
}

impl TableNames {
    /// STEM.csv, STEM.md, STEM.tex, STEM-cells.csv, STEM-details.md.
    pub fn stem(stem: &str) -> TableNames {
        TableNames { stem: stem.to_string(), csv: format!("{stem}.csv") }
    }
}

/// `clutterbench table`: [`write_tables`] over a folder that no unfinished merge left.
pub fn write_finished_tables(runs: &Path, out: &Path, names: &TableNames, options: &TableOptions) -> Result<Vec<PathBuf>> {
    super::refuse_unfinished(runs)?;
    write_tables(runs, out, names, options)
}

/// Writes every table of the runs below `runs` into `out` (created if missing): the success
/// table in CSV, Markdown and LaTeX; beside it the outcome counts, planning time per phase,
/// disturbance, g2n2 against every other planner on the same trials, and each run's
/// provenance. Planners in `options.order` come first. Returns the files written.
pub fn write_tables(runs: &Path, out: &Path, names: &TableNames, options: &TableOptions) -> Result<Vec<PathBuf>> {
    // Everything is read and computed before the first file is written: a folder that cannot
    // be read leaves no partial tables behind.
    let (table, mut origins) = table_of_runs(&find_summaries(runs)?, options).with_context(|| format!("making the table of the runs under {}", runs.display()))?;
    let order = &options.order;
    let runs_read = cells::read_runs(runs, order)?;
    let all: Vec<cells::Cell> = runs_read.iter().filter_map(|r| cells::Cell::of(r)).collect();
    let comparisons = cells::against(&runs_read, "g2n2").with_context(|| format!("comparing g2n2 with the other planners under {}", runs.display()))?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let ext_path = |ext: &str| if ext == "csv" { out.join(&names.csv) } else { out.join(format!("{}.{ext}", names.stem)) };
    let mut written = crate::report::write_all_named(&table, ext_path)?;
    // Provenance in the table's order: scenario by scenario, planners down.
    let at = |list: &[String], n: &str| list.iter().position(|x| x == n);
    origins.sort_by_key(|o| (at(table.scenarios(), &o.scenario), at(table.planners(), &o.label)));
    let details = cells::cells_markdown(&all, &comparisons) + &origins::markdown(&origins);
    for (file, text) in [(format!("{}-cells.csv", names.stem), cells::cells_csv(&all)), (format!("{}-details.md", names.stem), details)] {
        crate::report::write_atomic(&out.join(&file), text.as_bytes())?;
        written.push(out.join(file));
    }
    Ok(written)
}
