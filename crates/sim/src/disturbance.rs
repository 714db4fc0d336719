//! How far a grasp moved the objects it was not meant to move: every object except the one
//! aimed at and the one held at the end, from its settled pose to its pose at the end of the
//! hold. Objects that were off the table after settling are left out (they are not part of
//! the clutter). Target-driven grasping in clutter is judged by what it knocks over too.
use geometry::math::Pose;

/// Objects displaced more than this count as moved, m.
pub const MOVED_THRESHOLD: f64 = 0.01;

/// A success is clean only if no object but the held one moved more than this, m: FetchBench's
/// rule (a lift counts only if no other object moved more than 10 cm).
pub const CLEAN_MOVE_LIMIT: f64 = 0.10;

/// An object other than the held one that ends at least this much above its settled height
/// came up with the grasp (co-lifted), m. A third of the 15 cm success height: far more than
/// a block toppled or pushed over rises, far less than one carried up with the hand.
pub const CO_LIFT_HEIGHT: f64 = 0.05;

/// Whether a grasp's lift was clean: what else came up with it, and how far the rest moved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiftCleanliness {
    /// Another object ended [`CO_LIFT_HEIGHT`] or more above its settled height while
    /// something was held.
    pub co_lifted: bool,
    /// The largest displacement of any object but the held one, m (the one aimed at
    /// included: a held neighbour target does not excuse throwing the aimed one).
    pub max_other: f64,
}

impl LiftCleanliness {
    /// A success is clean when nothing came up with the held object and nothing else moved
    /// more than [`CLEAN_MOVE_LIMIT`].
    pub fn clean(&self) -> bool {
        !self.co_lifted && self.max_other <= CLEAN_MOVE_LIMIT
    }
}

/// The cleanliness of a grasp that ended holding `held` (None: nothing held), from the settled
/// poses `before` to the poses at the end `after`, leaving out `off_table` (off the table
/// before the trial).
pub fn lift_cleanliness(before: &[Pose], after: &[Pose], held: Option<usize>, off_table: &[usize]) -> LiftCleanliness {
    let others = || (0..before.len()).filter(|i| Some(*i) != held && !off_table.contains(i));
    let co_lifted = held.is_some() && others().any(|i| after[i].translation.vector.z - before[i].translation.vector.z >= CO_LIFT_HEIGHT);
    let max_other = others().map(|i| (after[i].translation.vector - before[i].translation.vector).norm()).fold(0.0, f64::max);
    LiftCleanliness { co_lifted, max_other }
}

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
    let d: Vec<f64> = before.iter().zip(after).enumerate().filter(|(i, _)| !exclude.contains(i)).map(|(_, (a, b))| (b.translation.vector - a.translation.vector).norm()).collect();
    Disturbance { mean: if d.is_empty() { 0.0 } else { d.iter().sum::<f64>() / d.len() as f64 }, max: d.iter().copied().fold(0.0, f64::max), moved: d.iter().filter(|&&x| x > MOVED_THRESHOLD).count() }
}

#[cfg(test)]
mod tests {
    use super::*;
    use geometry::math::pose_from_pos_quat;

    #[test]
    fn a_co_lift_and_a_thrown_neighbour_are_not_clean() {
        let p = |x: f64, z: f64| pose_from_pos_quat([x, 0.0, z], [1.0, 0.0, 0.0, 0.0]);
        let before = [p(0.0, 0.02), p(0.1, 0.02), p(0.2, 0.02)];
        // Object 0 lifted and held, the others where they were: clean.
        let lone = lift_cleanliness(&before, &[p(0.0, 0.17), p(0.1, 0.02), p(0.2, 0.02)], Some(0), &[]);
        assert!(lone.clean() && !lone.co_lifted && lone.max_other == 0.0, "{lone:?}");
        // Object 1 came up with it (14 cm): co-lifted, not clean.
        let co = lift_cleanliness(&before, &[p(0.0, 0.17), p(0.1, 0.16), p(0.2, 0.02)], Some(0), &[]);
        assert!(co.co_lifted && !co.clean(), "{co:?}");
        // Object 2 thrown 12 cm along the table (not up): not co-lifted, still not clean.
        let thrown = lift_cleanliness(&before, &[p(0.0, 0.17), p(0.1, 0.02), p(0.32, 0.02)], Some(0), &[]);
        assert!(!thrown.co_lifted && !thrown.clean() && (thrown.max_other - 0.12).abs() < 1e-12, "{thrown:?}");
        // 9 cm is within the limit; an object already off the table is not counted.
        assert!(lift_cleanliness(&before, &[p(0.0, 0.17), p(0.19, 0.02), p(0.2, 0.02)], Some(0), &[]).clean());
        assert!(lift_cleanliness(&before, &[p(0.0, 0.17), p(0.1, 0.02), p(0.9, 0.3)], Some(0), &[2]).clean());
        // Nothing held: nothing co-lifted, whatever rose.
        assert!(!lift_cleanliness(&before, &[p(0.0, 0.17), p(0.1, 0.16), p(0.2, 0.02)], None, &[]).co_lifted);
    }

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
