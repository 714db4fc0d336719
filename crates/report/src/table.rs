//! The success table: one [`SummaryRow`] per (planner, scenario) cell, pivoted into a
//! [`ResultTable`] with planners (methods) as rows and scenarios as columns, like the
//! paper's tables.
use serde::{Deserialize, Serialize};

use super::stats::wilson_interval;
use super::ReportError;

/// Summary of one (planner, scenario) cell: `trials` trials (101 in the paper's protocol) and
/// how many succeeded. Percentages are in `0..=100`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SummaryRow {
    /// Scenario name, e.g. `Block-Dense`.
    pub scenario: String,
    /// Planner (method) name, e.g. `G2N2`.
    pub planner: String,
    /// Number of trials run.
    pub trials: u64,
    /// Number of successful trials (target-kind instance lifted by 15 cm).
    pub successes: u64,
    /// Grasp accuracy `100 * successes / trials`; 0 when there are no trials.
    pub success_pct: f64,
    /// Lower bound of the 95% Wilson score interval, in percent.
    pub ci95_low: f64,
    /// Upper bound of the 95% Wilson score interval, in percent.
    pub ci95_high: f64,
    /// Mean planning time per trial in milliseconds (observation to chosen grasp).
    pub mean_plan_ms: f64,
    /// Clean successes (a success in which nothing else came up with the target and nothing
    /// else moved more than 10 cm); None when unknown (runs made before trials.csv recorded
    /// it). The clean fields come last, so older summary.csv files still read.
    #[serde(default)]
    pub clean_successes: Option<u64>,
    /// `100 * clean_successes / trials`; None when unknown.
    #[serde(default)]
    pub clean_pct: Option<f64>,
    /// Lower bound of the clean rate's 95% Wilson score interval, in percent.
    #[serde(default)]
    pub clean_ci95_low: Option<f64>,
    /// Upper bound of the clean rate's 95% Wilson score interval, in percent.
    #[serde(default)]
    pub clean_ci95_high: Option<f64>,
    /// Trials in which another object came up with the lift; None when unknown.
    #[serde(default)]
    pub co_lifted: Option<u64>,
}

impl SummaryRow {
    /// Builds a row from counts, filling in the success rate and its 95% Wilson interval.
    pub fn from_counts(scenario: impl Into<String>, planner: impl Into<String>, successes: u64, trials: u64, mean_plan_ms: f64) -> Self {
        let successes = successes.min(trials);
        let (success_pct, ci95_low, ci95_high) = rate_and_interval(successes, trials);
        SummaryRow {
            scenario: scenario.into(),
            planner: planner.into(),
            trials,
            successes,
            success_pct,
            ci95_low,
            ci95_high,
            mean_plan_ms,
            clean_successes: None,
            clean_pct: None,
            clean_ci95_low: None,
            clean_ci95_high: None,
            co_lifted: None,
        }
    }

    /// The row with its clean successes and co-lifts (each None when unknown), the clean
    /// rate and its 95% Wilson interval computed like the success rate's, on the same trials.
    pub fn with_clean(mut self, clean_successes: Option<u64>, co_lifted: Option<u64>) -> Self {
        // A clean success is a success: never more of them than successes.
        let clean = clean_successes.map(|c| c.min(self.successes));
        let interval = clean.map(|c| rate_and_interval(c, self.trials));
        self.clean_successes = clean;
        self.clean_pct = interval.map(|i| i.0);
        self.clean_ci95_low = interval.map(|i| i.1);
        self.clean_ci95_high = interval.map(|i| i.2);
        self.co_lifted = co_lifted;
        self
    }
}

/// `(100 x / n, Wilson 95% low, high)`, in percent; a rate of 0 when there are no trials.
fn rate_and_interval(x: u64, n: u64) -> (f64, f64, f64) {
    let (low, high) = wilson_interval(x, n, 0.95);
    let pct = if n == 0 { 0.0 } else { 100.0 * x as f64 / n as f64 };
    (pct, 100.0 * low, 100.0 * high)
}

