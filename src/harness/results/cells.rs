//! What a success table does not show, per cell (planner x scenario) of a set of runs: why
//! trials failed (outcome counts), where planning time went (mean per phase), how much the
//! grasps disturbed the other objects, and g2n2 against every other planner on the same
//! trials (exact McNemar). Read from each run folder's trials.csv.
use super::compare::{compare_rows, Comparison};
use crate::harness::running::records::CleanCounts;
use crate::harness::running::records::{read_trials, TrialRecord};
use crate::outcome::Outcome;
use crate::sim::scenario::Scenario;
use anyhow::{Context, Result};
use std::fmt::Write as _;
use std::path::Path;

/// One cell's details.
#[derive(Clone, Debug, PartialEq)]
pub struct Cell {
    /// Planner.
    pub planner: String,
    /// Scenario.
    pub scenario: String,
    /// Finished trials.
    pub trials: usize,
    /// Trials per outcome, in [`Outcome::ALL`] order.
    pub outcomes: [usize; Outcome::ALL.len()],
    /// Mean planning time, ms.
    pub plan_ms: f64,
    /// Mean planning time per phase (sampling, completion, graphs, network, collision, other),
    /// ms, over the trials that record the split (None when none does).
    pub phases_ms: Option<[f64; 6]>,
    /// Mean of the trials' mean bystander displacement, mm, over executed trials.
    pub disturb_mean_mm: Option<f64>,
    /// Mean of the trials' largest bystander displacement, mm.
    pub disturb_max_mm: Option<f64>,
    /// Mean number of bystanders moved more than 1 cm per executed trial.
    pub disturb_moved: Option<f64>,
    /// Clean successes (nothing co-lifted, nothing else moved over 10 cm) and co-lifts, each
    /// None when unknown (runs made before the columns; see [`CleanCounts::of`]).
    pub clean: CleanCounts,
}

fn mean(v: impl Iterator<Item = f64>) -> Option<f64> {
    let (mut s, mut n) = (0.0, 0usize);
    for x in v {
        s += x;
        n += 1;
    }
    (n > 0).then(|| s / n as f64)
}

impl Cell {
    /// The details of one run's rows (all of one planner on one scenario).
    pub fn of(rows: &[TrialRecord]) -> Option<Cell> {
        let first = rows.first()?;
        let mut outcomes = [0; Outcome::ALL.len()];
        for r in rows {
            outcomes[Outcome::ALL.iter().position(|o| *o == r.outcome).expect("every outcome is in Outcome::ALL")] += 1;
        }
        let split: Vec<[f64; 6]> = rows
            .iter()
            .filter_map(|r| {
                let p = [r.plan_sampling_ms?, r.plan_completion_ms?, r.plan_graphs_ms?, r.plan_network_ms?, r.plan_collision_ms?];
                Some([p[0], p[1], p[2], p[3], p[4], (r.plan_ms - p.iter().sum::<f64>()).max(0.0)])
            })
            .collect();
        let phases_ms = (!split.is_empty()).then(|| std::array::from_fn(|k| split.iter().map(|s| s[k]).sum::<f64>() / split.len() as f64));
        Some(Cell {
            planner: first.planner.clone(),
            scenario: first.scenario.clone(),
            trials: rows.len(),
            outcomes,
            plan_ms: mean(rows.iter().map(|r| r.plan_ms)).unwrap_or(0.0),
            phases_ms,
            disturb_mean_mm: mean(rows.iter().filter_map(|r| r.disturb_mean_mm)),
            disturb_max_mm: mean(rows.iter().filter_map(|r| r.disturb_max_mm)),
            disturb_moved: mean(rows.iter().filter_map(|r| r.disturb_moved.map(|m| m as f64))),
            clean: CleanCounts::of(rows),
        })
    }
}

/// Every run below `root` (folders holding trials.csv), as (rows) in scenario order, then
/// planner order (`order` first, others by name).
pub fn read_runs(root: &Path, order: &[String]) -> Result<Vec<Vec<TrialRecord>>> {
    let mut runs = Vec::new();
    for summary in super::find_summaries(root)? {
        let trials = summary.with_file_name("trials.csv");
        let rows = read_trials(&trials)?;
        if !rows.is_empty() {
            runs.push(rows);
        }
    }
    let rank = |p: &str| order.iter().position(|o| o == p).unwrap_or(order.len());
    let scen = |s: &str| Scenario::EVERY.iter().position(|x| x.name() == s).unwrap_or(usize::MAX);
    runs.sort_by(|a, b| (scen(&a[0].scenario), rank(&a[0].planner), &a[0].planner).cmp(&(scen(&b[0].scenario), rank(&b[0].planner), &b[0].planner)));
    Ok(runs)
}

