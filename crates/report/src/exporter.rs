//! The [`Exporter`] trait: one file format of a result table.
use super::{ReportError, ResultTable};

/// Turns a result table into the text of one file format.
pub trait Exporter {
    /// File extension of the format, without the dot (`md`, `tex`, `csv`).
    fn extension(&self) -> &'static str;

    /// Renders the whole table.
    ///
    /// # Errors
    /// Only formats with a fallible serialiser fail ([`ReportError::Csv`]).
    fn render(&self, table: &ResultTable) -> Result<String, ReportError>;
}
