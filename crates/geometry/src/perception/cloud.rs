//! Instance clouds: back-projection of a masked depth image, and per-instance bounds computed
//! once per scene so that per-candidate work (grasp graphs, clutteredness) skips far objects.
use crate::math::Pose;
use crate::observation::{InstanceCloud, Intrinsics, Observation, NO_INSTANCE};
use nalgebra::{Point3, Vector3};

/// Back-projects a z-depth image (metres, 0 = no return) with its instance mask into one
/// world-frame cloud per instance (sorted by id; pixels without return or instance skipped).
pub fn back_project(intr: &Intrinsics, world_from_camera: &Pose, depth: &[f32], mask: &[i32]) -> Vec<InstanceCloud> {
    assert_eq!(depth.len(), intr.width * intr.height);
    assert_eq!(mask.len(), depth.len());
    let mut by_id: std::collections::BTreeMap<usize, Vec<Point3<f64>>> = Default::default();
    for v in 0..intr.height {
        for u in 0..intr.width {
            let k = v * intr.width + u;
            let (d, m) = (depth[k] as f64, mask[k]);
            if d <= 0.0 || m == NO_INSTANCE || m < 0 {
                continue;
            }
            let p = Point3::from(Vector3::from(intr.ray(u, v)) * d);
            by_id.entry(m as usize).or_default().push(world_from_camera * p);
        }
    }
    by_id.into_iter().map(|(instance, points)| InstanceCloud { instance, points }).collect()
}

/// One instance's cloud (borrowed) and its bounds.
#[derive(Clone, Debug)]
pub struct ObjectCloud<'a> {
    /// Instance id.
    pub instance: usize,
    /// World-frame points.
    pub points: &'a [Point3<f64>],
    /// Lower corner of the axis-aligned bounding box.
    pub lo: Point3<f64>,
    /// Upper corner of the axis-aligned bounding box.
    pub hi: Point3<f64>,
    /// Centre of the bounding box.
    pub centre: Point3<f64>,
    /// Radius of the sphere about `centre` that holds every point.
    pub radius: f64,
}

/// Every visible instance's cloud, sorted by instance id; empty clouds are left out.
#[derive(Clone, Debug)]
pub struct SceneClouds<'a> {
    /// The objects, sorted by instance id.
    pub objects: Vec<ObjectCloud<'a>>,
}

impl<'a> SceneClouds<'a> {
    /// From an observation's clouds.
    pub fn from_observation(obs: &'a Observation) -> Self {
        Self::from_clouds(&obs.clouds)
    }

    /// From a list of instance clouds (any order).
    pub fn from_clouds(clouds: &'a [InstanceCloud]) -> Self {
        let mut objects: Vec<_> = clouds
            .iter()
            .filter(|c| !c.points.is_empty())
            .map(|c| {
                let (mut lo, mut hi) = (c.points[0], c.points[0]);
                for p in &c.points {
                    lo = lo.inf(p);
                    hi = hi.sup(p);
                }
                let centre = nalgebra::center(&lo, &hi);
                let radius = c.points.iter().map(|p| (p - centre).norm()).fold(0.0, f64::max);
                ObjectCloud { instance: c.instance, points: &c.points, lo, hi, centre, radius }
            })
            .collect();
        objects.sort_by_key(|o| o.instance);
        SceneClouds { objects }
    }

    /// The cloud of one instance, if visible.
    pub fn get(&self, instance: usize) -> Option<&ObjectCloud<'a>> {
        self.objects.binary_search_by_key(&instance, |o| o.instance).ok().map(|i| &self.objects[i])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::perception::synthetic::{look_at, render_spheres};

    #[test]
    fn back_projected_points_lie_on_the_rendered_spheres() {
        let intr = Intrinsics { width: 160, height: 120, fx: 154.0, fy: 154.0, cx: 80.0, cy: 60.0 };
        let cam = look_at(Point3::new(1.05, 0.0, 0.62), Point3::new(0.5, 0.0, 0.0));
        let spheres = [(Point3::new(0.5, 0.0, 0.03), 0.03), (Point3::new(0.45, 0.08, 0.025), 0.025)];
        let (depth, mask) = render_spheres(&intr, &cam, &spheres, Some(0.0));
        let clouds = back_project(&intr, &cam, &depth, &mask);
        assert_eq!(clouds.iter().map(|c| c.instance).collect::<Vec<_>>(), vec![0, 1]);
        for c in &clouds {
            let (centre, r) = spheres[c.instance];
            assert!(c.points.len() > 20);
            for p in &c.points {
                assert!(((p - centre).norm() - r).abs() < 1e-5);
            }
        }
        let sc = SceneClouds::from_clouds(&clouds);
        assert!(sc.get(1).unwrap().radius <= 0.025 * 2.0);
        assert!(sc.get(2).is_none());
    }
}

/// An object's cloud as the point networks take it: exactly `n` points drawn from `points`
/// (without replacement when there are enough, else every point and then random repeats;
/// seeded), centred on their mean. Returns (mean, centred points). Empty input gives an
/// empty cloud at the origin.
pub fn subsample_centred(points: &[Point3<f64>], n: usize, seed: u64) -> ([f64; 3], Vec<[f32; 3]>) {
    use rand::seq::SliceRandom;
    use rand::Rng;
    if points.is_empty() || n == 0 {
        return ([0.0; 3], Vec::new());
    }
    let mut rng = crate::rng::stream(seed);
    let picked: Vec<usize> = if points.len() >= n {
        rand::seq::index::sample(&mut rng, points.len(), n).into_vec()
    } else {
        let mut all: Vec<usize> = (0..points.len()).collect();
        all.extend((points.len()..n).map(|_| rng.gen_range(0..points.len())));
        all.shuffle(&mut rng);
        all
    };
    let mean = picked.iter().fold(Vector3::zeros(), |s, &i| s + points[i].coords) / n as f64;
    let centred = picked.iter().map(|&i| {
        let d = points[i].coords - mean;
        [d.x as f32, d.y as f32, d.z as f32]
    });
    ([mean.x, mean.y, mean.z], centred.collect())
}

#[cfg(test)]
mod subsample_tests {
    use super::*;

    #[test]
    fn subsampled_clouds_have_n_centred_points_and_repeat_with_their_seed() {
        let pts: Vec<Point3<f64>> = (0..50).map(|i| Point3::new(1.0 + 0.001 * i as f64, 2.0, 0.5 + 0.002 * (i % 7) as f64)).collect();
        for n in [20, 50, 80] {
            let (mean, c) = subsample_centred(&pts, n, 3);
            assert_eq!(c.len(), n);
            let m: [f64; 3] = std::array::from_fn(|a| c.iter().map(|p| p[a] as f64).sum::<f64>() / n as f64);
            assert!(m.iter().all(|v| v.abs() < 1e-6) && (mean[0] - 1.0).abs() < 0.05, "{m:?} {mean:?}");
            assert_eq!(subsample_centred(&pts, n, 3), (mean, c.clone()));
        }
        let (_, a) = subsample_centred(&pts, 20, 3);
        let (_, b) = subsample_centred(&pts, 20, 4);
        assert_ne!(a, b, "the seed decides the draw");
        assert!(subsample_centred(&[], 10, 1).1.is_empty());
    }
}
