//! The success chart: per scenario a group of bars, one per planner measured there, its
//! height the success rate and its whisker the 95% Wilson interval (the table's interval,
//! [`super::stats::wilson_interval`]); a legend of planner colours on the right.
use super::figure::{Anchor, Figure, Mark};
use super::raster::text_width;
use super::table::ResultTable;

/// Planner colours, in table row order (Tableau 10; repeats past ten planners).
pub const PALETTE: [[u8; 3]; 10] = [[31, 119, 180], [255, 127, 14], [44, 160, 44], [214, 39, 40], [148, 103, 189], [140, 86, 75], [227, 119, 194], [127, 127, 127], [188, 189, 34], [23, 190, 207]];

const BAR: f64 = 14.0;
const GROUP_GAP: f64 = 24.0;
const LEFT: f64 = 56.0;
const TOP: f64 = 36.0;
const PLOT_H: f64 = 260.0;
const BOTTOM: f64 = 40.0;
const CAPTION: &str = "success, with 95% wilson intervals";

/// The grouped bar chart of `table`'s success rates.
pub fn success_bars(table: &ResultTable, title: &str) -> Figure {
    let (black, grey) = ([0, 0, 0], [210, 210, 210]);
    let groups: Vec<Vec<usize>> = (0..table.scenarios().len()).map(|s| (0..table.planners().len()).filter(|&p| table.cell(p, s).is_some_and(|r| r.trials > 0)).collect()).collect();
    // A group is as wide as its bars or its label, whichever is wider; the axis caption fits.
    let group_w: Vec<f64> = groups.iter().zip(table.scenarios()).map(|(g, name)| (g.len().max(1) as f64 * BAR).max(text_width(name) as f64 + 4.0)).collect();
    let plot_w: f64 = (group_w.iter().map(|w| w + GROUP_GAP).sum::<f64>() + GROUP_GAP).max(text_width(CAPTION) as f64 + 8.0);
    let legend_h = 20.0 * table.planners().len() as f64 + TOP;
    let legend_w = 40.0 + table.planners().iter().map(|p| text_width(p)).max().unwrap_or(0) as f64;
    let width = (LEFT + plot_w + legend_w).ceil() as usize;
    let height = (TOP + PLOT_H + BOTTOM).max(legend_h).ceil() as usize;
    let (x0, y0, y1) = (LEFT, TOP, TOP + PLOT_H);
    let y_of = |pct: f64| y1 - pct.clamp(0.0, 100.0) / 100.0 * PLOT_H;
    let mut marks = vec![Mark::Text { x: LEFT, y: 14.0, text: title.to_string(), colour: black, anchor: Anchor::Start }];
    for pct in (0..=100).step_by(20) {
        let y = y_of(pct as f64);
        marks.push(Mark::Line { from: (x0, y), to: (x0 + plot_w, y), colour: grey });
        marks.push(Mark::Text { x: x0 - 6.0, y, text: format!("{pct}%"), colour: black, anchor: Anchor::End });
    }
    let mut x = x0 + GROUP_GAP;
    for (s, group) in groups.iter().enumerate() {
        let first = x + (group_w[s] - group.len() as f64 * BAR) / 2.0;
        for (k, &p) in group.iter().enumerate() {
            let Some(row) = table.cell(p, s) else { continue };
            let (bx, colour) = (first + k as f64 * BAR, PALETTE[p % PALETTE.len()]);
            let top = y_of(row.success_pct);
            marks.push(Mark::Rect { x: bx + 1.0, y: top, w: BAR - 2.0, h: y1 - top, fill: colour });
            let (cx, lo, hi) = (bx + BAR / 2.0, y_of(row.ci95_low), y_of(row.ci95_high));
            marks.push(Mark::Line { from: (cx, lo), to: (cx, hi), colour: black });
            for y in [lo, hi] {
                marks.push(Mark::Line { from: (cx - 3.0, y), to: (cx + 3.0, y), colour: black });
            }
        }
        marks.push(Mark::Text { x: x + group_w[s] / 2.0, y: y1 + 14.0, text: table.scenarios()[s].clone(), colour: black, anchor: Anchor::Middle });
        x += group_w[s] + GROUP_GAP;
    }
    marks.push(Mark::Line { from: (x0, y0), to: (x0, y1), colour: black });
    marks.push(Mark::Line { from: (x0, y1), to: (x0 + plot_w, y1), colour: black });
    marks.push(Mark::Text { x: x0 + plot_w / 2.0, y: y1 + 32.0, text: CAPTION.into(), colour: [90, 90, 90], anchor: Anchor::Middle });
    let lx = x0 + plot_w + 16.0;
    for (p, name) in table.planners().iter().enumerate() {
        let y = TOP + 20.0 * p as f64;
        marks.push(Mark::Rect { x: lx, y: y - 6.0, w: 12.0, h: 12.0, fill: PALETTE[p % PALETTE.len()] });
        marks.push(Mark::Text { x: lx + 18.0, y, text: name.clone(), colour: black, anchor: Anchor::Start });
    }
    Figure { width, height, marks }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::SummaryRow;

    #[test]
    fn bars_follow_the_rates_and_whiskers_the_intervals() {
        let t = ResultTable::from_rows([
            SummaryRow::from_counts("block-dense", "g2n2", 101, 101, 1.0),
            SummaryRow::from_counts("block-dense", "random", 29, 101, 1.0),
            SummaryRow::from_counts("novel-single", "random", 0, 101, 1.0),
        ])
        .unwrap();
        let f = success_bars(&t, "success");
        let bars: Vec<(f64, f64, [u8; 3])> = f
            .marks
            .iter()
            .filter_map(|m| match m {
                Mark::Rect { y, h, fill, .. } if (y + h - (TOP + PLOT_H)).abs() < 1e-9 => Some((*y, *h, *fill)),
                _ => None,
            })
            .collect();
        // Three bars standing on the axis (the planners' legend colours), heights as the rates.
        assert_eq!(bars.len(), 3, "{bars:?}");
        assert_eq!((bars[0].2, bars[1].2, bars[2].2), (PALETTE[0], PALETTE[1], PALETTE[1]));
        assert!((bars[0].1 - PLOT_H).abs() < 1e-9 && (bars[1].1 - PLOT_H * 29.0 / 101.0).abs() < 1e-9 && bars[2].1.abs() < 1e-9);
        // The random bar's whisker spans its Wilson interval.
        let row = t.cell(1, 0).unwrap();
        let whisker = f.marks.iter().any(|m| matches!(m, Mark::Line { from, to, .. } if from.0 == to.0 && (from.1 - (TOP + PLOT_H * (1.0 - row.ci95_low / 100.0))).abs() < 1e-9 && (to.1 - (TOP + PLOT_H * (1.0 - row.ci95_high / 100.0))).abs() < 1e-9));
        assert!(whisker);
        assert!(f.svg().contains(">novel-single</text>"));
    }
}
