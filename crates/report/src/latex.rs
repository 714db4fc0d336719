//! LaTeX export of the success table: a booktabs `tabular` ready to `\input` into a paper
//! (needs `\usepackage{booktabs}`).
use super::exporter::Exporter;
use super::table::ResultTable;
use super::ReportError;

/// Renders a [`ResultTable`] as a booktabs `tabular`: `\toprule`, header, `\midrule`, one
/// row per planner, `\bottomrule`; best cell per scenario in `\textbf`.
#[derive(Debug, Clone, Copy, Default)]
pub struct LatexExporter;

/// Escapes text for LaTeX: the special characters `& % $ # _ { }` get a backslash, `\ ~ ^`
/// become text commands, and `[ ]` are braced so a name at the start of a row is never
/// read as the optional argument of the previous row's `\\`.
pub fn latex_escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' | '%' | '$' | '#' | '_' | '{' | '}' => {
                out.push('\\');
                out.push(c);
            }
            '\\' => out += "\\textbackslash{}",
            '~' => out += "\\textasciitilde{}",
            '^' => out += "\\textasciicircum{}",
            '[' => out += "{[}",
            ']' => out += "{]}",
            _ => out.push(c),
        }
    }
    out
}

/// The rows of one panel: a planner per row, `text(planner, scenario)` per cell, `\textbf`
/// where `best(planner, scenario)`.
fn panel(table: &ResultTable, text: impl Fn(usize, usize) -> String, best: impl Fn(usize, usize) -> bool) -> String {
    let mut out = String::new();
    for (p, planner) in table.planners().iter().enumerate() {
        out += &latex_escape(planner);
        for s in 0..table.scenarios().len() {
            if best(p, s) {
                out += &format!(" & \\textbf{{{}}}", text(p, s));
            } else {
                out += &format!(" & {}", text(p, s));
            }
        }
        out += " \\\\\n";
    }
    out
}

impl Exporter for LatexExporter {
    fn extension(&self) -> &'static str {
        "tex"
    }

    /// One tabular; when any cell knows its clean success, a second panel of clean success
    /// under the success panel (one `\input`, one float, the same columns).
    fn render(&self, table: &ResultTable) -> Result<String, ReportError> {
        let clean = table.has_clean();
        let mut out = String::from("% Success rate in % with its 95% Wilson score interval; best method per scenario in bold (the oracle, a ground-truth reference, is not marked).\n");
        if clean {
            out += &format!("% Second panel: {}; `-`: not run, or run before clean success was recorded.\n", super::markdown::CLEAN_CAPTION);
        }
        if let Some(p) = table.protocol() {
            out += &format!("% {p}\n");
        }
        for n in table.notes() {
            out += &format!("% Note: {n}\n");
        }
        let columns = table.scenarios().len() + 1;
        out += &format!("\\begin{{tabular}}{{l{}}}\n\\toprule\nMethod", "c".repeat(table.scenarios().len()));
        for s in table.scenarios() {
            out += &format!(" & {}", latex_escape(s));
        }
        out += " \\\\\n\\midrule\n";
        if clean {
            out += &format!("\\multicolumn{{{columns}}}{{l}}{{\\emph{{Success}}}} \\\\\n");
        }
        out += &panel(table, |p, s| table.cell_text(p, s), |p, s| table.is_best(p, s));
        if clean {
            out += &format!("\\midrule\n\\multicolumn{{{columns}}}{{l}}{{\\emph{{Clean success}}}} \\\\\n");
            out += &panel(table, |p, s| table.clean_text(p, s), |p, s| table.is_best_clean(p, s));
        }
        out += "\\bottomrule\n\\end{tabular}\n";
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::tests::sample_table;

    #[test]
    fn snapshot() {
        let expected = r"% Success rate in % with its 95% Wilson score interval; best method per scenario in bold (the oracle, a ground-truth reference, is not marked).
\begin{tabular}{lcc}
\toprule
Method & Block\_Dense & Novel-Single \\
\midrule
G2N2 & \textbf{80.0 [71.1, 86.7]} & \textbf{50.0 [40.4, 59.6]} \\
GSP+AS & 60.0 [50.2, 69.1] & - \\
6GN \& 10\% refine & - & \textbf{50.0 [40.4, 59.6]} \\
\bottomrule
\end{tabular}
";
        assert_eq!(LatexExporter.render(&sample_table()).unwrap(), expected);
    }

    #[test]
    fn a_second_panel_shows_clean_success() {
        let text = LatexExporter.render(&crate::table::tests::sample_table_with_clean()).unwrap();
        let (success, clean) = text.split_once(r"\multicolumn{3}{l}{\emph{Clean success}} \\").expect("a clean panel");
        assert!(success.contains(r"\multicolumn{3}{l}{\emph{Success}} \\") && success.contains(r"G2N2 & \textbf{80.0 [71.1, 86.7]} & \textbf{50.0 [40.4, 59.6]} \\"), "{text}");
        assert!(success.contains("% Second panel: Clean success rate"), "{text}");
        assert!(clean.contains(r"G2N2 & \textbf{70.0 [60.4, 78.1]} & - \\") && clean.contains(r"6GN \& 10\% refine & - & 45.0 [35.6, 54.8] \\"), "{text}");
        assert!(clean.ends_with("\\bottomrule\n\\end{tabular}\n"));
    }

    #[test]
    fn escaping() {
        assert_eq!(latex_escape("Block_Dense"), r"Block\_Dense");
        assert_eq!(latex_escape("10% & more"), r"10\% \& more");
        assert_eq!(latex_escape("$#{}"), r"\$\#\{\}");
        assert_eq!(latex_escape(r"a\b~c^d"), r"a\textbackslash{}b\textasciitilde{}c\textasciicircum{}d");
        assert_eq!(latex_escape("[noSC]"), "{[}noSC{]}");
        assert_eq!(latex_escape("GSP+AS"), "GSP+AS");
    }
}
