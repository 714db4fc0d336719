//! Gathers the summary.csv of many run folders into one result table.
use crate::report::table::{ResultTable, SummaryRow};
use crate::sim::scenario::Scenario;
use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};

/// Every summary.csv below `root` (any depth), in sorted path order.
pub fn find_summaries(root: &Path) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(dir) = stack.pop() {
        let entries = std::fs::read_dir(&dir).with_context(|| format!("reading folder {}", dir.display()))?;
        for e in entries {
            let p = e?.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.file_name().is_some_and(|n| n == "summary.csv") {
                out.push(p);
            }
        }
    }
    out.sort();
    Ok(out)
}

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
    let mut scenarios: Vec<String> = Scenario::ALL.iter().map(|s| s.name().to_string()).filter(|s| rows.iter().any(|r| &r.scenario == s)).collect();
    for r in &rows {
        if !scenarios.contains(&r.scenario) {
            scenarios.push(r.scenario.clone());
        }
    }
    Ok(ResultTable::with_order(planners, scenarios, rows)?)
}
