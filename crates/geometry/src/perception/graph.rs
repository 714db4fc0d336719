//! Grasp graphs (one per candidate) and a batch of them laid out for the graph network.
//!
//! For a candidate grasp, every instance cloud is moved into the grasp frame (TCP at the origin,
//! gripper axes) and cut to the 0.2 m cube about the TCP. Each object with points there is a
//! node with its own 32^3 grid ([`super::voxel`] layout) and a centre (mean of its in-cube
//! points, grasp frame). **Node 0 is the target** (the instance the candidate was sampled on,
//! i.e. the object at the origin), the others follow sorted by instance id. A target with no
//! point in the cube still gets node 0, with an empty grid and its centre at the origin.
//! Edges: fully connected and directed, every ordered pair (i, j), i != j, in the order
//! i-major; edge (i -> j) carries d_ij = c_j - c_i and |d_ij|.
//!
//! [`GraspGraphs`] holds many graphs in flat arrays (PyG-style): voxels are written once,
//! straight into the batch's grid buffer.
use super::cloud::SceneClouds;
use crate::grasp::Grasp;
use crate::voxel::{linear_index, voxel_of, GridFromWorld, CUBE_SIZE, GRID_VOXELS};
use nalgebra::Vector3;

/// Many grasp graphs in flat arrays. Node and edge indices are global across the batch.
#[derive(Clone, Debug, Default)]
pub struct GraspGraphs {
    /// Occupancy, `[total_nodes, 32^3]` row-major, 0 / 1.
    pub grids: Vec<u8>,
    /// Node centres in their graph's grasp frame, metres.
    pub centres: Vec<[f32; 3]>,
    /// Instance id of each node.
    pub node_instance: Vec<usize>,
    /// Number of in-cube points of each node.
    pub node_points: Vec<u32>,
    /// Graph index of each node.
    pub node_graph: Vec<u32>,
    /// Node offsets: graph g owns nodes `graph_nodes[g]..graph_nodes[g + 1]`; its target is
    /// `graph_nodes[g]`.
    pub graph_nodes: Vec<usize>,
    /// Source node i of each edge.
    pub edge_src: Vec<u32>,
    /// Destination node j of each edge.
    pub edge_dst: Vec<u32>,
    /// Edge attribute (d_ij.x, d_ij.y, d_ij.z, |d_ij|), d_ij = c_j - c_i, metres.
    pub edge_attr: Vec<[f32; 4]>,
    /// Edge offsets: graph g owns edges `graph_edges[g]..graph_edges[g + 1]`.
    pub graph_edges: Vec<usize>,
}

impl GraspGraphs {
    /// An empty batch.
    pub fn new() -> Self {
        GraspGraphs { graph_nodes: vec![0], graph_edges: vec![0], ..Default::default() }
    }

    /// Builds the graphs of `(candidate, target instance)` pairs, in order. The grid buffer
    /// is reserved up front from a bound on the node count (objects whose bounding sphere
    /// reaches the cube), so voxels are written once and never moved by a reallocation.
    /// Memory: 32 KiB per node; split very large candidate sets into several batches.
    pub fn build(clouds: &SceneClouds, candidates: &[(Grasp, usize)]) -> Self {
        Self::build_until(clouds, candidates, usize::MAX)
    }

    /// Like [`Self::build`], but stops taking candidates once the batch holds `edge_budget`
    /// edges or more (it always takes the first): the graphs of `candidates[..len()]`. A
    /// network's activations grow with the edges (quadratic in the nodes of a graph), so a
    /// budget bounds a forward pass's memory whatever the scene's density.
    pub fn build_until(clouds: &SceneClouds, candidates: &[(Grasp, usize)], edge_budget: usize) -> Self {
        let mut b = Self::new();
        let bound: usize = candidates
            .iter()
            .map(|(g, t)| {
                let f = GridFromWorld::new(&g.pose);
                1 + clouds.objects.iter().filter(|o| o.instance != *t && sphere_meets_cube(&f.apply(&o.centre), o.radius)).count()
            })
            .sum();
        // Reserved but untouched capacity costs address space, not resident memory.
        b.grids.reserve_exact(bound * GRID_VOXELS);
        for (g, t) in candidates {
            if !b.is_empty() && b.num_edges() >= edge_budget {
                break;
            }
            b.push(clouds, g, *t);
        }
        b
    }

