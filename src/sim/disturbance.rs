//! How far a grasp moved the objects it was not meant to move: every object except the one
//! aimed at and the one held at the end, from its settled pose to its pose at the end of the
//! hold. Objects that were off the table after settling are left out (they are not part of
//! the clutter). Target-driven grasping in clutter is judged by what it knocks over too.
use crate::math::Pose;

/// Objects displaced more than this count as moved, m.
pub const MOVED_THRESHOLD: f64 = 0.01;

/// Displacement of the bystanders of one grasp.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disturbance {
    /// Mean displacement of the bystanders' centres, m (0 when there are none).
    pub mean: f64,
    /// Largest displacement, m.
    pub max: f64,
    /// Bystanders displaced more than [`MOVED_THRESHOLD`].
    pub moved: usize,
}

/// The disturbance between `before` and `after` (object poses by instance), leaving out the
/// instances in `exclude`.
pub fn disturbance(before: &[Pose], after: &[Pose], exclude: &[usize]) -> Disturbance {
    let d: Vec<f64> = before
        .iter()
        .zip(after)
        .enumerate()
        .filter(|(i, _)| !exclude.contains(i))
        .map(|(_, (a, b))| (b.translation.vector - a.translation.vector).norm())
        .collect();
    Disturbance {
        mean: if d.is_empty() { 0.0 } else { d.iter().sum::<f64>() / d.len() as f64 },
        max: d.iter().copied().fold(0.0, f64::max),
        moved: d.iter().filter(|&&x| x > MOVED_THRESHOLD).count(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::pose_from_pos_quat;

    #[test]
    fn counts_only_the_bystanders() {
        let p = |x: f64| pose_from_pos_quat([x, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0]);
        let before = [p(0.0), p(0.0), p(0.0), p(0.0)];
        let after = [p(0.3), p(0.005), p(0.02), p(0.0)];
        let d = disturbance(&before, &after, &[0]);
        assert!((d.mean - 0.025 / 3.0).abs() < 1e-12 && (d.max - 0.02).abs() < 1e-12 && d.moved == 1, "{d:?}");
        assert_eq!(disturbance(&before, &after, &[0, 1, 2, 3]), Disturbance { mean: 0.0, max: 0.0, moved: 0 });
    }
}
