//! The report page: one static HTML file (relative links, no network, no framework) with the
//! success table, the charts, the scenario strip and a gallery per (planner, scenario) cell.
//! A few lines of inline script count the images that loaded (`data-images-ok` on `<body>`),
//! so a headless browser can check the page. Only text here; the pictures are made elsewhere.
use super::figure::xml_escape;
use super::pictures::{outcome_colour, TARGET_OUTLINE};
use super::table::ResultTable;
use geometry::outcome::Outcome;
use std::fmt::Write as _;

/// One trial shown in a gallery.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// Trial index.
    pub trial: u64,
    /// Trial seed.
    pub seed: u64,
    /// Outcome.
    pub outcome: Outcome,
    /// Planner score of the executed grasp.
    pub score: Option<f64>,
    /// Mean bystander displacement, mm.
    pub disturb_mean_mm: Option<f64>,
    /// Largest bystander displacement, mm.
    pub disturb_max_mm: Option<f64>,
    /// Bystanders moved more than 1 cm.
    pub disturb_moved: Option<usize>,
    /// The picture, relative to the page.
    pub image: Option<String>,
    /// Why there is no picture, or what else to know.
    pub note: Option<String>,
}

/// One cell's gallery.
#[derive(Clone, Debug, PartialEq)]
pub struct Gallery {
    /// Planner.
    pub planner: String,
    /// Scenario.
    pub scenario: String,
    /// The run folder, as given.
    pub run_dir: String,
    /// Trials in trials.csv.
    pub trials: usize,
    /// Trials per outcome (outcomes with none left out).
    pub outcomes: Vec<(Outcome, usize)>,
    /// The trials shown: failures first.
    pub entries: Vec<Entry>,
    /// Clean successes and co-lifts among the trials; None when the run did not record them.
    pub clean: Option<(usize, usize)>,
    /// Where the run came from: the commit that made it, who adopted it, its weights.
    pub provenance: Option<String>,
    /// Why the gallery is empty or partial.
    pub note: Option<String>,
}

impl Gallery {
    /// The page anchor of the gallery.
    pub fn anchor(&self) -> String {
        anchor(&self.planner, &self.scenario)
    }
}

fn anchor(planner: &str, scenario: &str) -> String {
    let clean = |s: &str| s.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' { c } else { '_' }).collect::<String>();
    format!("cell-{}-{}", clean(planner), clean(scenario))
}

/// What the page shows.
pub struct Page<'a> {
    /// Heading.
    pub title: &'a str,
    /// A line under it (where the runs came from).
    pub subtitle: &'a str,
    /// The success table.
    pub table: &'a ResultTable,
    /// The chart's file stem relative to the page (`STEM.svg` shown, `STEM.png` linked).
    pub chart: Option<&'a str>,
    /// The scenario strip, relative to the page.
    pub strip: Option<&'a str>,
    /// The galleries, in page order.
    pub galleries: &'a [Gallery],
}

const STYLE: &str = "body{font-family:system-ui,sans-serif;margin:1.5em;color:#222;max-width:1600px}\
table.success{border-collapse:collapse;margin:1em 0}\
table.success th,table.success td{border:1px solid #ccc;padding:4px 8px;text-align:center}\
table.success th{background:#f3f3f3}td.best{font-weight:bold}\
td small{color:#666}td small.clean{font-weight:normal}a{color:#1f5fa8}\
img.chart,img.strip{max-width:100%;border:1px solid #ddd}\
.gallery{display:grid;grid-template-columns:repeat(auto-fill,minmax(260px,1fr));gap:10px}\
figure{margin:0;border:1px solid #ddd;padding:4px;background:#fafafa}\
figure img{width:100%;display:block}figcaption{font-size:13px;line-height:1.35}\
.swatch{display:inline-block;width:11px;height:11px;border:1px solid #888;margin:0 3px 0 10px;vertical-align:-1px}\
.note{color:#8a5a00}";

/// Counts the images that decoded once the page has loaded.
const SCRIPT: &str = "window.addEventListener('load',function(){var n=0,a=document.images;\
for(var i=0;i<a.length;i++){if(a[i].complete&&a[i].naturalWidth>0){n++;}}\
document.body.setAttribute('data-images-ok',String(n));\
document.body.setAttribute('data-images-total',String(a.length));});";

fn swatch(c: [u8; 3]) -> String {
    format!("<span class=\"swatch\" style=\"background:#{:02x}{:02x}{:02x}\"></span>", c[0], c[1], c[2])
}

fn mm(x: Option<f64>) -> String {
    x.map(|v| format!("{v:.1}")).unwrap_or_else(|| "-".into())
}