    /// Number of graphs.
    pub fn len(&self) -> usize {
        self.graph_nodes.len() - 1
    }

    /// Whether the batch holds no graph.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Total number of nodes.
    pub fn num_nodes(&self) -> usize {
        self.centres.len()
    }

    /// Total number of edges.
    pub fn num_edges(&self) -> usize {
        self.edge_src.len()
    }

    /// The grid of global node `n`.
    pub fn grid(&self, n: usize) -> &[u8] {
        &self.grids[n * GRID_VOXELS..(n + 1) * GRID_VOXELS]
    }

    /// A view of graph `g`.
    pub fn graph(&self, g: usize) -> GraspGraph<'_> {
        GraspGraph { batch: self, index: g }
    }

    /// Appends the grasp graph of `grasp`, sampled on instance `target`; returns its index.
    /// (Pushing one by one may grow the grid buffer, which moves it; [`Self::build`] reserves
    /// the exact bound first.)
    pub fn push(&mut self, clouds: &SceneClouds, grasp: &Grasp, target: usize) -> usize {
        let g = self.len();
        let grasp_from_world = GridFromWorld::new(&grasp.pose);
        let first_node = self.num_nodes();
        // Target first, then the others by instance id (clouds are sorted).
        let order = clouds.get(target).into_iter().chain(clouds.objects.iter().filter(|o| o.instance != target));
        let mut target_seen = false;
        for obj in order {
            let is_target = obj.instance == target;
            if !is_target && !sphere_meets_cube(&grasp_from_world.apply(&obj.centre), obj.radius) {
                continue;
            }
            let start = self.grids.len();
            self.grids.resize(start + GRID_VOXELS, 0);
            let grid = &mut self.grids[start..];
            let mut sum = Vector3::zeros();
            let mut n = 0u32;
            for p in obj.points {
                let q = grasp_from_world.apply(p);
                if let Some(v) = voxel_of(&q) {
                    grid[linear_index(v)] = 1;
                    sum += q.coords;
                    n += 1;
                }
            }
            if n == 0 && !is_target {
                self.grids.truncate(start);
                continue;
            }
            target_seen |= is_target;
            let c = if n > 0 { sum / n as f64 } else { Vector3::zeros() };
            self.centres.push([c.x as f32, c.y as f32, c.z as f32]);
            self.node_instance.push(obj.instance);
            self.node_points.push(n);
            self.node_graph.push(g as u32);
        }
        if !target_seen {
            // The target is not visible at all: an empty node 0 keeps the layout uniform.
            self.grids.splice(first_node * GRID_VOXELS..first_node * GRID_VOXELS, std::iter::repeat_n(0, GRID_VOXELS));
            self.centres.insert(first_node, [0.0; 3]);
            self.node_instance.insert(first_node, target);
            self.node_points.insert(first_node, 0);
            self.node_graph.insert(first_node, g as u32);
        }
        let end_node = self.num_nodes();
        for i in first_node..end_node {
            let ci = self.centres[i];
            for j in first_node..end_node {
                if i == j {
                    continue;
                }
                let cj = self.centres[j];
                let d = [cj[0] - ci[0], cj[1] - ci[1], cj[2] - ci[2]];
                let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                self.edge_src.push(i as u32);
                self.edge_dst.push(j as u32);
                self.edge_attr.push([d[0], d[1], d[2], len]);
            }
        }
        self.graph_nodes.push(end_node);
        self.graph_edges.push(self.num_edges());
        g
    }
}

