//! LaTeX export of the success table: a booktabs `tabular` ready to `\input` into a paper
//! (needs `\usepackage{booktabs}`).
use super::export::Exporter;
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

impl Exporter for LatexExporter {
    fn extension(&self) -> &'static str {
        "tex"
    }

    fn render(&self, table: &ResultTable) -> Result<String, ReportError> {
        let mut out = String::from(
            "% Success rate in % with its 95% Wilson score interval; best method per scenario in bold (the oracle, a ground-truth reference, is not marked).\n",
        );
        if let Some(p) = table.protocol() {
            out += &format!("% {p}\n");
        }
        out += &format!(
            "\\begin{{tabular}}{{l{}}}\n\\toprule\nMethod",
            "c".repeat(table.scenarios().len())
        );
        for s in table.scenarios() {
            out += &format!(" & {}", latex_escape(s));
        }
        out += " \\\\\n\\midrule\n";
        for (p, planner) in table.planners().iter().enumerate() {
            out += &latex_escape(planner);
            for s in 0..table.scenarios().len() {
                let text = table.cell_text(p, s);
                if table.is_best(p, s) {
                    out += &format!(" & \\textbf{{{text}}}");
                } else {
                    out += &format!(" & {text}");
                }
            }
            out += " \\\\\n";
        }
        out += "\\bottomrule\n\\end{tabular}\n";
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::table::tests::sample_table;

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
    fn escaping() {
        assert_eq!(latex_escape("Block_Dense"), r"Block\_Dense");
        assert_eq!(latex_escape("10% & more"), r"10\% \& more");
        assert_eq!(latex_escape("$#{}"), r"\$\#\{\}");
        assert_eq!(
            latex_escape(r"a\b~c^d"),
            r"a\textbackslash{}b\textasciitilde{}c\textasciicircum{}d"
        );
        assert_eq!(latex_escape("[noSC]"), "{[}noSC{]}");
        assert_eq!(latex_escape("GSP+AS"), "GSP+AS");
    }
}
