//! The one bridge from perception's grasp graphs ([`geometry::perception::GraspGraphs`]: dense
//! 0/1 grids per node, centres, node offsets) to the networks' input ([`GraphBatch`]: node
//! features from the encoder, fully connected graphs). Planners and training both go through
//! it, so the networks see the same layout at training and at test time.
use super::graph::GraphBatch;
use super::sparse::{SparseEncoder, SparseGrid};
use candle_core::{Result, Tensor};
use geometry::perception::GraspGraphs;

/// The occupied voxels of a dense 0/1 grid (perception's flat layout, unchanged).
pub fn sparse_grid(cells: &[u8]) -> SparseGrid {
    SparseGrid { occupied: cells.iter().enumerate().filter(|(_, &c)| c != 0).map(|(i, _)| i as u32).collect() }
}

/// Every node's grid, in node order.
pub fn node_grids(graphs: &GraspGraphs) -> Vec<SparseGrid> {
    (0..graphs.num_nodes()).map(|n| sparse_grid(graphs.grid(n))).collect()
}

/// Nodes of each graph.
pub fn nodes_per_graph(graphs: &GraspGraphs) -> Vec<usize> {
    graphs.graph_nodes.windows(2).map(|w| w[1] - w[0]).collect()
}

/// The target grid (node 0) of every graph.
pub fn target_grids(graphs: &GraspGraphs) -> Vec<SparseGrid> {
    graphs.graph_nodes[..graphs.len()].iter().map(|&n| sparse_grid(graphs.grid(n))).collect()
}

/// The network batch of `graphs`: node features from `encoder`, complete directed graphs.
pub fn encode_graphs(encoder: &SparseEncoder, graphs: &GraspGraphs) -> Result<GraphBatch> {
    GraphBatch::from_grids(encoder, &node_grids(graphs), graphs.centres.clone(), &nodes_per_graph(graphs))
}

/// The network batch of `graphs` with node features `x` `[N, 128]` already encoded (from
/// [`node_grids`] of the same graphs): what [`encode_graphs`] gives when `x` is the
/// encoder's output.
pub fn batch_with_features(x: Tensor, graphs: &GraspGraphs) -> Result<GraphBatch> {
    GraphBatch::fully_connected(x, graphs.centres.clone(), &nodes_per_graph(graphs))
}