/// The page's HTML.
pub fn page(p: &Page<'_>) -> String {
    let e = xml_escape;
    let mut s = String::new();
    let _ = write!(
        s,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<h1>{}</h1>\n<p>{}</p>\n",
        e(p.title),
        e(p.title),
        e(p.subtitle)
    );
    s.push_str(&success_table(p.table, p.galleries));
    if let Some(stem) = p.chart {
        let _ = write!(s, "<h2>Success per scenario</h2>\n<p><img class=\"chart\" src=\"{0}.svg\" alt=\"success per scenario and planner, 95% Wilson intervals\"></p>\n<p><a href=\"{0}.png\">PNG</a> · <a href=\"{0}.svg\">SVG</a></p>\n", e(stem));
    }
    if let Some(strip) = p.strip {
        let _ = write!(s, "<h2>Scenarios</h2>\n<p>Trial 0 of each scenario, as the planner's camera saw it.</p>\n<p><img class=\"strip\" src=\"{}\" alt=\"one scene per scenario\"></p>\n", e(strip));
    }
    if !p.galleries.is_empty() {
        s.push_str("<h2>Trials</h2>\n<p>The executed grasp's hand outline, coloured by outcome:");
        for o in Outcome::ALL {
            let _ = write!(s, "{}{}", swatch(outcome_colour(o)), o.name());
        }
        let _ = writeln!(
            s,
            "; targets are outlined in white{}. Failures first. Disturbance: mean / largest displacement of the other objects, mm, and how many moved over 1 cm.</p>",
            swatch(TARGET_OUTLINE)
        );
    }
    for g in p.galleries {
        s.push_str(&gallery(g));
    }
    let _ = write!(s, "<script>{SCRIPT}</script>\n</body>\n</html>\n");
    s
}

fn success_table(t: &ResultTable, galleries: &[Gallery]) -> String {
    let e = xml_escape;
    let protocol = t.protocol().map(|p| format!("<br><small>{}</small>", e(p))).unwrap_or_default();
    let notes: String = t.notes().iter().map(|n| format!("<br><small class=\"note\">Note: {}</small>", e(n))).collect();
    // Both figures per cell: the page has room for a second line, and a cell's clean success
    // reads best beside its success.
    let clean_words = if t.has_clean() {
        "; under it, clean success (no other object lifted 5 cm or more or moved over 10 cm), % [95% Wilson interval] (clean successes / trials), and the trials where another object came up with the lift; clean - where the run did not record it"
    } else {
        ""
    };
    let mut s = format!("<table class=\"success\" id=\"success\">\n<caption>Success, % [95% Wilson interval] (successes / trials){clean_words}; best method per scenario in bold (the oracle, a ground-truth reference, is not marked){protocol}{notes}</caption>\n<tr><th>planner</th>");
    for sc in t.scenarios() {
        let _ = write!(s, "<th>{}</th>", e(sc));
    }
    s.push_str("</tr>\n");
    for (pi, planner) in t.planners().iter().enumerate() {
        let _ = write!(s, "<tr><th>{}</th>", e(planner));
        for (si, sc) in t.scenarios().iter().enumerate() {
            let text = e(&t.cell_text(pi, si));
            let count = t.cell(pi, si).map(|r| format!(" <small>({}/{})</small>", r.successes, r.trials)).unwrap_or_default();
            let linked = if galleries.iter().any(|g| &g.planner == planner && &g.scenario == sc) { format!("<a href=\"#{}\">{text}</a>", anchor(planner, sc)) } else { text };
            let class = if t.is_best(pi, si) { " class=\"best\"" } else { "" };
            let clean = if t.has_clean() { clean_line(t, pi, si) } else { String::new() };
            let _ = write!(s, "<td{class}>{linked}{count}{clean}</td>");
        }
        s.push_str("</tr>\n");
    }
    s.push_str("</table>\n");
    s
}

/// A cell's clean success under its success: rate, interval, counts and co-lifts.
fn clean_line(t: &ResultTable, pi: usize, si: usize) -> String {
    let Some(row) = t.cell(pi, si) else { return String::new() };
    let text = xml_escape(&t.clean_text(pi, si));
    let text = if t.is_best_clean(pi, si) { format!("<b>{text}</b>") } else { text };
    match (row.clean_successes, row.co_lifted) {
        (Some(c), co) => {
            let co = co.map_or_else(|| "-".to_string(), |n| n.to_string());
            format!("<br><small class=\"clean\">clean {text} ({c}/{}), co-lifted {co}</small>", row.trials)
        }
        (None, _) => "<br><small class=\"clean\">clean -</small>".to_string(),
    }
}

