//! Normal-constrained sampling on a (completed) occupancy grid, the sampler of the paper's
//! shape-completion-assisted system. The grid is any 32^3 occupancy grid with its frame
//! (the shape-completion network's thresholded output plugs in here).
//!
//! Surface voxels are occupied voxels with at least one empty 6-neighbour (outside the grid
//! counts as empty). A surface voxel's outward normal is the normalised sum of the unit
//! directions to its empty 26-neighbours (minus the occupancy gradient, central differences
//! folded into one 3x3x3 stencil). Per candidate: a surface voxel (uniform), the surface point
//! s = centre + n h / 2, an approach uniform (by area) in the cone of half-angle `max_angle`
//! (pi / 4 in the paper) about the inward normal -n, a roll uniform about the approach
//! (closing axis orthogonal to the approach), the TCP at s + a * delta with delta uniform in
//! `depth`, and the opening from the grid's occupied voxels between the pads.
//!
//! Removed as implausible (and redrawn, up to `max_attempts` in all): approaches with an
//! upward component larger than `max_upward` (the hand would come from under the object),
//! samples where nothing lies between the pads or the object is wider than the hand opens,
//! and, when `table_height` is set, samples whose hand dips below the table top at the grasp
//! or the pre-grasp ([`clears_table`]; the table is a known fixture, and the graph network
//! has no node for it).
use super::fit::{clears_table, grasp_rotation, opening_for, WidthFit};
use super::hand::HandGeometry;
use super::sampler_uniform::orthonormal_pair;
use super::{Candidates, Grasp, APPROACH_DISTANCE};
use crate::math::Pose;
use crate::rng;
use crate::voxel::{voxel_centre, voxel_from_index, OccupancyGrid, VOXEL_SIZE};
use nalgebra::{Point3, Translation3, Vector3};
use rand::Rng;
use serde::{Deserialize, Serialize};

/// Settings of [`NormalSampler`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NormalSamplerConfig {
    /// Candidates per target instance.
    pub k: usize,
    /// Largest angle between the approach and the inward surface normal, radians.
    pub max_angle: f64,
    /// Largest upward component (world z) of the approach direction; 0 = never from below.
    pub max_upward: f64,
    /// Range of the TCP's depth beyond the surface point along the approach, metres.
    pub depth: (f64, f64),
    /// Opening rule (a voxel's size is added to cover voxel centres vs faces).
    pub fit: WidthFit,
    /// Draws before giving up (fewer than `k` candidates come back then).
    pub max_attempts: usize,
    /// Table top height (world z); `None` keeps samples that go through the table.
    pub table_height: Option<f64>,
}

impl Default for NormalSamplerConfig {
    fn default() -> Self {
        NormalSamplerConfig { k: 100, max_angle: std::f64::consts::FRAC_PI_4, max_upward: 0.0, depth: (0.0, 0.03), fit: WidthFit::default(), max_attempts: 10_000, table_height: None }
    }
}

/// One candidate with the surface point and normal it was drawn from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalSample {
    /// The grasp.
    pub grasp: Grasp,
    /// Surface point, world frame.
    pub point: Point3<f64>,
    /// Outward unit surface normal, world frame.
    pub normal: Vector3<f64>,
}

/// Surface voxels of a grid with their outward normals (grid frame).
pub fn surface_normals(grid: &OccupancyGrid) -> Vec<(usize, Vector3<f64>)> {
    let mut out = Vec::new();
    for (i, &c) in grid.cells.iter().enumerate() {
        if c == 0 {
            continue;
        }
        let v = voxel_from_index(i);
        let vi = [v[0] as isize, v[1] as isize, v[2] as isize];
        let at = |d: [isize; 3]| grid.occupied([vi[0] + d[0], vi[1] + d[1], vi[2] + d[2]]);
        let faces = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];
        if faces.iter().all(|&d| at(d)) {
            continue;
        }
        let mut n = Vector3::zeros();
        for dx in -1..=1isize {
            for dy in -1..=1isize {
                for dz in -1..=1isize {
                    if (dx, dy, dz) != (0, 0, 0) && !at([dx, dy, dz]) {
                        n += Vector3::new(dx as f64, dy as f64, dz as f64).normalize();
                    }
                }
            }
        }
        if let Some(n) = n.try_normalize(1e-9) {
            out.push((i, n));
        }
    }
    out
}

