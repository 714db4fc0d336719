//! GitHub-flavoured Markdown export of the success table (for READMEs and reports).
use super::exporter::Exporter;
use super::table::ResultTable;
use super::ReportError;

/// Renders a [`ResultTable`] as a Markdown pipe table: a `Method` column, one column per
/// scenario, best cell per scenario in bold, and a one-line legend under the table.
#[derive(Debug, Clone, Copy, Default)]
pub struct MarkdownExporter;

/// Escapes the characters that would end a cell (`|`) or start inline formatting
/// (`*`, `_`, `` ` ``, `\`) in a Markdown table cell.
pub fn markdown_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if matches!(c, '\\' | '|' | '*' | '_' | '`') {
            out.push('\\');
        }
        out.push(c);
    }
    out
}

/// The caption of the clean success table (Markdown, LaTeX and the report say the same).
pub const CLEAN_CAPTION: &str = "Clean success rate in % with its 95% Wilson score interval, on the same trials: a success in which no other object ends 5 cm or more above its settled height and none moved more than 10 cm (FetchBench's rule)";

/// One pipe table of `text(planner, scenario)`, bold where `best(planner, scenario)`.
fn pipe_table(table: &ResultTable, text: impl Fn(usize, usize) -> String, best: impl Fn(usize, usize) -> bool) -> String {
    let mut out = String::from("| Method |");
    for s in table.scenarios() {
        out += &format!(" {} |", markdown_escape(s));
    }
    out += "\n| :--- |";
    out += &" :---: |".repeat(table.scenarios().len());
    out += "\n";
    for (p, planner) in table.planners().iter().enumerate() {
        out += &format!("| {} |", markdown_escape(planner));
        for s in 0..table.scenarios().len() {
            if best(p, s) {
                out += &format!(" **{}** |", text(p, s));
            } else {
                out += &format!(" {} |", text(p, s));
            }
        }
        out += "\n";
    }
    out
}

impl Exporter for MarkdownExporter {
    fn extension(&self) -> &'static str {
        "md"
    }

    /// The success table; when any cell knows its clean success, a second table of clean
    /// success below it, in the same layout (two short tables read better than two figures
    /// with intervals in every cell).
    fn render(&self, table: &ResultTable) -> Result<String, ReportError> {
        let mut out = pipe_table(table, |p, s| table.cell_text(p, s), |p, s| table.is_best(p, s));
        out += "\nSuccess rate in % with its 95% Wilson score interval; \
                best method per scenario in bold (the oracle, a ground-truth reference, is not marked); `-`: not run.";
        if table.has_clean() {
            out += " Clean success, on the same trials, in the second table.";
        }
        out += "\n";
        if let Some(p) = table.protocol() {
            out += &format!("{}\n", markdown_escape(p));
        }
        for n in table.notes() {
            out += &format!("Note: {}\n", markdown_escape(n));
        }
        if table.has_clean() {
            out += "\n**Clean success**\n\n";
            out += &pipe_table(table, |p, s| table.clean_text(p, s), |p, s| table.is_best_clean(p, s));
            out += &format!("\n{CLEAN_CAPTION}; best method per scenario in bold (none where a cell is unknown); `-`: not run, or run before clean success was recorded.\n");
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::tests::sample_table;

    #[test]
    fn snapshot() {
        let expected = "\
| Method | Block\\_Dense | Novel-Single |
| :--- | :---: | :---: |
| G2N2 | **80.0 [71.1, 86.7]** | **50.0 [40.4, 59.6]** |
| GSP+AS | 60.0 [50.2, 69.1] | - |
| 6GN & 10% refine | - | **50.0 [40.4, 59.6]** |

Success rate in % with its 95% Wilson score interval; best method per scenario in bold (the oracle, a ground-truth reference, is not marked); `-`: not run.
";
        assert_eq!(MarkdownExporter.render(&sample_table()).unwrap(), expected);
    }

    #[test]
    fn a_second_table_shows_clean_success_and_unknown_cells_as_dashes() {
        let text = MarkdownExporter.render(&crate::table::tests::sample_table_with_clean()).unwrap();
        let (success, clean) = text.split_once("**Clean success**").expect("a second table");
        // The success table's numbers are those of the success rows.
        assert!(success.contains("| G2N2 | **80.0 [71.1, 86.7]** | **50.0 [40.4, 59.6]** |") && success.contains("in the second table."), "{text}");
        assert!(clean.contains("| G2N2 | **70.0 [60.4, 78.1]** | - |"), "G2N2 on Novel-Single is unknown, not 0:\n{text}");
        assert!(clean.contains("| GSP+AS | 40.0 [30.9, 49.8] | - |") && clean.contains("| 6GN & 10% refine | - | 45.0 [35.6, 54.8] |"), "{text}");
        assert!(clean.contains("none moved more than 10 cm"), "{text}");
        // A table of runs that all predate clean success has no second table.
        assert!(!MarkdownExporter.render(&sample_table()).unwrap().contains("Clean success"));
    }

    #[test]
    fn escaping() {
        assert_eq!(markdown_escape("a|b"), "a\\|b");
        assert_eq!(markdown_escape("no_SC*x`y`\\"), "no\\_SC\\*x\\`y\\`\\\\");
        assert_eq!(markdown_escape("GSP+AS & 6GN"), "GSP+AS & 6GN");
    }

    #[test]
    fn empty_table_has_header_only() {
        let t = ResultTable::from_rows([]).unwrap();
        assert!(MarkdownExporter.render(&t).unwrap().starts_with("| Method |\n| :--- |\n\n"));
    }
}
