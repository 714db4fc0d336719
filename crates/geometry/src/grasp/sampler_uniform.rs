//! The GSP sampler (Lou et al. 2020): uniform random grasps on the target's partial cloud.
//!
//! Per candidate: a point p of the cloud (uniform over points); a direction d uniform on the
//! hemisphere about the chosen axis (area-uniform: cos of the polar angle uniform in [0, 1]),
//! and the approach a = -d, so the hand comes from that hemisphere; a roll uniform in
//! [0, 2 pi) about the approach; the TCP at p + a * delta with delta uniform in `depth`
//! (p ends up between the pads, `delta` deep); the opening from the cloud's extent across the
//! closing axis ([`opening_for`]) and `max_width` where that finds nothing or too much (this
//! sampler keeps such samples: judging them is the scorer's and collision check's job).
//! With `table_height` set, samples whose hand dips below the table top are redrawn
//! (up to 100 k draws); off by default, as in GSP.
use super::fit::{clears_table, grasp_rotation, opening_for, WidthFit};
use super::hand::HandGeometry;
use super::{Candidates, Grasp, APPROACH_DISTANCE};
use crate::math::Pose;
use crate::observation::Observation;
use crate::rng;
use nalgebra::{Point3, Translation3, Vector3};
use rand::Rng;
use serde::{Deserialize, Serialize};

/// Which hemisphere the hand comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Hemisphere {
    /// Above the table: about the world +z axis (the table normal). The default: grasps from
    /// below the table top are never reachable.
    TableNormal,
    /// Towards the camera: about the unit vector from the sampled point to the camera centre
    /// (the side of the object that was seen).
    TowardCamera,
}

/// Settings of [`UniformSampler`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct UniformSamplerConfig {
    /// Candidates per target instance.
    pub k: usize,
    /// Hemisphere of approach directions.
    pub hemisphere: Hemisphere,
    /// Range of the TCP's depth beyond the sampled point along the approach, metres.
    pub depth: (f64, f64),
    /// Opening rule.
    pub fit: WidthFit,
    /// Table top height (world z); `None` keeps samples that go through the table.
    pub table_height: Option<f64>,
}

impl Default for UniformSamplerConfig {
    fn default() -> Self {
        UniformSamplerConfig { k: 100, hemisphere: Hemisphere::TableNormal, depth: (0.0, 0.03), fit: WidthFit::default(), table_height: None }
    }
}

/// The uniform (GSP) sampler.
#[derive(Clone, Debug)]
pub struct UniformSampler {
    /// Settings.
    pub config: UniformSamplerConfig,
    /// Hand geometry (pad slab for the opening).
    pub hand: HandGeometry,
}

impl UniformSampler {
    /// A sampler with the given settings and hand.
    pub fn new(config: UniformSamplerConfig, hand: HandGeometry) -> Self {
        UniformSampler { config, hand }
    }

    /// Candidates on an instance of the observation (empty if it is not visible).
    pub fn sample(&self, obs: &Observation, instance: usize, seed: u64) -> Candidates {
        let camera = Point3::from(obs.world_from_camera.translation.vector);
        let points = obs.cloud(instance).map(|c| &c.points[..]).unwrap_or(&[]);
        Candidates { instance, grasps: self.sample_cloud(points, camera, seed) }
    }

    /// Candidates on a world-frame cloud seen from `camera` (its optical centre, world frame).
    /// The same seed gives the same candidates.
    pub fn sample_cloud(&self, points: &[Point3<f64>], camera: Point3<f64>, seed: u64) -> Vec<Grasp> {
        if points.is_empty() {
            return Vec::new();
        }
        let mut rng = rng::stream(seed);
        let cfg = &self.config;
        let mut local = Vec::with_capacity(points.len());
        let mut out = Vec::with_capacity(cfg.k);
        for _ in 0..cfg.k * 100 {
            if out.len() == cfg.k {
                break;
            }
            let g = {
                let p = points[rng.gen_range(0..points.len())];
                let axis = match cfg.hemisphere {
                    Hemisphere::TableNormal => Vector3::z(),
                    Hemisphere::TowardCamera => (camera - p).try_normalize(1e-9).unwrap_or(Vector3::z()),
                };
                let d = uniform_hemisphere(&mut rng, &axis);
                let approach = -d;
                let roll = rng.gen_range(0.0..std::f64::consts::TAU);
                let delta = rng.gen_range(cfg.depth.0..=cfg.depth.1);
                let tcp = p + approach * delta;
                let pose = Pose::from_parts(Translation3::from(tcp.coords), grasp_rotation(&approach, roll));
                let tcp_from_world = pose.inverse();
                local.clear();
                local.extend(points.iter().map(|q| tcp_from_world * q));
                let width = opening_for(&local, &self.hand, &cfg.fit).unwrap_or(cfg.fit.max_width);
                Grasp { pose, width }
            };
            if let Some(h) = cfg.table_height {
                if !clears_table(&self.hand, &g, h, APPROACH_DISTANCE) {
                    continue;
                }
            }
            out.push(g);
        }
        out
    }
}

