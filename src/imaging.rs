//! PNG output for people and tools: 8-bit RGB, 16-bit depth in millimetres, 16-bit instance
//! masks (value = instance id + 1, 0 = no object), and a false-colour mask for looking at.
use anyhow::{Context, Result};
use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

fn write_png(path: &Path, width: usize, height: usize, color: png::ColorType, depth: png::BitDepth, bytes: &[u8]) -> Result<()> {
    let file = File::create(path).with_context(|| format!("creating {}", path.display()))?;
    let mut enc = png::Encoder::new(BufWriter::new(file), width as u32, height as u32);
    enc.set_color(color);
    enc.set_depth(depth);
    let mut w = enc.write_header().with_context(|| format!("writing {}", path.display()))?;
    w.write_image_data(bytes).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// Writes an RGB8 image.
pub fn write_rgb(path: &Path, width: usize, height: usize, rgb: &[u8]) -> Result<()> {
    write_png(path, width, height, png::ColorType::Rgb, png::BitDepth::Eight, rgb)
}

/// Writes depth (metres) as 16-bit millimetres (0 = no return; saturates at 65.535 m).
pub fn write_depth_mm(path: &Path, width: usize, height: usize, depth: &[f32]) -> Result<()> {
    let bytes: Vec<u8> = depth.iter().flat_map(|&z| ((z as f64 * 1000.0).round().clamp(0.0, 65535.0) as u16).to_be_bytes()).collect();
    write_png(path, width, height, png::ColorType::Grayscale, png::BitDepth::Sixteen, &bytes)
}

/// Writes an instance mask as 16-bit values id + 1 (0 where no object).
pub fn write_mask(path: &Path, width: usize, height: usize, mask: &[i32]) -> Result<()> {
    let bytes: Vec<u8> = mask.iter().flat_map(|&m| ((m + 1).clamp(0, 65535) as u16).to_be_bytes()).collect();
    write_png(path, width, height, png::ColorType::Grayscale, png::BitDepth::Sixteen, &bytes)
}

/// A distinct colour per instance id (golden-ratio hue walk), black for none.
pub fn mask_colours(mask: &[i32]) -> Vec<u8> {
    mask.iter()
        .flat_map(|&m| {
            if m < 0 {
                return [0u8, 0, 0];
            }
            let h = (m as f64 * 0.618_033_988_75).fract() * 6.0;
            let x = 1.0 - (h % 2.0 - 1.0).abs();
            let (r, g, b) = match h as u32 {
                0 => (1.0, x, 0.0),
                1 => (x, 1.0, 0.0),
                2 => (0.0, 1.0, x),
                3 => (0.0, x, 1.0),
                4 => (x, 0.0, 1.0),
                _ => (1.0, 0.0, x),
            };
            [(55.0 + 200.0 * r) as u8, (55.0 + 200.0 * g) as u8, (55.0 + 200.0 * b) as u8]
        })
        .collect()
}

/// Draws a line segment into an RGB8 image (clipped at the borders).
pub fn draw_line(rgb: &mut [u8], width: usize, height: usize, a: (f64, f64), b: (f64, f64), colour: [u8; 3]) {
    let n = ((b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil() as usize).clamp(1, 4 * (width + height));
    for k in 0..=n {
        let t = k as f64 / n as f64;
        let (x, y) = (a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
        if x >= 0.0 && y >= 0.0 && (x as usize) < width && (y as usize) < height {
            let i = 3 * (y as usize * width + x as usize);
            rgb[i..i + 3].copy_from_slice(&colour);
        }
    }
}

/// Tiles the 32 slices (along the grid's z) of up to a few label grids into one RGB image:
/// 8 slices per row, each voxel `scale` pixels, label k > 0 in colour k (mask colours).
pub fn grid_slices(labels: &[u8], n: usize, scale: usize) -> (usize, usize, Vec<u8>) {
    let cols = 8;
    let rows = n.div_ceil(cols);
    let gap = 2;
    let (w, h) = (cols * (n * scale + gap), rows * (n * scale + gap));
    let mut img = vec![30u8; 3 * w * h];
    for z in 0..n {
        let (ox, oy) = ((z % cols) * (n * scale + gap), (z / cols) * (n * scale + gap));
        for x in 0..n {
            for y in 0..n {
                let l = labels[(x * n + y) * n + z];
                let c = if l == 0 { [0u8, 0, 0] } else if l == 1 { [255, 255, 255] } else { let v = mask_colours(&[l as i32]); [v[0], v[1], v[2]] };
                for dy in 0..scale {
                    for dx in 0..scale {
                        // Image x = grid x, image y = grid y.
                        let i = 3 * ((oy + y * scale + dy) * w + ox + x * scale + dx);
                        img[i..i + 3].copy_from_slice(&c);
                    }
                }
            }
        }
    }
    (w, h, img)
}
