//! Reporting: statistics and table exports for the benchmark's success tables.
//!
//! - [`stats`]: Wilson and Clopper-Pearson intervals, exact McNemar test, paired counts.
pub use error::ReportError;

mod error;
pub mod stats;