/// The normal-constrained sampler.
#[derive(Clone, Debug)]
pub struct NormalSampler {
    /// Settings.
    pub config: NormalSamplerConfig,
    /// Hand geometry (pad slab for the opening).
    pub hand: HandGeometry,
}

impl NormalSampler {
    /// A sampler with the given settings and hand.
    pub fn new(config: NormalSamplerConfig, hand: HandGeometry) -> Self {
        NormalSampler { config, hand }
    }

    /// Candidates on the shape in `grid`, for `instance`.
    pub fn sample(&self, grid: &OccupancyGrid, instance: usize, seed: u64) -> Candidates {
        Candidates { instance, grasps: self.sample_with_normals(grid, seed).into_iter().map(|s| s.grasp).collect() }
    }

    /// Candidates with the surface points and normals they came from. Same seed, same output.
    pub fn sample_with_normals(&self, grid: &OccupancyGrid, seed: u64) -> Vec<NormalSample> {
        let cfg = &self.config;
        let surface = surface_normals(grid);
        if surface.is_empty() {
            return Vec::new();
        }
        let world_from_grid = &grid.world_from_grid;
        let occupied = grid.points_world();
        let fit = WidthFit { margin: cfg.fit.margin + VOXEL_SIZE, ..cfg.fit };
        let cos_max = cfg.max_angle.cos();
        let mut rng = rng::stream(seed);
        let mut out = Vec::with_capacity(cfg.k);
        let mut local = Vec::with_capacity(occupied.len());
        for _ in 0..cfg.max_attempts {
            if out.len() == cfg.k {
                break;
            }
            let (i, n_grid) = surface[rng.gen_range(0..surface.len())];
            let n = world_from_grid.rotation * n_grid;
            let s = world_from_grid * (voxel_centre(voxel_from_index(i)) + n_grid * (0.5 * VOXEL_SIZE));
            // Uniform on the spherical cap about the inward normal.
            let cos_t = rng.gen_range(cos_max..=1.0);
            let sin_t = (1.0 - cos_t * cos_t).max(0.0).sqrt();
            let phi = rng.gen_range(0.0..std::f64::consts::TAU);
            let (e1, e2) = orthonormal_pair(&-n);
            let approach = -n * cos_t + (e1 * phi.cos() + e2 * phi.sin()) * sin_t;
            let roll = rng.gen_range(0.0..std::f64::consts::TAU);
            let delta = rng.gen_range(cfg.depth.0..=cfg.depth.1);
            if approach.z > cfg.max_upward {
                continue;
            }
            let tcp = s + approach * delta;
            let pose = Pose::from_parts(Translation3::from(tcp.coords), grasp_rotation(&approach, roll));
            let tcp_from_world = pose.inverse();
            local.clear();
            local.extend(occupied.iter().map(|q| tcp_from_world * q));
            let Some(width) = opening_for(&local, &self.hand, &fit) else { continue };
            let grasp = Grasp { pose, width };
            if let Some(h) = cfg.table_height {
                if !clears_table(&self.hand, &grasp, h, APPROACH_DISTANCE) {
                    continue;
                }
            }
            out.push(NormalSample { grasp, point: s, normal: n });
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::voxel::{linear_index, GRID_N};
    use nalgebra::UnitQuaternion;

    /// A 5 x 3.75 x 5 cm box (8 x 6 x 8 voxels), world-aligned grid centred at (0.5, 0, 0.1).
    fn box_grid() -> OccupancyGrid {
        let frame = Pose::from_parts(Translation3::new(0.5, 0.0, 0.1), UnitQuaternion::identity());
        let mut g = OccupancyGrid::empty(frame);
        for x in 12..20 {
            for y in 13..19 {
                for z in 12..20 {
                    g.cells[linear_index([x, y, z])] = 1;
                }
            }
        }
        g
    }

    #[test]
    fn face_normals_of_a_box_are_axis_aligned() {
        let g = box_grid();
        let s = surface_normals(&g);
        // Surface = box minus its interior (6 x 4 x 6).
        assert_eq!(s.len(), 8 * 6 * 8 - 6 * 4 * 6);
        let top_centre = linear_index([15, 15, 19]);
        let n = s.iter().find(|(i, _)| *i == top_centre).unwrap().1;
        assert!((n - Vector3::z()).norm() < 1e-9);
        const { assert!(GRID_N == 32) };
    }

    #[test]
    fn approaches_within_the_cone_near_the_object_and_deterministic() {
        let g = box_grid();
        let sampler = NormalSampler::new(NormalSamplerConfig::default(), HandGeometry::default());
        let a = sampler.sample_with_normals(&g, 9);
        let b = sampler.sample_with_normals(&g, 9);
        let c = sampler.sample_with_normals(&g, 10);
        assert_eq!(a.len(), 100);
        assert_eq!(a, b);
        assert_ne!(a, c);
        let centre = Point3::new(0.5, 0.0, 0.1);
        for s in &a {
            let ang = s.grasp.approach().angle(&-s.normal);
            assert!(ang <= std::f64::consts::FRAC_PI_4 + 1e-9, "angle {ang}");
            assert!(s.grasp.approach().z <= 1e-12);
            assert!(s.grasp.width <= 0.08 && s.grasp.width > 0.0);
            // The TCP is within the box grown by the depth range.
            let d = s.grasp.position() - centre;
            assert!(d.x.abs() <= 0.025 + 0.03 + 1e-9 && d.y.abs() <= 0.01875 + 0.03 + 1e-9 && d.z.abs() <= 0.025 + 0.03 + 1e-9);
            // Closing axis orthogonal to the approach.
            assert!(s.grasp.closing_axis().dot(&s.grasp.approach()).abs() < 1e-12);
        }
    }

    #[test]
    fn table_filter_keeps_the_hand_above_the_table() {
        // The box grid sits 7.5 cm above the table top at z = 0 (its bottom at z = 0.075).
        let g = box_grid();
        let cfg = NormalSamplerConfig { table_height: Some(0.07), ..Default::default() };
        let hand = HandGeometry::default();
        let got = NormalSampler::new(cfg, hand.clone()).sample_with_normals(&g, 2);
        assert!(!got.is_empty());
        for s in &got {
            assert!(clears_table(&hand, &s.grasp, 0.07, APPROACH_DISTANCE));
        }
        let all = NormalSampler::new(NormalSamplerConfig::default(), hand.clone()).sample_with_normals(&g, 2);
        assert!(all.iter().any(|s| !clears_table(&hand, &s.grasp, 0.07, APPROACH_DISTANCE)), "the filter removes something");
    }

    #[test]
    fn openings_never_exceed_the_hand() {
        // A 15 cm cube: only grasps across edges and corners can fit; none may open too far.
        let mut g = OccupancyGrid::empty(Pose::identity());
        for x in 4..28 {
            for y in 4..28 {
                for z in 4..28 {
                    g.cells[linear_index([x, y, z])] = 1;
                }
            }
        }
        let cfg = NormalSamplerConfig { max_attempts: 2000, ..Default::default() };
        let got = NormalSampler::new(cfg, HandGeometry::default()).sample_with_normals(&g, 1);
        assert!(got.len() < 100, "most draws on a 15 cm cube are refused");
        assert!(got.iter().all(|s| s.grasp.width <= 0.08));
    }
}