fn gallery(g: &Gallery) -> String {
    let e = xml_escape;
    let mut s = format!("<section class=\"cell\" id=\"{}\">\n<h3>{} on {}</h3>\n<p>{} trials in {}:", g.anchor(), e(&g.planner), e(&g.scenario), g.trials, e(&g.run_dir));
    for (o, n) in &g.outcomes {
        let _ = write!(s, " {} {n};", o.name());
    }
    if s.ends_with(';') {
        s.pop();
    }
    if let Some((clean, co)) = g.clean {
        let _ = write!(s, "; clean successes {clean}, co-lifted {co}");
    }
    let _ = writeln!(s, ". Showing {} of them.</p>", g.entries.len());
    if let Some(p) = &g.provenance {
        let _ = writeln!(s, "<p><small>{}</small></p>", e(p));
    }
    if let Some(n) = &g.note {
        let _ = writeln!(s, "<p class=\"note\">{}</p>", e(n));
    }
    s.push_str("<div class=\"gallery\">\n");
    for t in &g.entries {
        s.push_str("<figure>");
        if let Some(img) = &t.image {
            let _ = write!(s, "<img src=\"{}\" alt=\"trial {} ({})\">", e(img), t.trial, t.outcome);
        }
        let score = t.score.map(|v| format!("{v:.3}")).unwrap_or_else(|| "-".into());
        let moved = t.disturb_moved.map(|m| m.to_string()).unwrap_or_else(|| "-".into());
        let _ = write!(
            s,
            "<figcaption>{}<b>trial {}</b> {} · score {score}<br>disturbance {} / {} mm, {moved} moved<br><small>seed {}</small>",
            swatch(outcome_colour(t.outcome)),
            t.trial,
            t.outcome,
            mm(t.disturb_mean_mm),
            mm(t.disturb_max_mm),
            t.seed
        );
        if let Some(n) = &t.note {
            let _ = write!(s, "<br><span class=\"note\">{}</span>", e(n));
        }
        s.push_str("</figcaption></figure>\n");
    }
    s.push_str("</div>\n</section>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::SummaryRow;

    #[test]
    fn the_page_links_cells_to_galleries_and_escapes_names() {
        let t = ResultTable::from_rows([SummaryRow::from_counts("block-normal", "random", 1, 2, 1.0), SummaryRow::from_counts("block-normal", "a<b", 2, 2, 1.0)]).unwrap();
        let entry = Entry {
            trial: 1,
            seed: 9,
            outcome: Outcome::Empty,
            score: Some(0.5),
            disturb_mean_mm: Some(1.5),
            disturb_max_mm: Some(3.0),
            disturb_moved: Some(0),
            image: Some("cells/random/block-normal/trial_0001.png".into()),
            note: None,
        };
        let g = Gallery {
            planner: "random".into(),
            scenario: "block-normal".into(),
            run_dir: "runs/random/block-normal".into(),
            trials: 2,
            outcomes: vec![(Outcome::Success, 1), (Outcome::Empty, 1)],
            entries: vec![entry],
            clean: None,
            provenance: None,
            note: None,
        };
        let html = page(&Page { title: "Report", subtitle: "two runs", table: &t, chart: Some("plots/success"), strip: Some("scenes/strip.png"), galleries: std::slice::from_ref(&g) });
        assert!(html.contains("<td><a href=\"#cell-random-block-normal\">50.0 [9.5, 90.5]</a> <small>(1/2)</small></td>"), "{html}");
        assert!(html.contains("<tr><th>a&lt;b</th><td class=\"best\">100.0"), "{html}");
        assert!(html.contains("<section class=\"cell\" id=\"cell-random-block-normal\">"));
        assert!(html.contains("2 trials in runs/random/block-normal: success 1; empty 1. Showing 1 of them."), "{html}");
        assert!(html.contains("<img src=\"cells/random/block-normal/trial_0001.png\""));
        assert!(html.contains("disturbance 1.5 / 3.0 mm, 0 moved"), "{html}");
        assert!(html.contains("<img class=\"chart\" src=\"plots/success.svg\"") && html.contains("data-images-ok"));
        assert!(!html.contains("http://") && !html.contains("https://"), "no network");
        assert!(!html.contains("class=\"clean\"") && !html.contains("clean success"), "runs without clean success add nothing about it");
        // With clean success: a second line per cell, `-` where the run did not record it.
        let t = ResultTable::from_rows([SummaryRow::from_counts("block-normal", "random", 1, 2, 1.0).with_clean(Some(1), Some(0)), SummaryRow::from_counts("block-normal", "a<b", 2, 2, 1.0)])
            .unwrap()
            .with_note("mixed <weights>".into());
        let g = Gallery { clean: Some((1, 0)), provenance: Some("made by commit abc".into()), ..g };
        let html = page(&Page { title: "Report", subtitle: "two runs", table: &t, chart: None, strip: None, galleries: &[g] });
        assert!(html.contains("<small>(1/2)</small><br><small class=\"clean\">clean 50.0 [9.5, 90.5] (1/2), co-lifted 0</small></td>"), "{html}");
        assert!(html.contains("<small>(2/2)</small><br><small class=\"clean\">clean -</small></td>"), "{html}");
        assert!(html.contains("Note: mixed &lt;weights&gt;") && html.contains("under it, clean success"), "{html}");
        assert!(html.contains("empty 1; clean successes 1, co-lifted 0. Showing 1 of them.</p>\n<p><small>made by commit abc</small></p>"), "{html}");
    }
}