/// `reference` (e.g. g2n2) against every other planner on the same scenario and seeds.
pub fn against(runs: &[Vec<TrialRecord>], reference: &str) -> Result<Vec<(String, Comparison)>> {
    let mut out = Vec::new();
    for r in runs.iter().filter(|r| r[0].planner == reference) {
        for o in runs.iter().filter(|o| o[0].scenario == r[0].scenario && o[0].planner != reference) {
            let c = compare_rows(r, o).with_context(|| format!("{} against {} on {}", reference, o[0].planner, r[0].scenario))?;
            out.push((r[0].scenario.clone(), c));
        }
    }
    Ok(out)
}

const PHASES: [&str; 6] = ["sampling", "completion", "graphs", "network", "collision", "other"];

fn opt(x: Option<f64>, digits: usize) -> String {
    x.map(|v| format!("{v:.digits$}")).unwrap_or_default()
}

/// The cells as CSV: outcome counts, planning time per phase, disturbance.
pub fn cells_csv(cells: &[Cell]) -> String {
    let mut s = String::from("scenario,planner,trials");
    for o in Outcome::ALL {
        let _ = write!(s, ",{}", o.name());
    }
    s.push_str(",mean_plan_ms");
    for p in PHASES {
        let _ = write!(s, ",plan_{p}_ms");
    }
    s.push_str(",disturb_mean_mm,disturb_max_mm,disturb_moved,clean_successes,co_lifted\n");
    for c in cells {
        let _ = write!(s, "{},{},{}", c.scenario, c.planner, c.trials);
        for n in c.outcomes {
            let _ = write!(s, ",{n}");
        }
        let _ = write!(s, ",{:.1}", c.plan_ms);
        for k in 0..6 {
            let _ = write!(s, ",{}", opt(c.phases_ms.map(|p| p[k]), 1));
        }
        let known = |n: Option<u64>| n.map(|n| n.to_string()).unwrap_or_default();
        let (clean, co) = (known(c.clean.clean_successes), known(c.clean.co_lifted));
        let _ = writeln!(s, ",{},{},{},{clean},{co}", opt(c.disturb_mean_mm, 2), opt(c.disturb_max_mm, 2), opt(c.disturb_moved, 2));
    }
    s
}

