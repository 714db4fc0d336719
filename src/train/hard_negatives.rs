//! Hard negatives for the 6gn evaluator, as 6-DoF GraspNet trains its evaluator (Mousavian
//! et al. 2019, Sec. 3.3): perturbed copies of successful grasps that the geometry alone
//! shows to fail, so the evaluator learns how sharply success falls off around a good grasp
//! (without them its refinement walked grasps off the objects).
//!
//! A perturbed copy is kept, labelled 0, when on the target's cloud (the points the network
//! sees, in the object frame) either
//! - **it collides**: a cloud point lies inside a finger pad or the palm of the hand open at
//!   its widest ([`crate::grasp::HandGeometry`] in the TCP frame), or
//! - **it holds nothing**: fewer than [`HardNegativeConfig::min_points_between`] points lie in
//!   the slab between the pads.
//!
//! Other copies are dropped (they might succeed). The perturbations are seeded per positive,
//! so the same data and seed give the same negatives.
use super::items::CloudExample;
use super::sixdof::GraspItem;
use crate::grasp::hand::HandGeometry;
use crate::rng;
use nalgebra::{Rotation3, Vector3};
use rand_distr::{Distribution, Normal};

/// How hard negatives are drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HardNegativeConfig {
    /// Perturbed copies tried per successful grasp.
    pub per_positive: usize,
    /// Standard deviation of the translation, per axis, metres.
    pub translation_sigma: f64,
    /// Standard deviation of the rotation vector, per axis, radians.
    pub rotation_sigma: f64,
    /// A copy with fewer cloud points than this between the pads holds nothing.
    pub min_points_between: usize,
    /// The hand's opening, metres (the Panda's widest).
    pub width: f64,
}

impl Default for HardNegativeConfig {
    fn default() -> Self {
        Self { per_positive: 0, translation_sigma: 0.02, rotation_sigma: 0.35, min_points_between: 5, width: 0.08 }
    }
}

/// Why a perturbed copy is a negative.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// A cloud point inside a hand part.
    Collides,
    /// Too few cloud points between the pads.
    Empty,
    /// Neither: it might succeed (dropped).
    Plausible,
}

/// The hand at `width` as boxes in the TCP frame (centre, half extents); the mount's
/// cylinder as its bounding box.
fn hand_boxes(hand: &HandGeometry, width: f64) -> Vec<(Vector3<f64>, Vector3<f64>)> {
    hand.parts_tcp(width).into_iter().map(|(c, shape)| (c, shape.half_extents())).collect()
}

/// What the cloud says of a grasp with rotation `r` (world-from-TCP, rows) and translation
/// `t` (object frame).
pub fn judge(points: &[[f32; 3]], r: &[[f32; 3]; 3], t: &[f32; 3], hand: &HandGeometry, cfg: &HardNegativeConfig) -> Verdict {
    let boxes = hand_boxes(hand, cfg.width);
    let (z0, z1) = hand.pad_z_range_tcp();
    let half_x = hand.pad_half_x();
    let mut between = 0;
    for p in points {
        let d = [(p[0] - t[0]) as f64, (p[1] - t[1]) as f64, (p[2] - t[2]) as f64];
        // q = R^T d: the point in the TCP frame.
        let q = Vector3::from_fn(|j, _| (0..3).map(|i| r[i][j] as f64 * d[i]).sum::<f64>());
        if boxes.iter().any(|(c, h)| (0..3).all(|k| (q[k] - c[k]).abs() < h[k])) {
            return Verdict::Collides;
        }
        if q.x.abs() < half_x && q.y.abs() < cfg.width / 2.0 && q.z > z0 && q.z < z1 {
            between += 1;
        }
    }
    if between < cfg.min_points_between {
        Verdict::Empty
    } else {
        Verdict::Plausible
    }
}

