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
