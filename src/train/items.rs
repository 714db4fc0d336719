//! What training regenerates from a dataset, per arrangement: a labelled grasp graph per
//! candidate, an object's partial and complete grids, a target's cloud; and all of them in
//! arrangement order ([`Examples`]). [`super::examples`] builds them, [`super::cache`] keeps them.
use crate::nn::SparseGrid;

/// One labelled grasp graph: node 0 is the target.
#[derive(Clone, Debug, PartialEq)]
pub struct GraphExample {
    /// Arrangement index (the split unit).
    pub arrangement: usize,
    /// Objects in the arrangement.
    pub n_objects: usize,
    /// Sampler that made the candidate.
    pub sampler: String,
    /// 1 = success.
    pub label: u8,
    /// Node occupancy grids in the grasp frame.
    pub nodes: Vec<SparseGrid>,
    /// Node centres in the grasp frame, metres.
    pub centres: Vec<[f32; 3]>,
}

/// One visible object: its partial grid (from the observation) and its complete grid (the
/// mesh at its true pose), both in the object-centred frame of the partial cloud.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectExample {
    /// Arrangement index (the split unit).
    pub arrangement: usize,
    /// Partial grid.
    pub partial: SparseGrid,
    /// Complete grid.
    pub complete: SparseGrid,
}

/// One visible target instance's cloud for the 6gn networks: [`CLOUD_POINTS`] points drawn
/// (seeded by the arrangement and the instance) from its observed cloud, centred on their mean.
#[derive(Clone, Debug, PartialEq)]
pub struct CloudExample {
    /// Arrangement index (the split unit).
    pub arrangement: usize,
    /// Target instance.
    pub instance: usize,
    /// Mean of the drawn points (world, metres): the object frame's origin.
    pub mean: [f64; 3],
    /// The drawn points minus the mean.
    pub points: Vec<[f32; 3]>,
}

/// Everything regenerated from a dataset folder, in arrangement order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Examples {
    /// Grasp graphs, one per candidate.
    pub graphs: Vec<GraphExample>,
    /// Object grids, one per visible object.
    pub objects: Vec<ObjectExample>,
    /// Target clouds, one per visible target instance.
    pub clouds: Vec<CloudExample>,
    /// Arrangements used.
    pub arrangements: usize,
}

impl Examples {
    /// Appends `other`'s examples after these.
    pub fn append(&mut self, other: Examples) {
        self.graphs.extend(other.graphs);
        self.objects.extend(other.objects);
        self.clouds.extend(other.clouds);
        self.arrangements += other.arrangements;
    }
}
