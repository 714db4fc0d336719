//! Drawing into RGB8 pixel buffers with no font dependency: points, thick lines, filled
//! rectangles, pasted images, and text in a built-in 3x5 pixel font (drawn 2x: 8 pixels a
//! character, 10 high) covering digits, lower-case letters and a few symbols (upper case is
//! drawn as lower case). Shared by the line plots, the bar charts and the report's pictures.

/// 3x5 glyphs, rows top to bottom, bit 2 = left column.
fn glyph(c: char) -> [u8; 5] {
    match c.to_ascii_lowercase() {
        '0' => [7, 5, 5, 5, 7],
        '1' => [2, 6, 2, 2, 7],
        '2' => [7, 1, 7, 4, 7],
        '3' => [7, 1, 3, 1, 7],
        '4' => [5, 5, 7, 1, 1],
        '5' => [7, 4, 7, 1, 7],
        '6' => [7, 4, 7, 5, 7],
        '7' => [7, 1, 1, 2, 2],
        '8' => [7, 5, 7, 5, 7],
        '9' => [7, 5, 7, 1, 7],
        '.' => [0, 0, 0, 0, 2],
        '-' => [0, 0, 7, 0, 0],
        '_' => [0, 0, 0, 0, 7],
        '/' => [1, 1, 2, 4, 4],
        '(' => [2, 4, 4, 4, 2],
        ')' => [2, 1, 1, 1, 2],
        ':' => [0, 2, 0, 2, 0],
        '%' => [5, 1, 2, 4, 5],
        '+' => [0, 2, 7, 2, 0],
        ',' => [0, 0, 0, 2, 4],
        '[' => [6, 4, 4, 4, 6],
        ']' => [3, 1, 1, 1, 3],
        '=' => [0, 7, 0, 7, 0],
        '<' => [1, 2, 4, 2, 1],
        '>' => [4, 2, 1, 2, 4],
        'a' => [2, 5, 7, 5, 5],
        'b' => [6, 5, 6, 5, 6],
        'c' => [3, 4, 4, 4, 3],
        'd' => [6, 5, 5, 5, 6],
        'e' => [7, 4, 6, 4, 7],
        'f' => [7, 4, 6, 4, 4],
        'g' => [3, 4, 5, 5, 3],
        'h' => [5, 5, 7, 5, 5],
        'i' => [7, 2, 2, 2, 7],
        'j' => [1, 1, 1, 5, 2],
        'k' => [5, 5, 6, 5, 5],
        'l' => [4, 4, 4, 4, 7],
        'm' => [5, 7, 7, 5, 5],
        'n' => [6, 5, 5, 5, 5],
        'o' => [2, 5, 5, 5, 2],
        'p' => [6, 5, 6, 4, 4],
        'q' => [2, 5, 5, 6, 3],
        'r' => [6, 5, 6, 5, 5],
        's' => [3, 4, 2, 1, 6],
        't' => [7, 2, 2, 2, 2],
        'u' => [5, 5, 5, 5, 7],
        'v' => [5, 5, 5, 5, 2],
        'w' => [5, 5, 7, 7, 5],
        'x' => [5, 5, 2, 5, 5],
        'y' => [5, 5, 2, 2, 2],
        'z' => [7, 1, 2, 4, 7],
        _ => [0; 5],
    }
}

/// An RGB8 image to draw on, row-major.
pub(crate) struct Canvas {
    pub(crate) w: usize,
    pub(crate) h: usize,
    pub(crate) rgb: Vec<u8>,
}

impl Canvas {
    /// A `w` x `h` canvas filled with `background`.
    pub(crate) fn new(w: usize, h: usize, background: [u8; 3]) -> Canvas {
        Canvas { w, h, rgb: background.repeat(w * h) }
    }

    /// Wraps an existing RGB8 image.
    pub(crate) fn from_rgb(w: usize, h: usize, rgb: Vec<u8>) -> Canvas {
        assert_eq!(rgb.len(), 3 * w * h);
        Canvas { w, h, rgb }
    }

    pub(crate) fn put(&mut self, x: i64, y: i64, c: [u8; 3]) {
        if x >= 0 && y >= 0 && (x as usize) < self.w && (y as usize) < self.h {
            let i = 3 * (y as usize * self.w + x as usize);
            self.rgb[i..i + 3].copy_from_slice(&c);
        }
    }

    /// A line two pixels thick.
    pub(crate) fn line(&mut self, (x0, y0): (f64, f64), (x1, y1): (f64, f64), c: [u8; 3]) {
        let n = ((x1 - x0).abs().max((y1 - y0).abs()).ceil() as usize).max(1);
        for k in 0..=n {
            let t = k as f64 / n as f64;
            let (x, y) = ((x0 + (x1 - x0) * t).round() as i64, (y0 + (y1 - y0) * t).round() as i64);
            self.put(x, y, c);
            self.put(x, y + 1, c);
        }
    }

    /// Text at (x, y) top-left, glyphs scaled 2x.
    pub(crate) fn text(&mut self, x: i64, y: i64, s: &str, c: [u8; 3]) {
        self.text_scaled(x, y, s, c, 2);
    }

    /// Text at (x, y) top-left, each glyph pixel drawn as a `scale` x `scale` square (4 *
    /// `scale` pixels a character, 5 * `scale` high).
    pub(crate) fn text_scaled(&mut self, x: i64, y: i64, s: &str, c: [u8; 3], scale: i64) {
        for (k, ch) in s.chars().enumerate() {
            let g = glyph(ch);
            for (row, bits) in g.iter().enumerate() {
                for col in 0..3 {
                    if bits & (4 >> col) != 0 {
                        for dy in 0..scale {
                            for dx in 0..scale {
                                self.put(x + 4 * scale * k as i64 + scale * col + dx, y + scale * row as i64 + dy, c);
                            }
                        }
                    }
                }
            }
        }
    }

    /// The filled rectangle [x0, x1) x [y0, y1), clipped.
    pub(crate) fn fill(&mut self, (x0, y0): (f64, f64), (x1, y1): (f64, f64), c: [u8; 3]) {
        for y in y0.round() as i64..y1.round() as i64 {
            for x in x0.round() as i64..x1.round() as i64 {
                self.put(x, y, c);
            }
        }
    }

    /// Pastes an RGB8 image with its top-left corner at (x, y), clipped.
    pub(crate) fn paste(&mut self, x: i64, y: i64, w: usize, h: usize, rgb: &[u8]) {
        for v in 0..h {
            for u in 0..w {
                let i = 3 * (v * w + u);
                self.put(x + u as i64, y + v as i64, [rgb[i], rgb[i + 1], rgb[i + 2]]);
            }
        }
    }
}

/// Width in pixels of `s` as [`Canvas::text`] draws it.
pub(crate) fn text_width(s: &str) -> i64 {
    8 * s.chars().count() as i64
}
