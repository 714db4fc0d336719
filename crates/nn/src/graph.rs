//! A batch of grasp graphs with different node counts, the input of every graph scorer.
use candle_core::{bail, DType, Device, Result, Tensor};

/// Several grasp graphs stacked node-wise (PyG's "big disconnected graph" layout), plus the
/// index tensors both message-passing implementations need, built once per batch.
///
/// Conventions: the nodes of a graph are contiguous and graphs appear in order; the **first node
/// of each graph is the target** (the object at the grasp frame's origin). An edge `(src, dst)`
/// carries a message from node `src` (j) to node `dst` (i); its attribute is
/// `e_ji = (d, |d|)` with `d = centre_dst - centre_src` (metres, grasp frame).
#[derive(Debug, Clone)]
pub struct GraphBatch {
    /// Node features `[N, 128]` (phi_v of each node's grid).
    pub x: Tensor,
    /// Node centres in the grasp frame, `[N]` x 3.
    pub centres: Vec<[f32; 3]>,
    /// Graph of each node, `[N]`, non-decreasing.
    pub graph_of_node: Vec<u32>,
    /// Directed edges `(src, dst)` as node indices.
    pub edges: Vec<(u32, u32)>,
    /// Number of graphs G.
    pub num_graphs: usize,
    /// Most nodes in one graph.
    pub max_nodes: usize,
    pub(crate) edge_attr: Tensor,
    pub(crate) src: Tensor,
    pub(crate) dst: Tensor,
    pub(crate) graph: Tensor,
    pub(crate) node_counts: Tensor,
    pub(crate) local: Vec<u32>,
    /// Incoming edges per node, CSR: offsets `[N + 1]` and edge ids grouped by destination.
    pub(crate) in_edges: std::sync::Arc<(Vec<u32>, Vec<u32>)>,
    pub(crate) node_slot: Tensor,
    pub(crate) pair_slot: Tensor,
    pub(crate) pair_mask: Tensor,
    pub(crate) pair_neg: Tensor,
}

impl GraphBatch {
    /// Fully connected directed graphs (every ordered pair of distinct nodes), the paper's grasp
    /// graphs. `nodes_per_graph[g]` nodes each; `x` and `centres` stacked in that order.
    pub fn fully_connected(x: Tensor, centres: Vec<[f32; 3]>, nodes_per_graph: &[usize]) -> Result<Self> {
        let mut graph_of_node = Vec::new();
        let mut edges = Vec::new();
        let mut start = 0u32;
        for (g, &n) in nodes_per_graph.iter().enumerate() {
            let n = n as u32;
            graph_of_node.extend(std::iter::repeat_n(g as u32, n as usize));
            for i in 0..n {
                for j in 0..n {
                    if i != j {
                        edges.push((start + j, start + i));
                    }
                }
            }
            start += n;
        }
        Self::new(x, centres, graph_of_node, nodes_per_graph.len(), edges)
    }

    /// Fully connected graphs straight from node occupancy grids, encoded by the sparse phi_v.
    pub fn from_grids(encoder: &super::sparse::SparseEncoder, grids: &[super::sparse::SparseGrid], centres: Vec<[f32; 3]>, nodes_per_graph: &[usize]) -> Result<Self> {
        Self::fully_connected(encoder.encode(grids)?, centres, nodes_per_graph)
    }

