//! The observation's instance clouds with per-instance bounds, computed once per scene so that
//! per-candidate work (grasp graphs, clutteredness) can skip far objects cheaply.
use crate::observation::{InstanceCloud, Observation};
use nalgebra::Point3;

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
        self.objects
            .binary_search_by_key(&instance, |o| o.instance)
            .ok()
            .map(|i| &self.objects[i])
    }
}