/// Whether a ball (centre in the grasp frame) reaches the grasp cube: a cheap, exact bound
/// for skipping objects that cannot have points in it.
fn sphere_meets_cube(c: &nalgebra::Point3<f64>, radius: f64) -> bool {
    let h = 0.5 * CUBE_SIZE;
    let d = Vector3::new((c.x.abs() - h).max(0.0), (c.y.abs() - h).max(0.0), (c.z.abs() - h).max(0.0));
    d.norm_squared() <= radius * radius
}

/// A view of one graph inside a [`GraspGraphs`].
#[derive(Clone, Copy, Debug)]
pub struct GraspGraph<'a> {
    batch: &'a GraspGraphs,
    index: usize,
}

impl<'a> GraspGraph<'a> {
    /// Global index of the first node (the target).
    pub fn first_node(&self) -> usize {
        self.batch.graph_nodes[self.index]
    }

    /// Number of nodes.
    pub fn num_nodes(&self) -> usize {
        self.batch.graph_nodes[self.index + 1] - self.first_node()
    }

    /// Global edge index range.
    pub fn edges(&self) -> std::ops::Range<usize> {
        self.batch.graph_edges[self.index]..self.batch.graph_edges[self.index + 1]
    }

    /// Grid of local node `i` (0 = target).
    pub fn grid(&self, i: usize) -> &'a [u8] {
        self.batch.grid(self.first_node() + i)
    }

    /// Centre of local node `i`, grasp frame.
    pub fn centre(&self, i: usize) -> [f32; 3] {
        self.batch.centres[self.first_node() + i]
    }

    /// Instance id of local node `i`.
    pub fn instance(&self, i: usize) -> usize {
        self.batch.node_instance[self.first_node() + i]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grasp::fit::grasp_rotation;
    use crate::math::Pose;
    use crate::observation::InstanceCloud;
    use nalgebra::{Point3, Translation3};

    fn blob(instance: usize, c: [f64; 3], r: f64) -> InstanceCloud {
        let mut points = Vec::new();
        for i in -3..=3 {
            for j in -3..=3 {
                for k in -3..=3 {
                    let s = r / 3.0;
                    points.push(Point3::new(c[0] + i as f64 * s, c[1] + j as f64 * s, c[2] + k as f64 * s));
                }
            }
        }
        InstanceCloud { instance, points }
    }

    fn scene() -> Vec<InstanceCloud> {
        vec![
            blob(3, [0.5, 0.0, 0.03], 0.02),   // target
            blob(1, [0.56, 0.03, 0.03], 0.02), // neighbour
            blob(7, [0.45, -0.04, 0.02], 0.015),
            blob(9, [0.9, 0.4, 0.03], 0.02), // far away: no node
        ]
    }

    fn grasp_at(p: [f64; 3], roll: f64) -> Grasp {
        let pose = Pose::from_parts(Translation3::new(p[0], p[1], p[2]), grasp_rotation(&Vector3::new(0.1, 0.2, -1.0), roll));
        Grasp { pose, width: 0.06 }
    }

    #[test]
    fn nodes_edges_and_antisymmetry() {
        let clouds = scene();
        let sc = SceneClouds::from_clouds(&clouds);
        let b = GraspGraphs::build(&sc, &[(grasp_at([0.5, 0.0, 0.03], 0.3), 3), (grasp_at([0.51, 0.0, 0.04], 1.3), 3)]);
        assert_eq!(b.len(), 2);
        for g in 0..2 {
            let gr = b.graph(g);
            let n = gr.num_nodes();
            assert_eq!(n, 3, "target + two neighbours, not the far object");
            assert_eq!(gr.instance(0), 3);
            assert_eq!((gr.instance(1), gr.instance(2)), (1, 7));
            assert_eq!(gr.edges().len(), n * (n - 1));
            // The target's centre is near the origin (the grasp point).
            let c0 = gr.centre(0);
            assert!((c0[0].powi(2) + c0[1].powi(2) + c0[2].powi(2)).sqrt() < 0.02);
            for e in gr.edges() {
                let (i, j) = (b.edge_src[e], b.edge_dst[e]);
                assert_ne!(i, j);
                let rev = gr.edges().find(|&f| b.edge_src[f] == j && b.edge_dst[f] == i).unwrap();
                for k in 0..3 {
                    assert_eq!(b.edge_attr[e][k], -b.edge_attr[rev][k]);
                }
                assert_eq!(b.edge_attr[e][3], b.edge_attr[rev][3]);
                let d = b.edge_attr[e];
                assert!(((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() - d[3]).abs() < 1e-6);
            }
        }
        assert_eq!(b.grids.len(), b.num_nodes() * GRID_VOXELS);
        assert_eq!(b.node_graph, vec![0, 0, 0, 1, 1, 1]);
    }

    #[test]
    fn node_grids_match_single_grid_voxelization() {
        let clouds = scene();
        let sc = SceneClouds::from_clouds(&clouds);
        let grasp = grasp_at([0.52, 0.01, 0.03], 0.7);
        let b = GraspGraphs::build(&sc, &[(grasp, 3)]);
        let gr = b.graph(0);
        for i in 0..gr.num_nodes() {
            let cloud = clouds.iter().find(|c| c.instance == gr.instance(i)).unwrap();
            let g = crate::voxel::OccupancyGrid::from_world_points(grasp.pose, &cloud.points);
            let diff = gr.grid(i).iter().zip(&g.cells).filter(|(a, b)| a != b).count();
            assert_eq!(diff, 0, "node {i}: {diff} voxels differ ({} vs {} occupied)", gr.grid(i).iter().filter(|&&c| c != 0).count(), g.count());
        }
    }

    /// An edge budget cuts a candidate list into consecutive batches: each stops at the graph
    /// that reaches the budget (one graph of 6 edges here: budget 10 takes two graphs), and the
    /// batches hold the same graphs as one batch of everything.
    #[test]
    fn an_edge_budget_cuts_batches_at_the_graph_that_reaches_it() {
        let clouds = scene();
        let sc = SceneClouds::from_clouds(&clouds);
        let cands: Vec<(Grasp, usize)> = (0..5).map(|i| (grasp_at([0.5 + 0.002 * i as f64, 0.0, 0.03], 0.4 * i as f64), 3)).collect();
        let all = GraspGraphs::build(&sc, &cands);
        assert_eq!(all.num_edges(), 5 * 6);
        let (mut start, mut sizes, mut grids) = (0, Vec::new(), Vec::new());
        while start < cands.len() {
            let b = GraspGraphs::build_until(&sc, &cands[start..], 10);
            assert!(b.num_edges() < 10 + 6, "{} edges", b.num_edges());
            sizes.push(b.len());
            grids.extend_from_slice(&b.grids);
            start += b.len();
        }
        assert_eq!(sizes, vec![2, 2, 1]);
        assert_eq!(grids, all.grids);
        // A first graph over the budget is still taken: nothing is ever left unscored.
        assert_eq!(GraspGraphs::build_until(&sc, &cands, 1).len(), 1);
    }

    #[test]
    fn invisible_target_gets_an_empty_node_zero() {
        let clouds = scene();
        let sc = SceneClouds::from_clouds(&clouds);
        let b = GraspGraphs::build(&sc, &[(grasp_at([0.5, 0.0, 0.03], 0.0), 42)]);
        let gr = b.graph(0);
        assert_eq!(gr.instance(0), 42);
        assert!(gr.grid(0).iter().all(|&c| c == 0));
        assert_eq!(gr.num_nodes(), 4);
        assert_eq!(gr.edges().len(), 12);
    }
}
