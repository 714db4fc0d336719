//! Depth-noise models applied to a rendered z-depth image, in place, from the image's seeded
//! stream (so a noisy image is as reproducible as a clean one). Pixels without a return (0)
//! stay without one. Two models:
//! - [`D415Noise`]: Gaussian with a depth-squared standard deviation plus dropout at depth
//!   edges, like an Intel RealSense D415 at close range;
//! - [`GigaNoise`]: the Dex-Net model that GIGA and VGN train and test with: the whole image
//!   scaled by one Gamma-distributed factor, plus spatially correlated Gaussian noise.
use rand::Rng;
use rand_distr::{Distribution, Gamma, Normal, StandardNormal};
use serde::{Deserialize, Serialize};

/// A depth-noise model, recorded in run.json with its parameters under `model`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "lowercase")]
pub enum DepthNoise {
    /// The D415-like model.
    D415(D415Noise),
    /// The Dex-Net / GIGA model.
    Giga(GigaNoise),
}

/// The names [`DepthNoise::by_name`] takes, "none" first.
pub const NOISE_NAMES: [&str; 3] = ["none", "d415", "giga"];

/// A noise-model name outside [`NOISE_NAMES`].
#[derive(Debug, thiserror::Error)]
#[error("unknown noise model '{0}'; expected none, d415 or giga")]
pub struct UnknownNoise(pub String);

impl DepthNoise {
    /// The model of a name in [`NOISE_NAMES`] with its default parameters (None for "none").
    pub fn by_name(name: &str) -> Result<Option<DepthNoise>, UnknownNoise> {
        match name {
            "none" => Ok(None),
            "d415" => Ok(Some(DepthNoise::D415(D415Noise::default()))),
            "giga" => Ok(Some(DepthNoise::Giga(GigaNoise::default()))),
            other => Err(UnknownNoise(other.to_string())),
        }
    }

    /// Applies the model to a row-major `width` x `height` depth image.
    pub fn apply<R: Rng>(&self, depth: &mut [f32], width: usize, height: usize, rng: &mut R) {
        match self {
            DepthNoise::D415(n) => n.apply(depth, width, height, rng),
            DepthNoise::Giga(n) => n.apply(depth, width, height, rng),
        }
    }
}

/// Gaussian depth noise whose standard deviation grows with z^2 (structured-light sensors'
/// error does), plus dropout of pixels at depth edges.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct D415Noise {
    /// Standard deviation at 1 m, metres (sigma(z) = sigma_at_1m * z^2).
    pub sigma_at_1m: f64,
    /// Depth jump to a 4-neighbour that marks an edge pixel, metres.
    pub edge_jump: f64,
    /// Probability that an edge pixel returns no depth.
    pub edge_dropout: f64,
}

impl Default for D415Noise {
    fn default() -> Self {
        // About 1.5 mm at the workspace's 0.8 m range, like a D415 at close range.
        D415Noise { sigma_at_1m: 0.0025, edge_jump: 0.01, edge_dropout: 0.5 }
    }
}

impl D415Noise {
    /// Gaussian noise plus edge dropout, in place.
    pub fn apply<R: Rng>(&self, depth: &mut [f32], width: usize, height: usize, rng: &mut R) {
        let clean = depth.to_vec();
        let unit = Normal::new(0.0, 1.0).expect("valid normal");
        for v in 0..height {
            for u in 0..width {
                let i = v * width + u;
                let z = clean[i];
                if z <= 0.0 {
                    continue;
                }
                let mut edge = false;
                for (du, dv) in [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)] {
                    let (uu, vv) = (u as i64 + du, v as i64 + dv);
                    if uu < 0 || vv < 0 || uu >= width as i64 || vv >= height as i64 {
                        continue;
                    }
                    let zn = clean[vv as usize * width + uu as usize];
                    if zn <= 0.0 || (zn - z).abs() as f64 > self.edge_jump {
                        edge = true;
                    }
                }
                if edge && rng.gen::<f64>() < self.edge_dropout {
                    depth[i] = 0.0;
                    continue;
                }
                let sigma = self.sigma_at_1m * (z as f64).powi(2);
                depth[i] = (z as f64 + sigma * unit.sample(rng)).max(0.0) as f32;
            }
        }
    }
}

