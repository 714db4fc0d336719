//! The hand as points, for the 6-DoF GraspNet baseline: control points (the sampler's
//! reconstruction loss compares grasps through them) and a point set of the hand's surface
//! (what the evaluator sees beside the object). Both at the full opening: 6-DoF GraspNet
//! predicts a pose, not an opening (the opening is fitted to the object afterwards). TCP
//! frame (see [`super`]): +z approach, +y closing axis.
use super::hand::{HandGeometry, PartShape};
use super::MAX_WIDTH;
use nalgebra::Vector3;

/// Five control points in the TCP frame: the palm face's centre, then each finger's base and
/// tip (left, +y, first).
pub fn control_points(hand: &HandGeometry) -> [[f32; 3]; 5] {
    let (lo, hi) = hand.pad_z_range_tcp();
    let y = |i: usize| hand.finger_centre_tcp(i, MAX_WIDTH).y as f32;
    [[0.0, 0.0, lo as f32], [0.0, y(0), lo as f32], [0.0, y(0), hi as f32], [0.0, y(1), lo as f32], [0.0, y(1), hi as f32]]
}

/// The control points of the same grasp rolled by 180 degrees about its approach (the hand is
/// symmetric: the fingers swap), in the order of [`control_points`].
pub fn swap_fingers(points: &[[f32; 3]; 5]) -> [[f32; 3]; 5] {
    [points[0], points[3], points[4], points[1], points[2]]
}

/// Points on the hand's surface in the TCP frame: the corners, face centres and edge
/// midpoints of the palm box and of both finger pads at the full opening (the mount
/// cylinder, far from any object, is left out).
pub fn surface_points(hand: &HandGeometry) -> Vec<[f32; 3]> {
    let mut out = Vec::new();
    for (c, shape) in hand.parts_tcp(MAX_WIDTH) {
        let PartShape::Box { half } = shape else { continue };
        for i in -1..=1 {
            for j in -1..=1 {
                for k in -1..=1 {
                    // Every point of the 3x3x3 lattice but the box's centre.
                    if (i, j, k) == (0, 0, 0) {
                        continue;
                    }
                    let p = c + Vector3::new(i as f64 * half.x, j as f64 * half.y, k as f64 * half.z);
                    out.push([p.x as f32, p.y as f32, p.z as f32]);
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_sit_on_the_hand() {
        let hand = HandGeometry::default();
        let cp = control_points(&hand);
        assert!(cp[1][1] > 0.0 && cp[3][1] < 0.0 && (cp[1][1] + cp[3][1]).abs() < 1e-6, "fingers mirror each other: {cp:?}");
        assert!(cp[2][2] > cp[1][2], "tips lie further along the approach than the bases");
        assert!((cp[1][1] - cp[3][1] - (MAX_WIDTH as f32 + 2.0 * hand.fingers[0].half.y as f32)).abs() < 1e-6, "pad centres {} apart", cp[1][1] - cp[3][1]);
        assert_eq!(swap_fingers(&swap_fingers(&cp)), cp);
        let pts = surface_points(&hand);
        assert_eq!(pts.len(), 3 * 26);
        // Every point is on the surface of a part's box (some coordinate at its extreme).
        let boxes: Vec<_> = hand
            .parts_tcp(MAX_WIDTH)
            .into_iter()
            .filter_map(|(c, s)| match s {
                PartShape::Box { half } => Some((c, half)),
                _ => None,
            })
            .collect();
        for p in &pts {
            let on = boxes.iter().any(|(c, h)| {
                let d = Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64) - c;
                let inside = (0..3).all(|a| d[a].abs() <= h[a] + 1e-6);
                inside && (0..3).any(|a| (d[a].abs() - h[a]).abs() < 1e-6)
            });
            assert!(on, "{p:?} is not on the hand");
        }
    }
}
