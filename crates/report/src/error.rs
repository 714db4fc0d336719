//! Errors of the reporting code.
use std::path::PathBuf;

/// What can go wrong while computing statistics or writing tables.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// Two outcome lists to be paired trial by trial differ in length: they were not run on
    /// the same seeded trials.
    #[error("a paired comparison needs outcome lists of equal length, got {a} and {b} trials")]
    UnequalLengths {
        /// Length of the first list.
        a: usize,
        /// Length of the second list.
        b: usize,
    },
    /// Two summary rows claim the same (planner, scenario) cell.
    #[error("two summary rows for planner `{planner}` on scenario `{scenario}`")]
    DuplicateCell {
        /// The planner (method) name.
        planner: String,
        /// The scenario name.
        scenario: String,
    },
    /// A row names a planner missing from the explicit order given to
    /// [`ResultTable::with_order`](super::ResultTable::with_order).
    #[error("planner `{0}` is not in the table's planner order")]
    UnknownPlanner(String),
    /// A row names a scenario missing from the explicit order given to
    /// [`ResultTable::with_order`](super::ResultTable::with_order).
    #[error("scenario `{0}` is not in the table's scenario order")]
    UnknownScenario(String),
    /// A name occurs twice in an explicit planner or scenario order.
    #[error("`{0}` occurs twice in the table's planner or scenario order")]
    DuplicateName(String),
    /// Serialising rows to CSV failed.
    #[error("CSV export failed")]
    Csv(#[from] csv::Error),
    /// Writing an output file (or its temporary sibling) failed.
    #[error("cannot write {}", path.display())]
    Io {
        /// The file that could not be written.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
}
