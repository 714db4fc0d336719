//! A chart as a list of marks (rectangles, lines, text) laid out once in pixel coordinates,
//! then written as SVG (text in the viewer's sans-serif font) or rasterised to PNG (text in
//! [`super::raster`]'s pixel font), so both files show the same chart.
use super::raster::{text_width, Canvas};
use anyhow::Result;
use std::fmt::Write as _;
use std::path::Path;

/// Where a text's x coordinate sits on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Anchor {
    /// At its left end.
    Start,
    /// At its middle.
    Middle,
    /// At its right end.
    End,
}

/// One mark; coordinates in pixels, x right, y down.
#[derive(Clone, Debug, PartialEq)]
pub enum Mark {
    /// A filled rectangle from (x, y), top-left, of size (w, h).
    Rect {
        /// Left.
        x: f64,
        /// Top.
        y: f64,
        /// Width.
        w: f64,
        /// Height.
        h: f64,
        /// RGB.
        fill: [u8; 3],
    },
    /// A straight line.
    Line {
        /// One end.
        from: (f64, f64),
        /// The other.
        to: (f64, f64),
        /// RGB.
        colour: [u8; 3],
    },
    /// One line of text whose vertical middle is at y.
    Text {
        /// Anchor x.
        x: f64,
        /// Middle y.
        y: f64,
        /// The text.
        text: String,
        /// RGB.
        colour: [u8; 3],
        /// Which point of the text x is.
        anchor: Anchor,
    },
}

/// A white canvas and its marks, drawn in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// Width, pixels.
    pub width: usize,
    /// Height, pixels.
    pub height: usize,
    /// The marks.
    pub marks: Vec<Mark>,
}

fn hex(c: [u8; 3]) -> String {
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// Text escaped for XML.
pub fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

impl Figure {
    /// The figure as a standalone SVG document.
    pub fn svg(&self) -> String {
        let (w, h) = (self.width, self.height);
        let mut s = format!("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"{w}\" height=\"{h}\" fill=\"#ffffff\"/>\n");
        for m in &self.marks {
            let _ = match m {
                Mark::Rect { x, y, w, h, fill } => writeln!(s, "<rect x=\"{x:.1}\" y=\"{y:.1}\" width=\"{w:.1}\" height=\"{h:.1}\" fill=\"{}\"/>", hex(*fill)),
                Mark::Line { from, to, colour } => {
                    writeln!(s, "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{}\" stroke-width=\"1.5\"/>", from.0, from.1, to.0, to.1, hex(*colour))
                }
                Mark::Text { x, y, text, colour, anchor } => {
                    let a = match anchor {
                        Anchor::Start => "start",
                        Anchor::Middle => "middle",
                        Anchor::End => "end",
                    };
                    writeln!(s, "<text x=\"{x:.1}\" y=\"{y:.1}\" dominant-baseline=\"middle\" text-anchor=\"{a}\" fill=\"{}\">{}</text>", hex(*colour), xml_escape(text))
                }
            };
        }
        s.push_str("</svg>\n");
        s
    }

    /// The figure rasterised: (width, height, RGB8).
    pub fn raster(&self) -> (usize, usize, Vec<u8>) {
        let mut cv = Canvas::new(self.width, self.height, [255; 3]);
        for m in &self.marks {
            match m {
                Mark::Rect { x, y, w, h, fill } => cv.fill((*x, *y), (x + w, y + h), *fill),
                Mark::Line { from, to, colour } => cv.line(*from, *to, *colour),
                Mark::Text { x, y, text, colour, anchor } => {
                    let tw = text_width(text);
                    let left = match anchor {
                        Anchor::Start => x.round() as i64,
                        Anchor::Middle => x.round() as i64 - tw / 2,
                        Anchor::End => x.round() as i64 - tw,
                    };
                    cv.text(left, y.round() as i64 - 5, text, *colour);
                }
            }
        }
        (cv.w, cv.h, cv.rgb)
    }

    /// Writes `stem`.svg and `stem`.png into `dir`; returns both paths.
    pub fn write(&self, dir: &Path, stem: &str) -> Result<[std::path::PathBuf; 2]> {
        let (svg, png) = (dir.join(format!("{stem}.svg")), dir.join(format!("{stem}.png")));
        super::write_atomic(&svg, self.svg().as_bytes())?;
        let (w, h, rgb) = self.raster();
        geometry::imaging::write_rgb(&png, w, h, &rgb)?;
        Ok([svg, png])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn svg_and_raster_draw_the_same_marks() {
        let f = Figure {
            width: 40,
            height: 30,
            marks: vec![
                Mark::Rect { x: 5.0, y: 10.0, w: 10.0, h: 20.0, fill: [200, 0, 0] },
                Mark::Line { from: (0.0, 2.0), to: (39.0, 2.0), colour: [0, 0, 200] },
                Mark::Text { x: 39.0, y: 20.0, text: "a<b".into(), colour: [0, 0, 0], anchor: Anchor::End },
            ],
        };
        let svg = f.svg();
        assert!(svg.contains("<rect x=\"5.0\" y=\"10.0\" width=\"10.0\" height=\"20.0\" fill=\"#c80000\"/>"), "{svg}");
        assert!(svg.contains("text-anchor=\"end\"") && svg.contains(">a&lt;b</text>"), "{svg}");
        let (w, h, rgb) = f.raster();
        let px = |x: usize, y: usize| &rgb[3 * (y * w + x)..3 * (y * w + x) + 3];
        assert_eq!((w, h), (40, 30));
        assert_eq!(px(10, 20), [200, 0, 0]);
        assert_eq!(px(20, 2), [0, 0, 200]);
        // Right-anchored text ends at x = 39: ink just left of it, none right of the rectangle's top.
        assert!((15..39).any(|x| px(x, 17) == [0, 0, 0]));
        assert_eq!(px(30, 5), [255, 255, 255]);
    }
}
