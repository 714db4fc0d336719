//! Small line plots as PNG (learning curves), with no font dependency: axis labels and
//! legends are drawn with [`super::raster`]'s built-in pixel font.
use super::raster::Canvas;
use anyhow::Result;
use std::path::Path;

/// One line of a panel.
pub struct Series<'a> {
    /// Legend text.
    pub label: &'a str,
    /// RGB colour.
    pub colour: [u8; 3],
    /// (x, y) points; non-finite y values are skipped.
    pub points: Vec<(f64, f64)>,
}

/// One panel: a title, a y range (None = from the data) and its lines.
pub struct Panel<'a> {
    /// Title drawn above the panel.
    pub title: &'a str,
    /// Fixed y range.
    pub y_range: Option<(f64, f64)>,
    /// Lines.
    pub series: Vec<Series<'a>>,
}

fn tick_label(v: f64) -> String {
    if v.abs() >= 100.0 {
        format!("{v:.0}")
    } else if v.abs() >= 10.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.3}")
    }
}

/// Draws the panels side by side, sharing the x axis label, and writes a PNG.
pub fn write_panels(path: &Path, x_label: &str, panels: &[Panel<'_>]) -> Result<()> {
    let (pw, ph) = (420usize, 300usize);
    let (left, top, right, bottom) = (70.0, 34.0, 12.0, 40.0);
    let mut cv = Canvas::new(pw * panels.len().max(1), ph, [255; 3]);
    let grey = [200, 200, 200];
    let black = [0, 0, 0];
    for (p, panel) in panels.iter().enumerate() {
        let ox = (p * pw) as f64;
        let pts: Vec<&(f64, f64)> = panel.series.iter().flat_map(|s| s.points.iter()).filter(|q| q.1.is_finite()).collect();
        let (xmin, xmax) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, q| (a.0.min(q.0), a.1.max(q.0)));
        let (mut ymin, mut ymax) = panel.y_range.unwrap_or_else(|| pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, q| (a.0.min(q.1), a.1.max(q.1))));
        if !ymin.is_finite() {
            (ymin, ymax) = (0.0, 1.0);
        }
        if ymax - ymin < 1e-9 {
            (ymin, ymax) = (ymin - 0.5, ymax + 0.5);
        }
        let (xmin, xmax) = if xmin.is_finite() && xmax > xmin { (xmin, xmax) } else { (0.0, 1.0) };
        let (x0, x1, y0, y1) = (ox + left, ox + pw as f64 - right, top, ph as f64 - bottom);
        let sx = |x: f64| x0 + (x - xmin) / (xmax - xmin) * (x1 - x0);
        let sy = |y: f64| y1 - (y - ymin) / (ymax - ymin) * (y1 - y0);
        for k in 0..=4 {
            let y = ymin + (ymax - ymin) * k as f64 / 4.0;
            cv.line((x0, sy(y)), (x1, sy(y)), grey);
            cv.text(ox as i64 + 4, sy(y) as i64 - 5, &tick_label(y), black);
            let x = xmin + (xmax - xmin) * k as f64 / 4.0;
            let label = if xmax - xmin >= 4.0 { format!("{x:.0}") } else { tick_label(x) };
            let width = 8 * label.len() as i64;
            cv.text((sx(x) as i64 - width / 2).min((ox + pw as f64) as i64 - width - 2), y1 as i64 + 6, &label, black);
        }
        cv.line((x0, y0), (x0, y1), black);
        cv.line((x0, y1), (x1, y1), black);
        cv.text(x0 as i64, 6, panel.title, black);
        cv.text(((x0 + x1) / 2.0) as i64 - 20, ph as i64 - 14, x_label, black);
        for (k, s) in panel.series.iter().enumerate() {
            let pts: Vec<(f64, f64)> = s.points.iter().filter(|q| q.1.is_finite()).map(|&(x, y)| (sx(x), sy(y))).collect();
            for w in pts.windows(2) {
                cv.line(w[0], w[1], s.colour);
            }
            for &(x, y) in &pts {
                for d in -2..=2 {
                    cv.put(x as i64 + d, y as i64, s.colour);
                    cv.put(x as i64, y as i64 + d, s.colour);
                }
            }
            let ly = 20 + 12 * k as i64;
            cv.line((x1 - 150.0, ly as f64 + 4.0), (x1 - 135.0, ly as f64 + 4.0), s.colour);
            cv.text(x1 as i64 - 130, ly, s.label, s.colour);
        }
    }
    geometry::imaging::write_rgb(path, cv.w, cv.h, &cv.rgb)
}
