//! Reporting: statistics and table exports for the benchmark's success tables.
//!
//! - [`stats`]: Wilson and Clopper-Pearson intervals, exact McNemar test, paired counts.
//! - [`table`]: [`SummaryRow`] (one (planner, scenario) cell) and the [`ResultTable`] pivot.
//! - [`export`]: the [`Exporter`] trait and atomic writing of every format.
//! - [`markdown`], [`latex`], [`csv_export`]: one exporter per format.
pub use error::ReportError;
pub use export::{write_all, write_all_named, write_atomic, Exporter};
pub use table::{ResultTable, SummaryRow};

pub mod csv_export;
mod error;
pub mod export;
pub mod latex;
pub mod markdown;
pub mod plot;
pub mod stats;
pub mod table;
