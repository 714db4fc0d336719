//! Reporting: statistics and table exports for the benchmark's success tables.
//!
//! - [`stats`]: Wilson and Clopper-Pearson intervals, exact McNemar test, paired counts.
//! - [`table`]: [`SummaryRow`] (one (planner, scenario) cell) and the [`ResultTable`] pivot.
//! - [`exporter`]: the [`Exporter`] trait; [`export`]: atomic writing of every format.
//! - [`markdown`], [`latex`], [`csv_export`]: one exporter per format.
//! - `raster`: pixel drawing with a built-in font; [`plot`]: line plots (PNG);
//!   [`figure`]: charts as marks written to SVG and PNG; [`bars`]: the success chart.
//! - [`pictures`]: the report's trial pictures and scenario strip; [`html`]: its page.
#![warn(missing_docs)]
pub use error::ReportError;
pub use export::{write_all, write_all_named, write_atomic, Exporter};
pub use table::{ResultTable, SummaryRow};

pub mod bars;
pub mod csv_export;
mod error;
pub mod export;
pub mod exporter;
pub mod figure;
pub mod html;
pub mod latex;
pub mod markdown;
pub mod pictures;
pub mod plot;
mod raster;
pub mod stats;
pub mod table;