/// The pivot of summary rows: rows are planners, columns are scenarios.
///
/// Planner and scenario order is the order given (first appearance in the rows, or an
/// explicit order), never alphabetical, so the table reads like the paper's. A missing cell
/// is shown as `-`.
#[derive(Debug, Clone, PartialEq)]
pub struct ResultTable {
    planners: Vec<String>,
    scenarios: Vec<String>,
    /// Planner-major: cell (p, s) is `cells[p * scenarios.len() + s]`.
    cells: Vec<Option<SummaryRow>>,
    /// The assumptions behind the numbers (masks, depth noise, camera, trials, split), for
    /// the captions; None when unknown.
    protocol: Option<String>,
    /// Notes for the captions (what `--allow-mixed-weights` accepted).
    notes: Vec<String>,
}

impl ResultTable {
    /// Pivots rows, ordering planners and scenarios by their first appearance in `rows`.
    ///
    /// # Errors
    /// [`ReportError::DuplicateCell`] when two rows share a (planner, scenario) pair.
    pub fn from_rows(rows: impl IntoIterator<Item = SummaryRow>) -> Result<Self, ReportError> {
        let rows: Vec<SummaryRow> = rows.into_iter().collect();
        let mut planners: Vec<String> = Vec::new();
        let mut scenarios: Vec<String> = Vec::new();
        for row in &rows {
            if !planners.contains(&row.planner) {
                planners.push(row.planner.clone());
            }
            if !scenarios.contains(&row.scenario) {
                scenarios.push(row.scenario.clone());
            }
        }
        Self::with_order(planners, scenarios, rows)
    }

    /// Pivots rows into an explicit planner and scenario order. Planners or scenarios in the
    /// order without any row get a row or column of `-`.
    ///
    /// # Errors
    /// [`ReportError::DuplicateName`] when a name occurs twice in `planners` or in
    /// `scenarios`; [`ReportError::UnknownPlanner`] / [`ReportError::UnknownScenario`] when a
    /// row names one outside the order; [`ReportError::DuplicateCell`] when two rows share a
    /// cell.
    pub fn with_order(planners: Vec<String>, scenarios: Vec<String>, rows: impl IntoIterator<Item = SummaryRow>) -> Result<Self, ReportError> {
        for names in [&planners, &scenarios] {
            for (i, name) in names.iter().enumerate() {
                if names[..i].contains(name) {
                    return Err(ReportError::DuplicateName(name.clone()));
                }
            }
        }
        let mut cells = vec![None; planners.len() * scenarios.len()];
        for row in rows {
            let p = planners.iter().position(|n| *n == row.planner).ok_or_else(|| ReportError::UnknownPlanner(row.planner.clone()))?;
            let s = scenarios.iter().position(|n| *n == row.scenario).ok_or_else(|| ReportError::UnknownScenario(row.scenario.clone()))?;
            let cell: &mut Option<SummaryRow> = &mut cells[p * scenarios.len() + s];
            if cell.is_some() {
                return Err(ReportError::DuplicateCell { planner: row.planner, scenario: row.scenario });
            }
            *cell = Some(row);
        }
        Ok(ResultTable { planners, scenarios, cells, protocol: None, notes: Vec::new() })
    }

    /// The table with the assumptions behind its numbers, for the captions.
    pub fn with_protocol(mut self, protocol: String) -> Self {
        self.protocol = Some(protocol);
        self
    }

    /// The assumptions behind the numbers, when known.
    pub fn protocol(&self) -> Option<&str> {
        self.protocol.as_deref()
    }

    /// Planner (row) names, in table order.
    pub fn planners(&self) -> &[String] {
        &self.planners
    }

    /// Scenario (column) names, in table order.
    pub fn scenarios(&self) -> &[String] {
        &self.scenarios
    }

    /// The row of planner index `planner` in scenario column `scenario`, if it was measured.
    /// Panics when an index is out of range.
    pub fn cell(&self, planner: usize, scenario: usize) -> Option<&SummaryRow> {
        assert!(planner < self.planners.len() && scenario < self.scenarios.len());
        self.cells[planner * self.scenarios.len() + scenario].as_ref()
    }