/// The cells and the paired comparisons as Markdown.
pub fn cells_markdown(cells: &[Cell], comparisons: &[(String, Comparison)]) -> String {
    let mut s = String::from("## Outcomes per cell\n\n| scenario | planner | trials |");
    for o in Outcome::ALL {
        let _ = write!(s, " {} |", o.name());
    }
    s.push_str("\n|---|---|---|");
    s.push_str(&"---|".repeat(Outcome::ALL.len()));
    s.push('\n');
    for c in cells {
        let _ = write!(s, "| {} | {} | {} |", c.scenario, c.planner, c.trials);
        for n in c.outcomes {
            let _ = write!(s, " {n} |");
        }
        s.push('\n');
    }
    if cells.iter().any(|c| c.clean.clean_successes.is_some()) {
        s.push_str("\n## Clean success\n\nA success is clean when nothing came up with the held target (no other object ends 5 cm or more above its settled height) and no other object moved more than 10 cm (FetchBench's rule); `co-lifted` counts trials where another object came up with the lift. `-`: unknown (the run predates these columns).\n\n| scenario | planner | trials | successes | clean successes | clean % | co-lifted |\n|---|---|---|---|---|---|---|\n");
        let shown = |n: Option<u64>| n.map_or_else(|| "-".to_string(), |n| n.to_string());
        for c in cells {
            let pct = c.clean.clean_successes.map_or_else(|| "-".to_string(), |n| format!("{:.1}", 100.0 * n as f64 / c.trials.max(1) as f64));
            let _ = writeln!(s, "| {} | {} | {} | {} | {} | {pct} | {} |", c.scenario, c.planner, c.trials, c.outcomes[0], shown(c.clean.clean_successes), shown(c.clean.co_lifted));
        }
    }
    s.push_str("\n## Mean planning time per trial, ms\n\n| scenario | planner | total | sampling | completion | graphs | network | collision | other |\n|---|---|---|---|---|---|---|---|---|\n");
    for c in cells {
        let _ = write!(s, "| {} | {} | {:.0} |", c.scenario, c.planner, c.plan_ms);
        for k in 0..6 {
            let _ = write!(s, " {} |", opt(c.phases_ms.map(|p| p[k]), 0));
        }
        s.push('\n');
    }
    s.push_str("\n## Disturbance of the other objects (executed trials)\n\n| scenario | planner | mean displacement, mm | largest, mm | objects moved > 1 cm |\n|---|---|---|---|---|\n");
    for c in cells {
        let _ = writeln!(s, "| {} | {} | {} | {} | {} |", c.scenario, c.planner, opt(c.disturb_mean_mm, 1), opt(c.disturb_max_mm, 1), opt(c.disturb_moved, 2));
    }
    if !comparisons.is_empty() {
        let adjusted = crate::report::stats::holm(&comparisons.iter().map(|(_, c)| c.p_value).collect::<Vec<_>>());
        let _ = write!(
            s,
            "\n## Paired comparisons (same trials, exact McNemar)\n\nRaw p, and p adjusted with Holm's step-down correction over the {} comparisons of this table (every scenario and every planner compared with the same one), so the family-wise error rate is at most the level you read them at.\n\n| scenario | A | B | paired | A succ. | B succ. | only A | only B | p | p (Holm) |\n|---|---|---|---|---|---|---|---|---|---|\n",
            comparisons.len()
        );
        for ((scen, c), holm) in comparisons.iter().zip(adjusted) {
            let _ = writeln!(
                s,
                "| {scen} | {} | {} | {} | {} | {} | {} | {} | {:.2e} | {:.2e} |",
                c.planner_a,
                c.planner_b,
                c.paired,
                c.both + c.only_a,
                c.both + c.only_b,
                c.only_a,
                c.only_b,
                c.p_value,
                holm
            );
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(planner: &str, trial: u64, outcome: Outcome, split: bool) -> TrialRecord {
        let mut r = TrialRecord::new("block-dense", planner, trial, 100 + trial);
        r.set_outcome(outcome);
        r.plan_ms = 10.0;
        if split {
            (r.plan_sampling_ms, r.plan_completion_ms, r.plan_graphs_ms, r.plan_network_ms, r.plan_collision_ms) = (Some(1.0), Some(2.0), Some(3.0), Some(0.0), Some(0.0));
            (r.disturb_mean_mm, r.disturb_max_mm, r.disturb_moved) = (Some(2.0), Some(12.0), Some(1));
            (r.clean_success, r.co_lifted) = (Some((outcome == Outcome::Success) as u8), Some(0));
        }
        r
    }

    #[test]
    fn cells_count_outcomes_split_time_and_pair_trials() {
        let mut a = vec![row("g2n2", 0, Outcome::Success, true), row("g2n2", 1, Outcome::Success, false), row("g2n2", 2, Outcome::Slipped, true)];
        // A success of unknown cleanliness makes the cell's count unknown, never a smaller one.
        assert_eq!(Cell::of(&a).unwrap().clean, CleanCounts { clean_successes: None, co_lifted: Some(0) });
        a[1].clean_success = Some(0);
        let b = vec![row("gsp", 0, Outcome::Empty, false), row("gsp", 1, Outcome::Success, false), row("gsp", 2, Outcome::Empty, false)];
        let c = Cell::of(&a).unwrap();
        assert_eq!(c.outcomes, [2, 0, 0, 0, 1, 0, 0, 0, 0]);
        assert_eq!(c.phases_ms, Some([1.0, 2.0, 3.0, 0.0, 0.0, 4.0]), "the rest of plan_ms is 'other'");
        assert_eq!((c.disturb_mean_mm, c.disturb_moved), (Some(2.0), Some(1.0)));
        assert_eq!(Cell::of(&b).unwrap().phases_ms, None, "rows of older files record no split");
        assert_eq!((c.clean, Cell::of(&b).unwrap().clean), (CleanCounts { clean_successes: Some(1), co_lifted: Some(0) }, CleanCounts::default()), "clean successes over the rows that record them");
        let cmp = against(&[a, b], "g2n2").unwrap();
        assert_eq!(cmp.len(), 1);
        assert_eq!((cmp[0].1.only_a, cmp[0].1.only_b, cmp[0].1.both), (1, 0, 1));
        let md = cells_markdown(&[c], &cmp);
        assert!(
            md.contains("| block-dense | g2n2 | 3 | 2 | 0 | 0 | 0 | 1 | 0 | 0 |")
                && md.contains("| block-dense | g2n2 | gsp | 3 | 2 | 1 | 1 | 0 | 1.00e0 | 1.00e0 |")
                && md.contains("Holm's step-down correction over the 1 comparisons")
                && md.contains("| block-dense | g2n2 | 3 | 2 | 1 | 33.3 | 0 |"),
            "{md}"
        );
    }
}