/// The Dex-Net noise model (Mahler et al., RSS 2017; used by VGN and GIGA): depth times
/// alpha ~ Gamma(shape k, scale theta), one alpha per image (mean k * theta = 1, standard
/// deviation sqrt(k) * theta), plus a Gaussian-process-like field: i.i.d. N(0, sigma) on a
/// coarse grid of nodes every `grid_step` pixels, bilinearly interpolated to every pixel.
///
/// Dex-Net resizes its coarse field (bicubic), which shrinks the variance between nodes. We
/// divide each pixel's interpolated value by the root of its weights' sum of squares, so every
/// pixel's noise is N(0, sigma) exactly; pixels within a cell are strongly correlated, pixels
/// two cells or more apart share no node and are independent.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GigaNoise {
    /// Gamma shape k.
    pub gamma_shape: f64,
    /// Gamma scale theta.
    pub gamma_scale: f64,
    /// Standard deviation of the correlated noise, metres.
    pub sigma: f64,
    /// Spacing of the coarse grid's nodes, pixels.
    pub grid_step: usize,
}

impl Default for GigaNoise {
    fn default() -> Self {
        GigaNoise { gamma_shape: 1000.0, gamma_scale: 0.001, sigma: 0.005, grid_step: 8 }
    }
}

impl GigaNoise {
    /// The image's multiplicative factor alpha (drawn first, so it is the same whatever the
    /// resolution).
    pub fn draw_alpha<R: Rng>(&self, rng: &mut R) -> f64 {
        Gamma::new(self.gamma_shape, self.gamma_scale).expect("positive Gamma parameters").sample(rng)
    }

    /// The correlated field, metres per pixel, row-major `width` x `height`.
    pub fn draw_field<R: Rng>(&self, width: usize, height: usize, rng: &mut R) -> Vec<f64> {
        let step = self.grid_step.max(1);
        // Nodes at pixel multiples of `step`, one past the last pixel so every cell has four.
        let (nu, nv) = ((width.max(1) - 1) / step + 2, (height.max(1) - 1) / step + 2);
        let nodes: Vec<f64> = (0..nu * nv)
            .map(|_| {
                let z: f64 = StandardNormal.sample(rng);
                self.sigma * z
            })
            .collect();
        let mut field = Vec::with_capacity(width * height);
        for v in 0..height {
            let (cv, tv) = (v / step, (v % step) as f64 / step as f64);
            for u in 0..width {
                let (cu, tu) = (u / step, (u % step) as f64 / step as f64);
                let w = [(1.0 - tu) * (1.0 - tv), tu * (1.0 - tv), (1.0 - tu) * tv, tu * tv];
                let n = [nodes[cv * nu + cu], nodes[cv * nu + cu + 1], nodes[(cv + 1) * nu + cu], nodes[(cv + 1) * nu + cu + 1]];
                let value: f64 = w.iter().zip(n).map(|(w, n)| w * n).sum();
                field.push(value / w.iter().map(|w| w * w).sum::<f64>().sqrt());
            }
        }
        field
    }