    /// Every measured row, planner-major in table order (the order of the CSV export).
    pub fn rows(&self) -> impl Iterator<Item = &SummaryRow> + '_ {
        self.cells.iter().flatten()
    }

    /// Whether cell (planner, scenario) has the highest success rate of its scenario column
    /// among the methods (ties: every tied cell is best). Rates are compared exactly on the
    /// counts, not on rounded percentages. Cells without trials, columns whose best rate is
    /// zero, and reference planners (see [`is_reference`]) have no best cell.
    pub fn is_best(&self, planner: usize, scenario: usize) -> bool {
        self.best_by(planner, scenario, |r| Some(r.successes))
    }

    /// [`Self::is_best`] for the clean success rate. A column where a method's clean count is
    /// unknown has no best cell: the unknown one might be higher.
    pub fn is_best_clean(&self, planner: usize, scenario: usize) -> bool {
        self.best_by(planner, scenario, |r| r.clean_successes)
    }

    fn best_by(&self, planner: usize, scenario: usize, count: fn(&SummaryRow) -> Option<u64>) -> bool {
        let Some(row) = self.cell(planner, scenario) else {
            return false;
        };
        if is_reference(&row.planner) || row.trials == 0 {
            return false;
        }
        let Some(mine) = count(row).filter(|c| *c > 0) else {
            return false;
        };
        // a/b >= c/d  <=>  a*d >= c*b for positive denominators; u128 cannot overflow.
        (0..self.planners.len())
            .filter_map(|p| self.cell(p, scenario))
            .filter(|other| other.trials > 0 && !is_reference(&other.planner))
            .all(|other| count(other).is_some_and(|c| mine as u128 * other.trials as u128 >= c as u128 * row.trials as u128))
    }

    /// The text of a cell, `"success% [lo, hi]"` with one decimal (e.g. `49.5 [40.0, 59.1]`),
    /// or `-` when the cell is missing or has no trials. Formats add their own bold marks.
    pub fn cell_text(&self, planner: usize, scenario: usize) -> String {
        match self.cell(planner, scenario) {
            Some(row) if row.trials > 0 => interval_text(row.success_pct, row.ci95_low, row.ci95_high),
            _ => MISSING.to_string(),
        }
    }

    /// The clean success rate of a cell in the form of [`Self::cell_text`], or `-` when the
    /// cell is missing, has no trials, or its runs did not record clean success.
    pub fn clean_text(&self, planner: usize, scenario: usize) -> String {
        match self.cell(planner, scenario) {
            Some(SummaryRow { trials, clean_pct: Some(pct), clean_ci95_low: Some(lo), clean_ci95_high: Some(hi), .. }) if *trials > 0 => interval_text(*pct, *lo, *hi),
            _ => MISSING.to_string(),
        }
    }

    /// Whether any cell knows its clean success rate (the exporters add the clean table only
    /// then: a table of older runs alone would be all `-`).
    pub fn has_clean(&self) -> bool {
        self.rows().any(|r| r.clean_successes.is_some())
    }

    /// The table with one more note for the captions (e.g. what an override accepted).
    pub fn with_note(mut self, note: String) -> Self {
        self.notes.push(note);
        self
    }

    /// Notes for the captions, in the order added.
    pub fn notes(&self) -> &[String] {
        &self.notes
    }
}

fn interval_text(pct: f64, low: f64, high: f64) -> String {
    format!("{pct:.1} [{low:.1}, {high:.1}]")
}

/// What a missing cell shows.
pub const MISSING: &str = "-";

/// Planners that are references, not methods: the oracle rehearses candidates in a copy of
/// the simulator (ground truth no method has), so it bounds the others from above. They are
/// shown but never marked best.
pub const REFERENCE_PLANNERS: [&str; 1] = ["oracle"];

