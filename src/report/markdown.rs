//! GitHub-flavoured Markdown export of the success table (for READMEs and reports).
use super::export::Exporter;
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

impl Exporter for MarkdownExporter {
    fn extension(&self) -> &'static str {
        "md"
    }

    fn render(&self, table: &ResultTable) -> Result<String, ReportError> {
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
                let text = table.cell_text(p, s);
                if table.is_best(p, s) {
                    out += &format!(" **{text}** |");
                } else {
                    out += &format!(" {text} |");
                }
            }
            out += "\n";
        }
        out += "\nSuccess rate in % with its 95% Wilson score interval; \
                best method per scenario in bold (the oracle, a ground-truth reference, is not marked); `-`: not run.\n";
        if let Some(p) = table.protocol() {
            out += &format!("{}\n", markdown_escape(p));
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::table::tests::sample_table;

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
    fn escaping() {
        assert_eq!(markdown_escape("a|b"), "a\\|b");
        assert_eq!(markdown_escape("no_SC*x`y`\\"), "no\\_SC\\*x\\`y\\`\\\\");
        assert_eq!(markdown_escape("GSP+AS & 6GN"), "GSP+AS & 6GN");
    }

    #[test]
    fn empty_table_has_header_only() {
        let t = ResultTable::from_rows([]).unwrap();
        assert!(MarkdownExporter
            .render(&t)
            .unwrap()
            .starts_with("| Method |\n| :--- |\n\n"));
    }
}
