//! Clutteredness, the analytic search (AS) of the GSP+AS baseline: grasp the target instance
//! with the fewest other objects around it.
//!
//! Scene voxels: every point of every other instance's cloud, binned into a world-aligned
//! lattice of `voxel` edges (anchored at the world origin; each voxel counts once however many
//! points or instances fall in it). Neighbourhood of an instance: the axis-aligned bounding box
//! of its cloud grown by `grow_xy` along world x and y, and vertically from the table top to
//! `grow_up` above the cloud's top. `grow_xy` = 5 cm covers the finger pads (12 mm thick)
//! plus the free opening on each side of a block-sized object; `grow_up` = 5.4 cm is the
//! pads' length, the height that a top grasp's fingers sweep above the object.
//! Clutteredness = the number of scene voxels in the neighbourhood.
use super::cloud::SceneClouds;
use crate::voxel::VOXEL_SIZE;
use serde::{Deserialize, Serialize};
use std::collections::HashSet;

/// Neighbourhood and lattice of the clutteredness count.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ClutterConfig {
    /// Lattice edge, metres (default: the grasp grid's 6.25 mm).
    pub voxel: f64,
    /// Horizontal growth of the instance's bounding box, metres.
    pub grow_xy: f64,
    /// Height above the instance's top that counts, metres.
    pub grow_up: f64,
}

impl Default for ClutterConfig {
    fn default() -> Self {
        ClutterConfig { voxel: VOXEL_SIZE, grow_xy: 0.05, grow_up: 0.054 }
    }
}

/// The clutteredness of one target instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Clutteredness {
    /// Instance id.
    pub instance: usize,
    /// Occupied scene voxels of other instances in its neighbourhood.
    pub count: usize,
}

/// Clutteredness of each visible instance in `targets` (invisible ones are left out), in the
/// order given.
pub fn clutteredness(clouds: &SceneClouds, targets: &[usize], table_height: f64, cfg: &ClutterConfig) -> Vec<Clutteredness> {
    let key = |c: f64| (c / cfg.voxel).floor() as i64;
    targets
        .iter()
        .filter_map(|&t| {
            let obj = clouds.get(t)?;
            let (lo, hi) = (obj.lo, obj.hi);
            let (x0, x1) = (lo.x - cfg.grow_xy, hi.x + cfg.grow_xy);
            let (y0, y1) = (lo.y - cfg.grow_xy, hi.y + cfg.grow_xy);
            let (z0, z1) = (table_height, hi.z + cfg.grow_up);
            let mut voxels = HashSet::new();
            for other in clouds.objects.iter().filter(|o| o.instance != t) {
                // Skip objects whose box misses the neighbourhood.
                if other.hi.x < x0 || other.lo.x > x1 || other.hi.y < y0 || other.lo.y > y1 || other.hi.z < z0 || other.lo.z > z1 {
                    continue;
                }
                for p in other.points {
                    if p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1 && p.z >= z0 && p.z <= z1 {
                        voxels.insert((key(p.x), key(p.y), key(p.z)));
                    }
                }
            }
            Some(Clutteredness { instance: t, count: voxels.len() })
        })
        .collect()
}

/// The least cluttered visible target (ties: the lower instance id).
pub fn least_cluttered(scores: &[Clutteredness]) -> Option<usize> {
    scores.iter().min_by_key(|c| (c.count, c.instance)).map(|c| c.instance)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::observation::InstanceCloud;
    use nalgebra::Point3;

    fn patch(instance: usize, x: f64, y: f64) -> InstanceCloud {
        // A 3 x 3 cm top face at z = 0.03, 1 mm spacing: 5 x 5 lattice voxels.
        let mut points = Vec::new();
        for i in 0..30 {
            for j in 0..30 {
                points.push(Point3::new(x + i as f64 * 0.001 + 0.0001, y + j as f64 * 0.001 + 0.0001, 0.03));
            }
        }
        InstanceCloud { instance, points }
    }

    #[test]
    fn counts_voxels_of_neighbours_only() {
        let h = VOXEL_SIZE;
        // Aligned to the lattice so the counts are exact.
        let a = patch(0, 80.0 * h, 0.0);
        let b = patch(1, 80.0 * h + 0.04, 0.0); // 4 cm from a: a neighbour of a
        let far = patch(2, 80.0 * h + 0.5, 0.0);
        let clouds = vec![a, b, far];
        let sc = SceneClouds::from_clouds(&clouds);
        let cfg = ClutterConfig::default();
        let s = clutteredness(&sc, &[0, 2, 5], 0.0, &cfg);
        assert_eq!(s.len(), 2, "instance 5 is not visible");
        assert_eq!(s[0].instance, 0);
        assert!(s[0].count > 0);
        assert!(s[0].count <= 5 * 5 + 5, "{}", s[0].count);
        assert_eq!(s[1], Clutteredness { instance: 2, count: 0 });
        assert_eq!(least_cluttered(&s), Some(2));
    }
}