    /// depth * alpha + field, in place.
    pub fn apply<R: Rng>(&self, depth: &mut [f32], width: usize, height: usize, rng: &mut R) {
        let alpha = self.draw_alpha(rng);
        let field = self.draw_field(width, height, rng);
        for (z, e) in depth.iter_mut().zip(field) {
            if *z > 0.0 {
                *z = (*z as f64 * alpha + e).max(0.0) as f32;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mean_std(x: &[f64]) -> (f64, f64) {
        let m = x.iter().sum::<f64>() / x.len() as f64;
        (m, (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / x.len() as f64).sqrt())
    }

    /// Correlation of the field at pixel pairs `du` columns apart, pooled over many images.
    fn correlation(noise: &GigaNoise, du: usize) -> f64 {
        let (w, h) = (64, 48);
        let mut rng = geometry::rng::stream(11);
        let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
        for _ in 0..200 {
            let f = noise.draw_field(w, h, &mut rng);
            for v in 0..h {
                for u in 0..w - du {
                    let (a, b) = (f[v * w + u], f[v * w + u + du]);
                    (sxy, sxx, syy) = (sxy + a * b, sxx + a * a, syy + b * b);
                }
            }
        }
        sxy / (sxx * syy).sqrt()
    }

    #[test]
    fn giga_alpha_has_mean_one_and_std_0_0316() {
        let noise = GigaNoise::default();
        let mut rng = geometry::rng::stream(3);
        let alphas: Vec<f64> = (0..20_000).map(|_| noise.draw_alpha(&mut rng)).collect();
        let (m, s) = mean_std(&alphas);
        // Standard errors: 0.0316 / sqrt(20000) = 2.2e-4 for the mean, about 1.6e-4 for the std.
        assert!((m - 1.0).abs() < 1e-3, "mean {m}");
        assert!((s - 1000f64.sqrt() * 0.001).abs() < 1e-3, "std {s}");
    }

    #[test]
    fn giga_field_has_sigma_5mm_and_is_correlated_only_nearby() {
        let noise = GigaNoise::default();
        let mut rng = geometry::rng::stream(5);
        let all: Vec<f64> = (0..50).flat_map(|_| noise.draw_field(64, 48, &mut rng)).collect();
        let (m, s) = mean_std(&all);
        assert!(m.abs() < 3e-4 && (s - 0.005).abs() < 2.5e-4, "mean {m}, std {s}");
        let (near, mid, far) = (correlation(&noise, 1), correlation(&noise, 4), correlation(&noise, 16));
        assert!(near > 0.9, "neighbours: {near}");
        assert!(mid > 0.3 && mid < near, "half a cell apart: {mid}");
        assert!(far.abs() < 0.03, "two cells apart: {far}");
    }

    #[test]
    fn giga_noise_is_seeded_keeps_holes_and_scales_depth() {
        let noise = GigaNoise::default();
        let clean: Vec<f32> = (0..40 * 30).map(|i| if i % 7 == 0 { 0.0 } else { 0.8 }).collect();
        let noisy = |seed| {
            let mut d = clean.clone();
            DepthNoise::Giga(noise).apply(&mut d, 40, 30, &mut geometry::rng::stream(seed));
            d
        };
        assert_eq!(noisy(1), noisy(1));
        assert_ne!(noisy(1), noisy(2));
        let d = noisy(1);
        assert!(d.iter().zip(&clean).all(|(n, c)| (*c == 0.0) == (*n == 0.0)), "holes must stay holes");
        // Without the field, depth changes by exactly the image's one alpha.
        let flat = GigaNoise { sigma: 0.0, ..noise };
        let mut d = clean.clone();
        flat.apply(&mut d, 40, 30, &mut geometry::rng::stream(1));
        let alpha = flat.draw_alpha(&mut geometry::rng::stream(1));
        assert!(d.iter().zip(&clean).all(|(n, c)| (*n as f64 - *c as f64 * alpha).abs() < 1e-6));
    }

    #[test]
    fn names_choose_models() {
        assert_eq!(DepthNoise::by_name("none").unwrap(), None);
        assert!(matches!(DepthNoise::by_name("d415").unwrap(), Some(DepthNoise::D415(_))));
        assert!(matches!(DepthNoise::by_name("giga").unwrap(), Some(DepthNoise::Giga(_))));
        assert!(DepthNoise::by_name("kinect").unwrap_err().to_string().contains("none, d415 or giga"));
        let json = serde_json::to_value(DepthNoise::Giga(GigaNoise::default())).unwrap();
        assert_eq!(json["model"], "giga");
        assert_eq!(json["gamma_shape"], 1000.0);
        assert_eq!(serde_json::to_value(DepthNoise::D415(D415Noise::default())).unwrap()["model"], "d415");
    }
}
