//! Grasp frames from an approach direction and a roll, and the finger opening that fits an
//! object. Shared by every sampler so they agree on conventions.
use super::hand::HandGeometry;
use super::MAX_WIDTH;
use nalgebra::{Matrix3, Point3, Rotation3, UnitQuaternion, Vector3};

/// `world_from_tcp` rotation with +z = `approach` and the closing axis (+y) turned by `roll`
/// radians about the approach from a fixed reference axis orthogonal to it.
pub fn grasp_rotation(approach: &Vector3<f64>, roll: f64) -> UnitQuaternion<f64> {
    let z = approach.normalize();
    // Reference: world x projected off z (world y if z is nearly along x).
    let hint = if z.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() };
    let e1 = (hint - z * z.dot(&hint)).normalize();
    let e2 = z.cross(&e1);
    let y = e1 * roll.cos() + e2 * roll.sin();
    let x = y.cross(&z);
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z])))
}

/// How the opening is chosen from the object's extent between the pads.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WidthFit {
    /// Added to the object's extent across the closing axis, metres (clearance for both pads).
    pub margin: f64,
    /// Largest opening, metres.
    pub max_width: f64,
    /// Extra half-width along x around the pads counted as "between the pads", metres.
    pub x_margin: f64,
}

impl Default for WidthFit {
    fn default() -> Self {
        WidthFit { margin: 0.01, max_width: MAX_WIDTH, x_margin: 0.002 }
    }
}

/// The opening that clears every object point in the slab swept by the closing pads
/// (|x| <= pad half-width + x_margin, z within the pads' z range, TCP frame):
/// 2 max|y| + margin. `None` when no point lies between the pads (nothing to grasp) or the
/// object is wider than `max_width` (it does not fit).
pub fn opening_for<'a>(points_tcp: impl IntoIterator<Item = &'a Point3<f64>>, hand: &HandGeometry, fit: &WidthFit) -> Option<f64> {
    let (z0, z1) = hand.pad_z_range_tcp();
    let hx = hand.pad_half_x() + fit.x_margin;
    let mut max_y: Option<f64> = None;
    for p in points_tcp {
        if p.x.abs() <= hx && p.z >= z0 && p.z <= z1 {
            let y = p.y.abs();
            max_y = Some(max_y.map_or(y, |m: f64| m.max(y)));
        }
    }
    let w = 2.0 * max_y? + fit.margin;
    (w <= fit.max_width).then_some(w)
}

/// Whether the hand stays above the table top (`table_height`, world z) at the grasp and at
/// the pre-grasp `approach_distance` back (the straight motion's lowest point is at an end).
pub fn clears_table(hand: &HandGeometry, grasp: &super::Grasp, table_height: f64, approach_distance: f64) -> bool {
    let pre = grasp.pregrasp(approach_distance);
    hand.corners_tcp(grasp.width).iter().all(|c| (grasp.pose * c).z >= table_height && (pre * c).z >= table_height)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grasp_rotation_is_right_handed_with_the_given_approach() {
        for (a, roll) in [(Vector3::new(0.0, 0.0, -1.0), 0.3), (Vector3::new(1.0, 0.0, 0.0), 2.0), (Vector3::new(0.3, -0.2, -0.9), -1.0)] {
            let r = grasp_rotation(&a, roll);
            let m = r.to_rotation_matrix();
            assert!((m.matrix().column(2) - a.normalize()).norm() < 1e-12);
            assert!((m.matrix().determinant() - 1.0).abs() < 1e-12);
            let x = r * Vector3::x();
            let y = r * Vector3::y();
            assert!((y.cross(&(r * Vector3::z())) - x).norm() < 1e-12);
        }
        // Roll turns the closing axis about the approach.
        let a = Vector3::new(0.0, 0.0, -1.0);
        let y0 = grasp_rotation(&a, 0.0) * Vector3::y();
        let y1 = grasp_rotation(&a, 0.5) * Vector3::y();
        assert!((y0.dot(&y1) - 0.5f64.cos()).abs() < 1e-12);
    }

    #[test]
    fn opening_clears_the_object_or_refuses() {
        let hand = HandGeometry::default();
        let fit = WidthFit::default();
        let pts: Vec<_> = (-10..=10).map(|i| Point3::new(0.0, i as f64 * 0.002, -0.01)).collect();
        let w = opening_for(&pts, &hand, &fit).unwrap();
        assert!((w - (0.04 + fit.margin)).abs() < 1e-12);
        let wide: Vec<_> = (-10..=10).map(|i| Point3::new(0.0, i as f64 * 0.005, -0.01)).collect();
        assert_eq!(opening_for(&wide, &hand, &fit), None);
        let beside: Vec<_> = vec![Point3::new(0.05, 0.0, 0.0)];
        assert_eq!(opening_for(&beside, &hand, &fit), None);
    }
}