/// Whether `planner` (a label, or a spec `NAME:OPTIONS`) is a reference planner.
pub fn is_reference(planner: &str) -> bool {
    REFERENCE_PLANNERS.contains(&planner.split(':').next().unwrap_or(planner))
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A small table used by every exporter's snapshot test: order deliberately not
    /// alphabetical, one missing cell, one tie, names that need escaping.
    pub(crate) fn sample_table() -> ResultTable {
        let row = |scenario: &str, planner: &str, successes, trials, pct, lo, hi, ms| SummaryRow {
            scenario: scenario.to_string(),
            planner: planner.to_string(),
            trials,
            successes,
            success_pct: pct,
            ci95_low: lo,
            ci95_high: hi,
            mean_plan_ms: ms,
            clean_successes: None,
            clean_pct: None,
            clean_ci95_low: None,
            clean_ci95_high: None,
            co_lifted: None,
        };
        ResultTable::from_rows([
            row("Block_Dense", "G2N2", 80, 100, 80.0, 71.1, 86.7, 120.5),
            row("Novel-Single", "G2N2", 50, 100, 50.0, 40.4, 59.6, 98.0),
            row("Block_Dense", "GSP+AS", 60, 100, 60.0, 50.2, 69.1, 40.25),
            row("Novel-Single", "6GN & 10% refine", 50, 100, 50.0, 40.4, 59.6, 300.0),
        ])
        .unwrap()
    }

    #[test]
    fn from_counts_fills_rate_and_wilson_interval() {
        let row = SummaryRow::from_counts("Block-Dense", "G2N2", 81, 263, 12.0);
        assert_eq!((row.successes, row.trials), (81, 263));
        assert!((row.success_pct - 100.0 * 81.0 / 263.0).abs() < 1e-12);
        // Newcombe (1998) Table II, Wilson: 0.2553 - 0.3662.
        assert!((row.ci95_low - 25.53).abs() < 5e-3 && (row.ci95_high - 36.62).abs() < 5e-3);
        let empty = SummaryRow::from_counts("s", "p", 0, 0, 0.0);
        assert_eq!((empty.success_pct, empty.ci95_low, empty.ci95_high), (0.0, 0.0, 100.0));
    }

    /// [`sample_table`] with clean successes in three of its four cells (G2N2 on
    /// Novel-Single predates them), for the exporters' clean-table snapshots.
    pub(crate) fn sample_table_with_clean() -> ResultTable {
        let row = |s: &str, p: &str, x, clean, co| SummaryRow::from_counts(s, p, x, 100, 1.0).with_clean(clean, co);
        ResultTable::from_rows([
            row("Block_Dense", "G2N2", 80, Some(70), Some(6)),
            row("Novel-Single", "G2N2", 50, None, None),
            row("Block_Dense", "GSP+AS", 60, Some(40), Some(12)),
            row("Novel-Single", "6GN & 10% refine", 50, Some(45), Some(2)),
        ])
        .unwrap()
    }

    #[test]
    fn clean_success_gets_its_own_rate_and_wilson_interval() {
        // 2 clean of 4 trials, by hand: p = 0.5, z = 1.959964, z^2 = 3.841459;
        // (p + z^2/2n +- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n)
        // = (0.980182 +- 0.686053) / 1.960365 = [0.150039, 0.849961].
        let row = SummaryRow::from_counts("block-dense", "g2n2", 3, 4, 1.0).with_clean(Some(2), Some(1));
        assert_eq!((row.successes, row.clean_successes, row.co_lifted), (3, Some(2), Some(1)));
        assert_eq!(row.clean_pct, Some(50.0));
        let (lo, hi) = (row.clean_ci95_low.unwrap(), row.clean_ci95_high.unwrap());
        assert!((lo - 15.0039).abs() < 1e-3 && (hi - 84.9961).abs() < 1e-3, "{lo} {hi}");
        // The success figures are those of from_counts alone.
        let plain = SummaryRow::from_counts("block-dense", "g2n2", 3, 4, 1.0);
        assert_eq!((row.success_pct, row.ci95_low, row.ci95_high), (plain.success_pct, plain.ci95_low, plain.ci95_high));
        // Unknown stays unknown: no rate, no interval, `-` in the tables.
        let old = SummaryRow::from_counts("block-dense", "gsp", 1, 4, 1.0).with_clean(None, None);
        assert_eq!((old.clean_successes, old.clean_pct, old.clean_ci95_low, old.co_lifted), (None, None, None, None));
        let t = ResultTable::from_rows([old, row]).unwrap();
        assert_eq!((t.clean_text(0, 0), t.clean_text(1, 0)), ("-".to_string(), "50.0 [15.0, 85.0]".to_string()));
        assert!(t.has_clean() && !t.is_best_clean(1, 0), "a column with an unknown cell has no best clean cell");
        assert!(t.is_best(1, 0) && !t.is_best(0, 0), "success is marked as before");
        // Old summary.csv files (no clean columns) still read, as unknown.
        let text = "scenario,planner,trials,successes,success_pct,ci95_low,ci95_high,mean_plan_ms\nblock-dense,g2n2,4,3,75.0,30.1,95.4,1.0\n";
        let back: Vec<SummaryRow> = csv::Reader::from_reader(text.as_bytes()).deserialize().collect::<Result<_, _>>().unwrap();
        assert_eq!((back[0].successes, back[0].clean_successes, back[0].co_lifted), (3, None, None));
    }

    #[test]
    fn pivot_keeps_given_order_and_marks_missing_cells() {
        let t = sample_table();
        assert_eq!(t.planners(), ["G2N2", "GSP+AS", "6GN & 10% refine"]);
        assert_eq!(t.scenarios(), ["Block_Dense", "Novel-Single"]);
        assert_eq!(t.cell_text(0, 0), "80.0 [71.1, 86.7]");
        assert!(t.cell(1, 1).is_none());
        assert_eq!(t.cell_text(1, 1), "-");
        assert_eq!(t.cell_text(2, 0), "-");
        let order: Vec<_> = t.rows().map(|r| (r.planner.as_str(), r.scenario.as_str())).collect();
        assert_eq!(order, [("G2N2", "Block_Dense"), ("G2N2", "Novel-Single"), ("GSP+AS", "Block_Dense"), ("6GN & 10% refine", "Novel-Single"),]);
    }

    #[test]
    fn best_cell_per_column_with_ties() {
        let t = sample_table();
        assert!(t.is_best(0, 0) && !t.is_best(1, 0) && !t.is_best(2, 0));
        assert!(t.is_best(0, 1) && t.is_best(2, 1) && !t.is_best(1, 1));
    }

    #[test]
    fn the_oracle_is_shown_but_never_marked_best() {
        let t = ResultTable::from_rows([
            SummaryRow::from_counts("block-dense", "oracle", 101, 101, 1.0),
            SummaryRow::from_counts("block-dense", "g2n2", 99, 101, 1.0),
            SummaryRow::from_counts("block-dense", "oracle:rehearsals=5", 101, 101, 1.0),
        ])
        .unwrap();
        assert!(!t.is_best(0, 0) && t.is_best(1, 0) && !t.is_best(2, 0));
    }

    #[test]
    fn best_compares_exact_rates_not_rounded_ones() {
        // 667/1000 and 2/3 both print as 66.7; 667/1000 is higher.
        let t = ResultTable::from_rows([SummaryRow::from_counts("s", "a", 667, 1000, 1.0), SummaryRow::from_counts("s", "b", 2, 3, 1.0), SummaryRow::from_counts("s", "c", 0, 0, 1.0)]).unwrap();
        assert_eq!(t.cell_text(0, 0).split(' ').next(), t.cell_text(1, 0).split(' ').next());
        assert!(t.is_best(0, 0) && !t.is_best(1, 0) && !t.is_best(2, 0));
        // No best cell in a column of zeros.
        let zeros = ResultTable::from_rows([SummaryRow::from_counts("s", "a", 0, 101, 1.0)]).unwrap();
        assert!(!zeros.is_best(0, 0));
    }

    #[test]
    fn explicit_order_and_errors() {
        let rows = || vec![SummaryRow::from_counts("B", "x", 1, 2, 0.0)];
        let names = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let t = ResultTable::with_order(names(&["y", "x"]), names(&["A", "B"]), rows()).unwrap();
        assert_eq!(t.cell_text(0, 0), "-");
        assert!(t.cell(1, 1).is_some());
        assert!(matches!(
            ResultTable::with_order(names(&["y"]), names(&["B"]), rows()),
            Err(ReportError::UnknownPlanner(p)) if p == "x"
        ));
        assert!(matches!(
            ResultTable::with_order(names(&["x"]), names(&["A"]), rows()),
            Err(ReportError::UnknownScenario(s)) if s == "B"
        ));
        assert!(matches!(
            ResultTable::with_order(names(&["x", "x"]), names(&["B"]), rows()),
            Err(ReportError::DuplicateName(n)) if n == "x"
        ));
        let mut twice = rows();
        twice.extend(rows());
        assert!(matches!(ResultTable::from_rows(twice), Err(ReportError::DuplicateCell { .. })));
    }
}