    /// Arbitrary edges. Fails when the pieces disagree in size or an index is out of range.
    pub fn new(x: Tensor, centres: Vec<[f32; 3]>, graph_of_node: Vec<u32>, num_graphs: usize, edges: Vec<(u32, u32)>) -> Result<Self> {
        let dev = x.device().clone();
        let n = x.dim(0)?;
        if centres.len() != n || graph_of_node.len() != n {
            bail!("GraphBatch: {n} feature rows, {} centres, {} graph ids", centres.len(), graph_of_node.len());
        }
        if graph_of_node.windows(2).any(|w| w[1] < w[0]) || graph_of_node.iter().any(|&g| g as usize >= num_graphs) {
            bail!("GraphBatch: graph ids must be sorted and below {num_graphs}");
        }
        if edges.iter().any(|&(s, d)| s as usize >= n || d as usize >= n || graph_of_node[s as usize] != graph_of_node[d as usize]) {
            bail!("GraphBatch: an edge leaves its graph or names a node beyond {n}");
        }
        let mut counts = vec![0u32; num_graphs];
        let mut local = Vec::with_capacity(n);
        for &g in &graph_of_node {
            local.push(counts[g as usize]);
            counts[g as usize] += 1;
        }
        if counts.contains(&0) {
            bail!("GraphBatch: every graph needs at least one node");
        }
        let max_nodes = *counts.iter().max().unwrap_or(&1) as usize;
        let mut attr = Vec::with_capacity(edges.len() * 4);
        for &(s, d) in &edges {
            let (a, b) = (centres[s as usize], centres[d as usize]);
            let v = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            attr.extend_from_slice(&[v[0], v[1], v[2], (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()]);
        }
        let e = edges.len();
        let u32t = |v: Vec<u32>| Tensor::from_vec(v.clone(), v.len(), &dev);
        let node_slot: Vec<u32> = (0..n).map(|k| graph_of_node[k] * max_nodes as u32 + local[k]).collect();
        let pair_slot: Vec<u32> = edges.iter().map(|&(s, d)| node_slot[d as usize] * max_nodes as u32 + local[s as usize]).collect();
        let mut mask = vec![0f32; num_graphs * max_nodes * max_nodes];
        for &p in &pair_slot {
            mask[p as usize] = 1.0;
        }
        let mut offsets = vec![0u32; n + 1];
        for &(_, d) in &edges {
            offsets[d as usize + 1] += 1;
        }
        for i in 0..n {
            offsets[i + 1] += offsets[i];
        }
        let mut fill = offsets.clone();
        let mut ids = vec![0u32; edges.len()];
        for (e, &(_, d)) in edges.iter().enumerate() {
            ids[fill[d as usize] as usize] = e as u32;
            fill[d as usize] += 1;
        }
        let neg: Vec<f32> = mask.iter().map(|&m| if m > 0.0 { 0.0 } else { -1e30 }).collect();
        let shape4 = (num_graphs, max_nodes, max_nodes, 1);
        Ok(Self {
            edge_attr: Tensor::from_vec(attr, (e, 4), &dev)?.to_dtype(x.dtype())?,
            src: u32t(edges.iter().map(|p| p.0).collect())?,
            dst: u32t(edges.iter().map(|p| p.1).collect())?,
            graph: u32t(graph_of_node.clone())?,
            node_counts: Tensor::from_vec(counts.iter().map(|&c| c as f32).collect::<Vec<_>>(), (num_graphs, 1), &dev)?.to_dtype(x.dtype())?,
            node_slot: u32t(node_slot)?,
            pair_slot: u32t(pair_slot)?,
            pair_mask: Tensor::from_vec(mask, shape4, &dev)?.to_dtype(x.dtype())?,
            pair_neg: Tensor::from_vec(neg, shape4, &dev)?.to_dtype(x.dtype())?,
            local,
            in_edges: std::sync::Arc::new((offsets, ids)),
            x,
            centres,
            graph_of_node,
            edges,
            num_graphs,
            max_nodes,
        })
    }

    /// Number of nodes N.
    pub fn num_nodes(&self) -> usize {
        self.graph_of_node.len()
    }

    /// Edge attributes `[E, 4]` = (d, |d|).
    pub fn edge_attr(&self) -> &Tensor {
        &self.edge_attr
    }

    /// Mean of node rows per graph: `[N, H]` -> `[G, H]`.
    pub fn mean_pool(&self, h: &Tensor) -> Result<Tensor> {
        let z = Tensor::zeros((self.num_graphs, h.dim(1)?), h.dtype(), h.device())?;
        z.index_add(&self.graph, h, 0)?.broadcast_div(&self.node_counts)
    }

    /// Node centres as a `[N, 3]` tensor.
    pub fn centres_tensor(&self) -> Result<Tensor> {
        let flat: Vec<f32> = self.centres.iter().flatten().copied().collect();
        Tensor::from_vec(flat, (self.num_nodes(), 3), self.x.device())?.to_dtype(self.x.dtype())
    }

    /// A random batch for tests and benchmarks: `nodes_per_graph` nodes per graph, features
    /// uniform in [-1, 1], centres within 0.1 m of the origin (the first one at the origin).
    pub fn random(nodes_per_graph: &[usize], dim: usize, seed: u64, dev: &Device) -> Result<Self> {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let n: usize = nodes_per_graph.iter().sum();
        let feats: Vec<f32> = (0..n * dim).map(|_| rng.gen_range(-1.0..1.0)).collect();
        let mut centres = Vec::with_capacity(n);
        for &k in nodes_per_graph {
            centres.push([0.0; 3]);
            for _ in 1..k {
                centres.push([rng.gen_range(-0.1..0.1), rng.gen_range(-0.1..0.1), rng.gen_range(-0.1..0.1)]);
            }
        }
        let x = Tensor::from_vec(feats, (n, dim), dev)?.to_dtype(DType::F32)?;
        Self::fully_connected(x, centres, nodes_per_graph)
    }
}

/// Anything that scores grasp graphs: G2N2 and its ablations.
pub trait GraphScorer {
    /// Success logits `[G]`, one per graph.
    fn logits(&self, batch: &GraphBatch) -> Result<Tensor>;

    /// Success probabilities, one per graph.
    fn score_graphs(&self, batch: &GraphBatch) -> Result<Vec<f32>> {
        candle_nn::ops::sigmoid(&self.logits(batch)?)?.to_dtype(DType::F32)?.to_vec1()
    }
}
