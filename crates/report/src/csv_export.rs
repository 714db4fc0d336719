//! CSV export: one [`SummaryRow`](super::SummaryRow) per line in table order, full
//! precision, for analysis scripts (the pivot is for humans; this is for machines). Clean
//! success columns are empty where the runs did not record it (unknown, never 0).
use super::exporter::Exporter;
use super::table::ResultTable;
use super::ReportError;

/// Renders every measured cell of a [`ResultTable`] as a CSV row with a header, columns in
/// `SummaryRow` field order; missing cells are simply absent.
#[derive(Debug, Clone, Copy, Default)]
pub struct CsvExporter;

impl Exporter for CsvExporter {
    fn extension(&self) -> &'static str {
        "csv"
    }

    fn render(&self, table: &ResultTable) -> Result<String, ReportError> {
        let mut writer = csv::WriterBuilder::new().has_headers(false).from_writer(Vec::new());
        // Written by hand so an empty table still gets its header.
        writer.write_record([
            "scenario",
            "planner",
            "trials",
            "successes",
            "success_pct",
            "ci95_low",
            "ci95_high",
            "mean_plan_ms",
            "clean_successes",
            "clean_pct",
            "clean_ci95_low",
            "clean_ci95_high",
            "co_lifted",
        ])?;
        for row in table.rows() {
            writer.serialize(row)?;
        }
        let bytes = writer.into_inner().map_err(|e| ReportError::Csv(e.into_error().into()))?;
        // Every field came from a `String` or a number, so the bytes are UTF-8.
        Ok(String::from_utf8(bytes).expect("CSV of UTF-8 fields is UTF-8"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::tests::sample_table;
    use crate::SummaryRow;

    #[test]
    fn snapshot() {
        let expected = "\
scenario,planner,trials,successes,success_pct,ci95_low,ci95_high,mean_plan_ms,clean_successes,clean_pct,clean_ci95_low,clean_ci95_high,co_lifted
Block_Dense,G2N2,100,80,80.0,71.1,86.7,120.5,,,,,
Novel-Single,G2N2,100,50,50.0,40.4,59.6,98.0,,,,,
Block_Dense,GSP+AS,100,60,60.0,50.2,69.1,40.25,,,,,
Novel-Single,6GN & 10% refine,100,50,50.0,40.4,59.6,300.0,,,,,
";
        assert_eq!(CsvExporter.render(&sample_table()).unwrap(), expected);
    }

    #[test]
    fn quoting_and_round_trip() {
        let row = SummaryRow::from_counts("Block, \"dense\"", "G2N2", 90, 101, 12.5);
        let table = ResultTable::from_rows([row.clone()]).unwrap();
        let text = CsvExporter.render(&table).unwrap();
        assert!(text.contains("\"Block, \"\"dense\"\"\",G2N2,101,90,"));
        let back: Vec<SummaryRow> = csv::Reader::from_reader(text.as_bytes()).deserialize().collect::<Result<_, _>>().unwrap();
        assert_eq!(back, [row]);
        // Clean columns: counts and rate where known, empty (unknown, not 0) where not.
        let table = crate::table::tests::sample_table_with_clean();
        let text = CsvExporter.render(&table).unwrap();
        assert!(text.contains("\nBlock_Dense,G2N2,100,80,80.0,") && text.contains(",70,70.0,60.41"), "{text}");
        assert!(text.contains("\nNovel-Single,G2N2,100,50,50.0,") && text.contains(",1.0,,,,,\n"), "{text}");
        let back: Vec<SummaryRow> = csv::Reader::from_reader(text.as_bytes()).deserialize().collect::<Result<_, _>>().unwrap();
        assert_eq!(back, table.rows().cloned().collect::<Vec<_>>());
        assert_eq!(back.iter().map(|r| r.clean_successes).collect::<Vec<_>>(), [Some(70), None, Some(40), Some(45)]);
    }

    #[test]
    fn empty_table_has_header() {
        let t = ResultTable::from_rows([]).unwrap();
        assert_eq!(
            CsvExporter.render(&t).unwrap(),
            "scenario,planner,trials,successes,success_pct,ci95_low,ci95_high,mean_plan_ms,clean_successes,clean_pct,clean_ci95_low,clean_ci95_high,co_lifted\n"
        );
    }
}