/// A unit vector uniform (by area) on the hemisphere about `axis`.
pub fn uniform_hemisphere(rng: &mut impl Rng, axis: &Vector3<f64>) -> Vector3<f64> {
    let cos_t: f64 = rng.gen_range(0.0..=1.0);
    let sin_t = (1.0 - cos_t * cos_t).max(0.0).sqrt();
    let phi = rng.gen_range(0.0..std::f64::consts::TAU);
    let (e1, e2) = orthonormal_pair(axis);
    axis * cos_t + (e1 * phi.cos() + e2 * phi.sin()) * sin_t
}

/// Two unit vectors orthogonal to `axis` and to each other.
pub fn orthonormal_pair(axis: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let a = axis.normalize();
    let hint = if a.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() };
    let e1 = (hint - a * a.dot(&hint)).normalize();
    (e1, a.cross(&e1))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn block() -> Vec<Point3<f64>> {
        // Top and front faces of a 4 cm block on the table at (0.5, 0, 0..0.04).
        let mut v = Vec::new();
        for i in 0..=20 {
            for j in 0..=20 {
                let (a, b) = (i as f64 * 0.002 - 0.02, j as f64 * 0.002 - 0.02);
                v.push(Point3::new(0.5 + a, b, 0.04));
                v.push(Point3::new(0.52, a, 0.02 + b));
            }
        }
        v
    }

    #[test]
    fn deterministic_per_seed_and_within_the_hemisphere() {
        let s = UniformSampler::new(UniformSamplerConfig::default(), HandGeometry::default());
        let cam = Point3::new(1.05, 0.0, 0.62);
        let pts = block();
        let a = s.sample_cloud(&pts, cam, 11);
        let b = s.sample_cloud(&pts, cam, 11);
        let c = s.sample_cloud(&pts, cam, 12);
        assert_eq!(a.len(), 100);
        assert_eq!(a, b);
        assert_ne!(a, c);
        for g in &a {
            assert!(g.approach().z <= 1e-12, "hand comes from above the table");
            assert!(g.width > 0.0 && g.width <= 0.08);
            // TCP within `depth` of some cloud point, along the approach.
            let d = pts.iter().map(|p| (p - g.position()).norm()).fold(f64::MAX, f64::min);
            assert!(d <= 0.03 + 1e-9);
        }
        let cfg = UniformSamplerConfig { hemisphere: Hemisphere::TowardCamera, ..Default::default() };
        let s = UniformSampler::new(cfg, HandGeometry::default());
        for g in s.sample_cloud(&pts, cam, 3) {
            // The hand sits on the camera's side of the grasp point.
            assert!(g.approach().dot(&(cam - g.position())) <= 1e-9, "approach from the camera side");
        }
    }

    #[test]
    fn table_filter() {
        let hand = HandGeometry::default();
        let cfg = UniformSamplerConfig { table_height: Some(0.0), ..Default::default() };
        let got = UniformSampler::new(cfg, hand.clone()).sample_cloud(&block(), Point3::new(1.05, 0.0, 0.62), 8);
        assert_eq!(got.len(), 100);
        assert!(got.iter().all(|g| clears_table(&hand, g, 0.0, APPROACH_DISTANCE)));
    }

    #[test]
    fn top_grasps_fit_the_block() {
        let s = UniformSampler::new(UniformSamplerConfig { k: 400, ..Default::default() }, HandGeometry::default());
        let g = s.sample_cloud(&block(), Point3::new(1.05, 0.0, 0.62), 5);
        // Near-vertical grasps through the top face: the opening covers the 4 cm block.
        let vertical: Vec<_> = g.iter().filter(|g| g.approach().z < -0.99).collect();
        assert!(!vertical.is_empty());
        assert!(vertical.iter().all(|g| g.width >= 0.01));
    }
}