/// Hard negatives of the successful `items` (on `clouds`), `cfg.per_positive` tries each.
pub fn hard_negatives(items: &[GraspItem], clouds: &[CloudExample], hand: &HandGeometry, cfg: &HardNegativeConfig, seed: u64) -> Vec<GraspItem> {
    let (nt, nr) = (Normal::new(0.0, cfg.translation_sigma).expect("a finite sigma"), Normal::new(0.0, cfg.rotation_sigma).expect("a finite sigma"));
    let mut out = Vec::new();
    for (i, g) in items.iter().enumerate().filter(|(_, g)| g.label == 1) {
        let mut s = rng::stream(rng::derive_index(rng::derive(seed, "hard-negatives"), i as u64));
        let r0 = Rotation3::from_matrix_unchecked(nalgebra::Matrix3::from_fn(|a, b| g.rotation[a][b] as f64));
        for _ in 0..cfg.per_positive {
            let dt: [f64; 3] = std::array::from_fn(|_| nt.sample(&mut s));
            let w = Vector3::from_fn(|_, _| nr.sample(&mut s));
            // The rotation perturbed about the TCP's own axes.
            let r = r0 * Rotation3::new(w);
            let rotation: [[f32; 3]; 3] = std::array::from_fn(|a| std::array::from_fn(|b| r[(a, b)] as f32));
            let translation: [f32; 3] = std::array::from_fn(|k| g.translation[k] + dt[k] as f32);
            if judge(&clouds[g.cloud].points, &rotation, &translation, hand, cfg) != Verdict::Plausible {
                out.push(GraspItem { rotation, translation, label: 0, ..g.clone() });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const IDENTITY: [[f32; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

    /// A 4 cm cube of points centred on the origin (2 mm grid on its surface and inside).
    fn cube_cloud() -> Vec<[f32; 3]> {
        let mut out = Vec::new();
        for i in 0..=20 {
            for j in 0..=20 {
                for k in 0..=20 {
                    out.push([-0.02 + 0.002 * i as f32, -0.02 + 0.002 * j as f32, -0.02 + 0.002 * k as f32]);
                }
            }
        }
        out
    }

    #[test]
    fn a_centred_grasp_is_plausible_a_shifted_one_collides_or_holds_nothing() {
        let (hand, cfg) = (HandGeometry::default(), HardNegativeConfig::default());
        let cloud = cube_cloud();
        // The cube's centre mid-pad in the TCP frame (identity rotation: the approach is +z):
        // it sits between the pads (40 mm < 80 mm opening) and short of the palm.
        let (z0, z1) = hand.pad_z_range_tcp();
        let centre_z = -((z0 + z1) / 2.0) as f32;
        assert_eq!(judge(&cloud, &IDENTITY, &[0.0, 0.0, centre_z], &hand, &cfg), Verdict::Plausible);
        // 6 cm to the side along the opening axis: a pad runs through the cube.
        assert_eq!(judge(&cloud, &IDENTITY, &[0.0, 0.04, centre_z], &hand, &cfg), Verdict::Collides);
        // Stopped 8 cm short (the cube beyond the finger tips): nothing between the pads.
        assert_eq!(judge(&cloud, &IDENTITY, &[0.0, 0.0, centre_z - 0.08], &hand, &cfg), Verdict::Empty);
        // Pushed 5 cm further along the approach: the palm is in the cube.
        assert_eq!(judge(&cloud, &IDENTITY, &[0.0, 0.0, centre_z + 0.05], &hand, &cfg), Verdict::Collides);
    }

    #[test]
    fn negatives_are_seeded_labelled_zero_and_only_from_positives() {
        let (hand, cfg) = (HandGeometry::default(), HardNegativeConfig { per_positive: 8, ..Default::default() });
        let clouds = vec![CloudExample { arrangement: 4, instance: 0, mean: [0.0; 3], points: cube_cloud() }];
        let (z0, z1) = hand.pad_z_range_tcp();
        let good = GraspItem { arrangement: 4, cloud: 0, rotation: IDENTITY, translation: [0.0, 0.0, -((z0 + z1) / 2.0) as f32], label: 1 };
        let bad = GraspItem { label: 0, ..good.clone() };
        let a = hard_negatives(&[good.clone(), bad.clone()], &clouds, &hand, &cfg, 3);
        assert_eq!(a, hard_negatives(&[good.clone(), bad], &clouds, &hand, &cfg, 3));
        assert_ne!(a, hard_negatives(std::slice::from_ref(&good), &clouds, &hand, &cfg, 4));
        assert!(!a.is_empty() && a.len() <= 8, "{} of 8", a.len());
        for n in &a {
            assert_eq!((n.label, n.arrangement, n.cloud), (0, 4, 0));
            assert_ne!(judge(&clouds[0].points, &n.rotation, &n.translation, &hand, &cfg), Verdict::Plausible);
        }
    }
}
